#include "derail/model/contact_table.hpp"
#include "derail/model/fnv1a.hpp"

#include <bit>

namespace derail::model {
namespace {

constexpr std::array<std::uint8_t, 8> kMagic{'D', 'E', 'R', 'A', 'I', 'L', 'C', 'G'};
// magic, version, header bytes, rows, first index, step, 8 parameters, 2 names, 2 fingerprints,
// row bytes, zero; and a row: roll, vertical, per side a mask, a zero and 2 x 9 doubles.
// NOLINTNEXTLINE(bugprone-implicit-widening-of-multiplication-result): constants the compiler checks
static_assert(8 + 4 * 4 + 8 + 8 * 8 + 2 * kContactTableNameBytes + 2 * 8 + 2 * 4 == kContactTableHeaderBytes);
static_assert(2 * 8 + 2 * (2 * 4 + kContactPointsPerWheel * 9 * 8) == kContactTableRowBytes);

bool starts_with_magic(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kMagic.size()) return false;
  for (std::size_t i = 0; i < kMagic.size(); ++i)
    if (bytes[i] != kMagic[i]) return false;
  return true;
}

bool finite(double v) { return v - v == 0.0; }  // false for NaN and infinities

// Explicit little-endian writing and reading, whatever the target's byte order.
struct Writer {
  std::uint8_t* p;
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void bytes(const char* s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) *p++ = static_cast<std::uint8_t>(s[i]);
  }
};

struct Reader {
  const std::uint8_t* p;
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(*p++) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(*p++) << (8 * i);
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  void bytes(char* s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>(*p++);
  }
};

// The fields of a point and of the parameters, in declaration (= file) order: what is written,
// read and interpolated.
constexpr std::array kPointFields{&ContactPoint::wheel_lateral_m,
                                  &ContactPoint::rail_lateral_m,
                                  &ContactPoint::track_lateral_m,
                                  &ContactPoint::rolling_radius_m,
                                  &ContactPoint::contact_angle_rad,
                                  &ContactPoint::wheel_longitudinal_curvature_1pm,
                                  &ContactPoint::wheel_transverse_curvature_1pm,
                                  &ContactPoint::rail_transverse_curvature_1pm,
                                  &ContactPoint::gap_m};
constexpr std::array kParamFields{
    &ContactTableParams::nominal_radius_m,       &ContactTableParams::gauge_m,
    &ContactTableParams::gauge_depth_m,          &ContactTableParams::flange_back_spacing_m,
    &ContactTableParams::rail_inclination,       &ContactTableParams::two_point_gap_m,
    &ContactTableParams::contact_half_spacing_m, &ContactTableParams::taping_half_spacing_m};

template <class Object, class Fields, class F>
void for_each_field(Object& object, const Fields& fields, F&& f) {
  for (const auto member : fields) f(object.*member);
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

ContactPoint lerp(const ContactPoint& a, const ContactPoint& b, double f) {
  ContactPoint out;
  for (const auto member : kPointFields) out.*member = lerp(a.*member, b.*member, f);
  return out;
}

ContactTableStatus fail(ContactTable& out, ContactTableStatus s) {
  out.row_count = 0;
  return s;
}

}  // namespace

int touching_point(const WheelContact& w) {
  int best = -1;
  for (int k = 0; k < kContactPointsPerWheel; ++k) {
    if (w.has(k) &&
        (best < 0 || w.point[static_cast<std::size_t>(k)].gap_m < w.point[static_cast<std::size_t>(best)].gap_m))
      best = k;
  }
  return best;
}

const char* contact_table_status_name(ContactTableStatus status) {
  switch (status) {
    case ContactTableStatus::ok: return "ok";
    case ContactTableStatus::truncated: return "truncated: fewer bytes than the header and row count need";
    case ContactTableStatus::trailing_bytes: return "trailing bytes after the table";
    case ContactTableStatus::bad_magic: return "not a contact table (bad magic)";
    case ContactTableStatus::unsupported_version: return "unsupported format version";
    case ContactTableStatus::bad_layout: return "header or row size not those of this format version";
    case ContactTableStatus::bad_row_count: return "row count 0 or above the capacity";
    case ContactTableStatus::hash_mismatch: return "content hash mismatch (corrupted table)";
    case ContactTableStatus::bad_value: return "non-finite or out-of-range value";
    case ContactTableStatus::buffer_too_small: return "output buffer too small";
    case ContactTableStatus::parameter_mismatch: return "table built for another wheel, rail or track";
  }
  return "unknown status";
}

ContactTableStatus serialize_contact_table(const ContactTable& t, std::span<std::uint8_t> out) {
  if (t.row_count <= 0 || t.row_count > kContactTableMaxRows) return ContactTableStatus::bad_row_count;
  const std::size_t size = contact_table_bytes(t.row_count);
  if (out.size() < size) return ContactTableStatus::buffer_too_small;
  Writer w{out.data()};
  for (const std::uint8_t b : kMagic) *w.p++ = b;
  w.u32(kContactTableFormatVersion);
  w.u32(static_cast<std::uint32_t>(kContactTableHeaderBytes));
  w.u32(static_cast<std::uint32_t>(t.row_count));
  w.u32(static_cast<std::uint32_t>(t.first_index));
  w.f64(t.y_step_m);
  for_each_field(t.params, kParamFields, [&](double v) { w.f64(v); });
  w.bytes(t.wheel_profile.data(), kContactTableNameBytes);
  w.bytes(t.rail_profile.data(), kContactTableNameBytes);
  w.u64(t.wheel_fingerprint);
  w.u64(t.rail_fingerprint);
  w.u32(static_cast<std::uint32_t>(kContactTableRowBytes));
  w.u32(0);
  for (int i = 0; i < t.row_count; ++i) {
    const ContactTableRow& r = t.rows[static_cast<std::size_t>(i)];
    w.f64(r.roll_rad);
    w.f64(r.vertical_m);
    for (const WheelContact& wc : r.wheel) {
      w.u32(wc.present);
      w.u32(0);
      for (const ContactPoint& p : wc.point) for_each_field(p, kPointFields, [&](double v) { w.f64(v); });
    }
  }
  w.u64(fnv1a64(out.first(size - kContactTableTrailerBytes)));
  return ContactTableStatus::ok;
}

ContactTableStatus parse_contact_table(std::span<const std::uint8_t> bytes, ContactTable& out) {
  out.row_count = 0;
  if (bytes.size() < kContactTableHeaderBytes + kContactTableTrailerBytes)
    return fail(out, bytes.size() >= kMagic.size() && !starts_with_magic(bytes) ? ContactTableStatus::bad_magic
                                                                                : ContactTableStatus::truncated);
  if (!starts_with_magic(bytes)) return fail(out, ContactTableStatus::bad_magic);
  Reader r{bytes.data() + kMagic.size()};
  if (r.u32() != kContactTableFormatVersion) return fail(out, ContactTableStatus::unsupported_version);
  if (r.u32() != kContactTableHeaderBytes) return fail(out, ContactTableStatus::bad_layout);
  const std::uint32_t rows = r.u32();
  if (rows == 0 || rows > static_cast<std::uint32_t>(kContactTableMaxRows))
    return fail(out, ContactTableStatus::bad_row_count);
  const std::size_t size = contact_table_bytes(static_cast<int>(rows));
  if (bytes.size() < size) return fail(out, ContactTableStatus::truncated);
  if (bytes.size() > size) return fail(out, ContactTableStatus::trailing_bytes);
  {
    Reader layout{bytes.data() + kContactTableHeaderBytes - 8};
    if (layout.u32() != kContactTableRowBytes) return fail(out, ContactTableStatus::bad_layout);
  }
  Reader trailer{bytes.data() + size - kContactTableTrailerBytes};
  if (trailer.u64() != fnv1a64(bytes.first(size - kContactTableTrailerBytes)))
    return fail(out, ContactTableStatus::hash_mismatch);

  out.first_index = static_cast<std::int32_t>(r.u32());
  out.y_step_m = r.f64();
  bool ok = finite(out.y_step_m) && out.y_step_m > 0.0;
  // The grid holds y = 0 (a table is laid about the track's centre line, as the builder lays it):
  // its indices stay within the row count of 0, so none overflows and both ends' y are exact
  // enough for a look-up to find them in range.
  const long long last = static_cast<long long>(out.first_index) + static_cast<long long>(rows) - 1;
  ok = ok && out.first_index <= 0 && last >= 0;
  for_each_field(out.params, kParamFields, [&](double& v) {
    v = r.f64();
    ok = ok && finite(v);
  });
  ok = ok && out.params.nominal_radius_m > 0.0;
  r.bytes(out.wheel_profile.data(), kContactTableNameBytes);
  r.bytes(out.rail_profile.data(), kContactTableNameBytes);
  ok = ok && out.wheel_profile.back() == '\0' && out.rail_profile.back() == '\0';
  out.wheel_fingerprint = r.u64();
  out.rail_fingerprint = r.u64();
  r.u32();  // row bytes, checked above
  ok = ok && r.u32() == 0;
  for (std::uint32_t i = 0; i < rows; ++i) {
    ContactTableRow& row = out.rows[i];
    row.roll_rad = r.f64();
    row.vertical_m = r.f64();
    ok = ok && finite(row.roll_rad) && finite(row.vertical_m);
    for (WheelContact& wc : row.wheel) {
      wc.present = r.u32();
      ok = ok && wc.present <= 3u && r.u32() == 0;
      for (ContactPoint& p : wc.point)
        for_each_field(p, kPointFields, [&](double& v) {
          v = r.f64();
          ok = ok && finite(v);
        });
    }
  }
  if (!ok) return fail(out, ContactTableStatus::bad_value);
  out.row_count = static_cast<std::int32_t>(rows);
  return ContactTableStatus::ok;
}

ContactTableStatus check_contact_table(const ContactTable& t, const ContactTableParams& e,
                                       std::uint64_t wheel_fingerprint, std::uint64_t rail_fingerprint) {
  const ContactTableParams& p = t.params;
  const bool same = p.nominal_radius_m == e.nominal_radius_m && p.gauge_m == e.gauge_m &&
                    p.gauge_depth_m == e.gauge_depth_m && p.flange_back_spacing_m == e.flange_back_spacing_m &&
                    p.rail_inclination == e.rail_inclination && t.wheel_fingerprint == wheel_fingerprint &&
                    t.rail_fingerprint == rail_fingerprint;
  return same ? ContactTableStatus::ok : ContactTableStatus::parameter_mismatch;
}

ContactLookup lookup_contact(const ContactTable& t, double y_m) {
  ContactLookup r;
  if (t.row_count <= 0 || t.row_count > kContactTableMaxRows) {
    r.flags = kContactLookupEmptyTable;
    return r;
  }
  if (!finite(y_m)) {
    r.flags = kContactLookupNotFinite;
    return r;
  }
  const int last = t.row_count - 1;
  const double u = y_m / t.y_step_m - static_cast<double>(t.first_index);
  if (!(u > 0.0)) {
    r.row = t.rows[0];
    if (u < 0.0) r.flags = kContactLookupBelowRange;
    return r;
  }
  if (u >= static_cast<double>(last)) {
    r.row = t.rows[static_cast<std::size_t>(last)];
    if (u > static_cast<double>(last)) r.flags = kContactLookupAboveRange;
    return r;
  }
  const int i = static_cast<int>(u);  // 0 <= i < last: truncation is floor here
  const double f = u - static_cast<double>(i);
  const ContactTableRow& a = t.rows[static_cast<std::size_t>(i)];
  const ContactTableRow& b = t.rows[static_cast<std::size_t>(i) + 1];
  r.row.roll_rad = lerp(a.roll_rad, b.roll_rad, f);
  r.row.vertical_m = lerp(a.vertical_m, b.vertical_m, f);
  for (std::size_t side = 0; side < 2; ++side) {
    const WheelContact& wa = a.wheel[side];
    const WheelContact& wb = b.wheel[side];
    WheelContact& w = r.row.wheel[side];
    for (int k = 0; k < kContactPointsPerWheel; ++k) {
      const std::size_t ks = static_cast<std::size_t>(k);
      if (wa.has(k) && wb.has(k)) {
        w.point[ks] = lerp(wa.point[ks], wb.point[ks], f);
      } else if (wa.has(k) && f < 0.5) {
        w.point[ks] = wa.point[ks];
      } else if (wb.has(k) && f >= 0.5) {
        w.point[ks] = wb.point[ks];
      } else {
        continue;
      }
      w.present |= 1u << k;
    }
  }
  return r;
}

}  // namespace derail::model
