// The contact table's bytes (model/contact_table.hpp): round trip bit for bit, every corruption
// rejected with its status, the lookup's interpolation and flags, and the same bytes as committed
// (a change of any of the builder's arithmetic, or another target's, changes them).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "derail/model/fnv1a.hpp"
#include "profiles/profile_fixtures.hpp"

using namespace derail;
using model::ContactTableStatus;

namespace {

std::vector<std::uint8_t> bytes_of(const model::ContactTable& t) {
  std::vector<std::uint8_t> b(model::contact_table_bytes(t.row_count));
  EXPECT_EQ(model::serialize_contact_table(t, b), ContactTableStatus::ok);
  return b;
}

ContactTableStatus parse(const std::vector<std::uint8_t>& b) {
  auto t = std::make_unique<model::ContactTable>();
  return model::parse_contact_table(b, *t);
}

// Rewrites the trailing hash so a deliberate change reaches the checks behind it.
void rehash(std::vector<std::uint8_t>& b) {
  const std::uint64_t h = model::fnv1a64(std::span(b.data(), b.size() - 8));
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(h >> (8 * i));
}

void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}

const model::ContactTable& small_table() { return test::s1002_table(0.002, 1e-4); }

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

}  // namespace

TEST(ContactTableFormat, RoundTripsBitForBit) {
  const model::ContactTable& t = small_table();
  ASSERT_EQ(t.row_count, 41);
  const std::vector<std::uint8_t> b = bytes_of(t);
  EXPECT_EQ(b.size(), 168u + 41u * 320u + 8u);
  auto back = std::make_unique<model::ContactTable>();
  ASSERT_EQ(model::parse_contact_table(b, *back), ContactTableStatus::ok);
  EXPECT_EQ(bytes_of(*back), b);
  EXPECT_EQ(back->row_count, t.row_count);
  EXPECT_EQ(back->first_index, -20);
  EXPECT_TRUE(same_bits(back->y_step_m, t.y_step_m));
  EXPECT_EQ(std::string(back->wheel_profile.data()), "S1002");
  EXPECT_EQ(std::string(back->rail_profile.data()), "60E1");
  EXPECT_EQ(back->wheel_fingerprint, t.wheel_fingerprint);
  EXPECT_TRUE(same_bits(back->params.rail_inclination, 0.025));
  for (int i = 0; i < t.row_count; ++i) {
    const model::ContactTableRow& a = t.rows[static_cast<std::size_t>(i)];
    const model::ContactTableRow& c = back->rows[static_cast<std::size_t>(i)];
    EXPECT_TRUE(same_bits(a.roll_rad, c.roll_rad));
    EXPECT_TRUE(same_bits(a.vertical_m, c.vertical_m));
    for (std::size_t s = 0; s < 2; ++s) {
      EXPECT_EQ(a.wheel[s].present, c.wheel[s].present);
      for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_TRUE(same_bits(a.wheel[s].point[k].rolling_radius_m, c.wheel[s].point[k].rolling_radius_m));
        EXPECT_TRUE(same_bits(a.wheel[s].point[k].contact_angle_rad, c.wheel[s].point[k].contact_angle_rad));
        EXPECT_TRUE(same_bits(a.wheel[s].point[k].gap_m, c.wheel[s].point[k].gap_m));
      }
    }
  }
}

TEST(ContactTableFormat, AnyFlippedBitIsRejectedAndInTheContentByTheHash) {
  const std::vector<std::uint8_t> good = bytes_of(small_table());
  for (std::size_t i = 0; i < good.size(); i += (i < 168 || i + 8 >= good.size()) ? 1 : 97) {
    for (const std::uint8_t bit : {std::uint8_t{0x01}, std::uint8_t{0x80}}) {
      std::vector<std::uint8_t> b = good;
      b[i] ^= bit;
      const ContactTableStatus s = parse(b);
      EXPECT_NE(s, ContactTableStatus::ok) << "byte " << i;
      // Past the fields that size the table, only the hash can tell.
      if (i >= 20 && (i < 160 || i >= 164)) {
        EXPECT_EQ(s, ContactTableStatus::hash_mismatch) << "byte " << i;
      }
    }
  }
}

TEST(ContactTableFormat, TruncatedOrLongerBuffersAreRejected) {
  const std::vector<std::uint8_t> good = bytes_of(small_table());
  for (const std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{8}, std::size_t{175}, std::size_t{176},
                              good.size() / 2, good.size() - 8, good.size() - 1}) {
    const std::vector<std::uint8_t> b(good.begin(), good.begin() + static_cast<long>(n));
    EXPECT_EQ(parse(b), ContactTableStatus::truncated) << n << " bytes";
  }
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(parse(longer), ContactTableStatus::trailing_bytes);
  std::vector<std::uint8_t> none;
  auto t = std::make_unique<model::ContactTable>();
  t->row_count = 5;
  EXPECT_EQ(model::parse_contact_table(none, *t), ContactTableStatus::truncated);
  EXPECT_EQ(t->row_count, 0);  // left empty on failure
}

TEST(ContactTableFormat, EachHeaderDefectHasItsOwnStatus) {
  const std::vector<std::uint8_t> good = bytes_of(small_table());
  std::vector<std::uint8_t> b = good;
  b[0] = 'X';
  EXPECT_EQ(parse(b), ContactTableStatus::bad_magic);
  b = good;
  put_u32(b, 8, 2);  // version
  EXPECT_EQ(parse(b), ContactTableStatus::unsupported_version);
  b = good;
  put_u32(b, 12, 160);  // header bytes
  EXPECT_EQ(parse(b), ContactTableStatus::bad_layout);
  b = good;
  put_u32(b, 16, 0);  // rows
  EXPECT_EQ(parse(b), ContactTableStatus::bad_row_count);
  put_u32(b, 16, model::kContactTableMaxRows + 1);
  EXPECT_EQ(parse(b), ContactTableStatus::bad_row_count);
  b = good;
  put_u32(b, 16, 40);  // one row fewer than the bytes hold
  EXPECT_EQ(parse(b), ContactTableStatus::trailing_bytes);
  b = good;
  put_u32(b, 160, 312);  // row bytes
  rehash(b);
  EXPECT_EQ(parse(b), ContactTableStatus::bad_layout);
  b = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&b[168 + 5 * 320 + 16 + 8 + 24], &nan, 8);  // row 5, left point 0, rolling radius
  rehash(b);
  EXPECT_EQ(parse(b), ContactTableStatus::bad_value);
  b = good;
  put_u32(b, 168 + 320 + 16, 4);  // a point mask bit beyond the two slots
  rehash(b);
  EXPECT_EQ(parse(b), ContactTableStatus::bad_value);
  b = good;
  const double zero = 0.0;
  std::memcpy(&b[24], &zero, 8);  // grid step
  rehash(b);
  EXPECT_EQ(parse(b), ContactTableStatus::bad_value);
  std::vector<std::uint8_t> too_small(good.size() - 1);
  EXPECT_EQ(model::serialize_contact_table(small_table(), too_small), ContactTableStatus::buffer_too_small);
}

TEST(ContactTableFormat, AGridThatDoesNotHoldYZeroIsRefused) {
  // A table is laid about the track's centre line. A grid far from it (a fuzz finding: first index
  // -2^28, its ends' y then rounded outside the range; INT32_MIN, negated when the geometry is
  // derived) is refused; the grids that end at y = 0 on either side are taken (41 rows).
  const std::vector<std::uint8_t> good = bytes_of(small_table());
  for (const std::int32_t first : {std::numeric_limits<std::int32_t>::min(), -(1 << 28), -41, 1, 1 << 28}) {
    std::vector<std::uint8_t> b = good;
    put_u32(b, 20, static_cast<std::uint32_t>(first));
    rehash(b);
    EXPECT_EQ(parse(b), ContactTableStatus::bad_value) << first;
  }
  for (const std::int32_t first : {-40, 0}) {
    std::vector<std::uint8_t> b = good;
    put_u32(b, 20, static_cast<std::uint32_t>(first));
    rehash(b);
    EXPECT_EQ(parse(b), ContactTableStatus::ok) << first;
  }
}

TEST(ContactTableFormat, ATableForAnotherTrackOrProfileIsAParameterMismatch) {
  const model::ContactTable& t = small_table();
  model::ContactTableParams expected = t.params;
  EXPECT_EQ(model::check_contact_table(t, expected, t.wheel_fingerprint, t.rail_fingerprint), ContactTableStatus::ok);
  expected.gauge_m = 1.437;
  EXPECT_EQ(model::check_contact_table(t, expected, t.wheel_fingerprint, t.rail_fingerprint),
            ContactTableStatus::parameter_mismatch);
  expected = t.params;
  EXPECT_EQ(model::check_contact_table(t, expected, t.wheel_fingerprint ^ 1u, t.rail_fingerprint),
            ContactTableStatus::parameter_mismatch);
  EXPECT_NE(std::string(model::contact_table_status_name(ContactTableStatus::hash_mismatch)).find("hash"),
            std::string::npos);
}

TEST(ContactTableLookup, ExactAtRowsLinearBetweenAndClampedAndFlaggedOutside) {
  const model::ContactTable& t = small_table();
  for (const int i : {0, 7, 20, 33, 40}) {
    const model::ContactLookup l = model::lookup_contact(t, t.y_at(i));
    EXPECT_EQ(l.flags, model::kContactLookupInRange);
    EXPECT_NEAR(l.row.roll_rad, t.rows[static_cast<std::size_t>(i)].roll_rad, 1e-18) << i;
    const int k = model::touching_point(t.rows[static_cast<std::size_t>(i)].wheel[1]);
    ASSERT_GE(k, 0);
    EXPECT_NEAR(l.row.wheel[1].point[static_cast<std::size_t>(k)].rolling_radius_m,
                t.rows[static_cast<std::size_t>(i)].wheel[1].point[static_cast<std::size_t>(k)].rolling_radius_m, 1e-15)
        << i;
    EXPECT_EQ(l.row.wheel[1].present, t.rows[static_cast<std::size_t>(i)].wheel[1].present) << i;
  }
  // 30 % of the way from row 25 to row 26.
  const model::ContactTableRow& a = t.rows[25];
  const model::ContactTableRow& b = t.rows[26];
  const model::ContactLookup l = model::lookup_contact(t, t.y_at(25) + 0.3 * t.y_step_m);
  EXPECT_NEAR(l.row.vertical_m, a.vertical_m + 0.3 * (b.vertical_m - a.vertical_m), 1e-17);
  const int k = model::touching_point(a.wheel[0]);
  ASSERT_GE(k, 0);
  ASSERT_TRUE(b.wheel[0].has(k));
  const std::size_t ks = static_cast<std::size_t>(k);
  EXPECT_NEAR(l.row.wheel[0].point[ks].contact_angle_rad,
              a.wheel[0].point[ks].contact_angle_rad +
                  0.3 * (b.wheel[0].point[ks].contact_angle_rad - a.wheel[0].point[ks].contact_angle_rad),
              1e-14);
  EXPECT_NE(a.wheel[0].point[ks].contact_angle_rad, b.wheel[0].point[ks].contact_angle_rad);
  const model::ContactLookup below = model::lookup_contact(t, -0.01);
  EXPECT_EQ(below.flags, model::kContactLookupBelowRange);
  EXPECT_EQ(below.row.roll_rad, t.rows[0].roll_rad);
  const model::ContactLookup above = model::lookup_contact(t, 0.01);
  EXPECT_EQ(above.flags, model::kContactLookupAboveRange);
  EXPECT_EQ(above.row.roll_rad, t.rows[40].roll_rad);
  const model::ContactLookup nan = model::lookup_contact(t, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(nan.flags, model::kContactLookupNotFinite);
  EXPECT_EQ(nan.row.wheel[0].present, 0u);
  auto empty = std::make_unique<model::ContactTable>();
  EXPECT_EQ(model::lookup_contact(*empty, 0.0).flags, model::kContactLookupEmptyTable);
}

// A point present in one of two rows only is taken from that row in its half of the interval.
TEST(ContactTableLookup, APointPresentInOneRowOnlyIsTakenAsItIsInThatRowsHalf) {
  auto t = std::make_unique<model::ContactTable>();
  t->first_index = 0;
  t->y_step_m = 1e-3;
  t->row_count = 2;
  t->rows[0].wheel[0].present = 3u;
  t->rows[0].wheel[0].point[1].wheel_lateral_m = -0.03;
  t->rows[1].wheel[0].present = 1u;
  t->rows[0].wheel[0].point[0].wheel_lateral_m = 0.001;
  t->rows[1].wheel[0].point[0].wheel_lateral_m = 0.002;
  model::ContactLookup l = model::lookup_contact(*t, 0.4e-3);
  EXPECT_EQ(l.row.wheel[0].present, 3u);
  EXPECT_EQ(l.row.wheel[0].point[1].wheel_lateral_m, -0.03);
  EXPECT_NEAR(l.row.wheel[0].point[0].wheel_lateral_m, 0.0014, 1e-15);
  l = model::lookup_contact(*t, 0.6e-3);
  EXPECT_EQ(l.row.wheel[0].present, 1u);
}

// The mirror case: a point of the second row only is taken as it is there from the interval's
// middle on, and absent before it.
TEST(ContactTableLookup, APointPresentInTheSecondRowOnlyIsTakenInItsHalf) {
  auto t = std::make_unique<model::ContactTable>();
  t->first_index = 0;
  t->y_step_m = 1e-3;
  t->row_count = 2;
  t->rows[0].wheel[1].present = 1u;
  t->rows[1].wheel[1].present = 3u;
  t->rows[1].wheel[1].point[1].wheel_lateral_m = 0.03;
  model::ContactLookup l = model::lookup_contact(*t, 0.6e-3);
  EXPECT_EQ(l.row.wheel[1].present, 3u);
  EXPECT_EQ(l.row.wheel[1].point[1].wheel_lateral_m, 0.03);
  l = model::lookup_contact(*t, 0.4e-3);
  EXPECT_EQ(l.row.wheel[1].present, 1u);
}

// The bytes of S1002 on 60E1 1:40 (+-8 mm at 0.1 mm), hashed: committed from x86-64. The builder
// uses IEEE basic operations, sqrt and the deterministic functions only, so every target that
// runs this test must give the same bytes; a change of the builder changes them, in a commit
// that says why.
TEST(ContactTableFormat, S1002On60E1TableBytesMatchTheCommittedHash) {
  const std::vector<std::uint8_t> b = bytes_of(test::s1002_table(0.008, 1e-4));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(model::fnv1a64(b)));
  EXPECT_EQ(std::string(hex), "f14953c27e49872a") << "the table's bytes changed";
}
