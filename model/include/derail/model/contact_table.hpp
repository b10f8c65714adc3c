#pragma once
// Precomputed wheel-rail contact geometry of one wheelset on its track, against the wheelset's
// lateral shift y: rows on a uniform grid of y, built on the host from real wheel and rail
// profiles (tools/profiles), stored as bytes, parsed and looked up allocation-free here.
//
// Conventions (as the model's): y lateral, + to the left; z up; roll + about x forward (the left
// wheel rises). Wheels by side: index 0 left, 1 right (wheel index = wheelset * 2 + side). The
// quantities of one wheel are given in that side's own frame, in which left and right are mirror
// images: lateral positions + outward (toward that rail's field side), contact angle > 0 where the
// normal force pushes the wheel toward the track centre (tread of a coned wheel and flange alike).
//
// Each wheel has up to two contact points. With rigid profiles one of them touches (gap 0, see
// touching_point()) and a second is reported where the gap has another local minimum within the
// builder's tolerance: the two-point regions (tread and flange root, or two places on a tread
// near the centre). The two slots hold contact branches by continuity, not by place: a point keeps
// the slot of the point it continues in the neighbouring row (toward y = 0), and a point that
// continues none takes the other slot, so interpolating a slot between two rows never blends two
// different patches. Which slot is on the tread and which on the flange depends on the row: tell
// them apart by the contact angle. Where the touching point jumps (from the tread to the flange
// root), both slots are present over the two-point region and the touching one changes between
// two rows of the grid: the table holds the jump as it is, nothing is smoothed.
//
// File format (version 1), all little-endian, IEEE 754 doubles, fixed layout:
//   header (168 bytes):  magic "DERAILCG" | u32 version | u32 header bytes (168) | u32 rows |
//                        i32 first grid index | f64 grid step | 8 f64 of ContactTableParams in
//                        declaration order | 24-byte wheel name | 24-byte rail name |
//                        u64 wheel profile fingerprint | u64 rail profile fingerprint |
//                        u32 row bytes (320) | u32 zero
//   rows (320 bytes each): f64 roll | f64 vertical | per side: u32 point mask | u32 zero |
//                        2 points x 9 f64 (ContactPoint in declaration order)
//   trailer:              u64 FNV-1a (64-bit) of every byte before it.
// Row i is at y = (first_index + i) * y_step_m, so a table centred on y = 0 has an exact 0 row
// and exactly opposite rows.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace derail::model {

inline constexpr int kContactTableMaxRows = 1024;  // e.g. -25 ... +25 mm at 0.05 mm
inline constexpr int kContactPointsPerWheel = 2;
inline constexpr std::uint32_t kContactTableFormatVersion = 1;
inline constexpr std::size_t kContactTableHeaderBytes = 168;
inline constexpr std::size_t kContactTableRowBytes = 320;
inline constexpr std::size_t kContactTableTrailerBytes = 8;
inline constexpr std::size_t kContactTableNameBytes = 24;

struct ContactPoint {
  double wheel_lateral_m = 0.0;    // on the wheel profile: from the taping line, + toward the field side
  double rail_lateral_m = 0.0;     // on the rail profile, in its own uninclined frame, + toward the field side
  double track_lateral_m = 0.0;    // from the track centre line, + outward
  double rolling_radius_m = 0.0;   // distance from the wheelset axis
  double contact_angle_rad = 0.0;  // of the common tangent against the track plane (see above)
  // Principal curvatures for Hertz, 1/m, > 0 where the surface is convex (its centre of curvature
  // inside the body): the wheel's in the rolling direction, cos(profile angle) / rolling radius;
  // the transverse ones of the wheel and rail profiles at the point (rail straight: 0 lengthwise).
  double wheel_longitudinal_curvature_1pm = 0.0;
  double wheel_transverse_curvature_1pm = 0.0;
  double rail_transverse_curvature_1pm = 0.0;
  double gap_m = 0.0;  // vertical separation of wheel and rail there: 0 at the touching point
};

struct WheelContact {
  std::uint32_t present = 0;  // bit k: point k exists
  std::array<ContactPoint, kContactPointsPerWheel> point{};
  bool has(int k) const { return ((present >> k) & 1u) != 0; }
};
// The present point with the smaller gap (the touching one); -1 if none.
int touching_point(const WheelContact& w);

struct ContactTableRow {
  double roll_rad = 0.0;                // wheelset roll in the track plane's frame
  double vertical_m = 0.0;              // axle height above the plane of the rail tops, less the nominal radius
  std::array<WheelContact, 2> wheel{};  // index = side: 0 left, 1 right
};

// The track and wheelset the table was built for (EN 13674-1 rail inclination, EN 13715 wheel
// frame; gauge as EN 13848: at 14 mm below the running surface).
struct ContactTableParams {
  double nominal_radius_m = 0.0;  // rolling radius at the taping line
  double gauge_m = 0.0;
  double gauge_depth_m = 0.0;  // below the top of the rails
  double flange_back_spacing_m = 0.0;
  double rail_inclination = 0.0;        // tan of the rails' cant toward the track centre (1:40: 0.025)
  double two_point_gap_m = 0.0;         // a second point is reported up to this gap
  double contact_half_spacing_m = 0.0;  // e0: half the lateral distance of the contact points at y = 0
  double taping_half_spacing_m = 0.0;   // the taping lines' distance from the wheelset centre
};

struct ContactTable {
  std::int32_t first_index = 0;  // row i is at y = (first_index + i) * y_step_m
  double y_step_m = 0.0;
  ContactTableParams params{};
  std::array<char, kContactTableNameBytes> wheel_profile{};  // NUL-padded ASCII
  std::array<char, kContactTableNameBytes> rail_profile{};
  std::uint64_t wheel_fingerprint = 0;
  std::uint64_t rail_fingerprint = 0;
  std::int32_t row_count = 0;
  std::array<ContactTableRow, kContactTableMaxRows> rows{};

  double y_at(int i) const { return static_cast<double>(first_index + i) * y_step_m; }
  double y_min_m() const { return y_at(0); }
  double y_max_m() const { return y_at(row_count - 1); }
};

enum class ContactTableStatus : std::uint8_t {
  ok,
  truncated,            // fewer bytes than the header and its row count need
  trailing_bytes,       // more bytes than that
  bad_magic,            // not a contact table
  unsupported_version,  // a format this build does not read
  bad_layout,           // header or row size not those of this version
  bad_row_count,        // 0 or more than kContactTableMaxRows
  hash_mismatch,        // content changed (corrupted): FNV-1a does not match
  bad_value,            // a non-finite or out-of-range value, reserved bits set, a grid without y = 0
  buffer_too_small,     // serialise: the output buffer is too short
  parameter_mismatch,   // check_contact_table: built for another wheel, rail or track
};
const char* contact_table_status_name(ContactTableStatus status);

// Bytes of a serialised table of `rows` rows.
constexpr std::size_t contact_table_bytes(int rows) {
  return kContactTableHeaderBytes + static_cast<std::size_t>(rows) * kContactTableRowBytes + kContactTableTrailerBytes;
}

// Writes contact_table_bytes(table.row_count) bytes to the front of `out`.
ContactTableStatus serialize_contact_table(const ContactTable& table, std::span<std::uint8_t> out);
// Reads a whole serialised table; on any error `out` is left empty (row_count 0).
ContactTableStatus parse_contact_table(std::span<const std::uint8_t> bytes, ContactTable& out);
// parameter_mismatch unless the table was built for exactly these profiles and this track
// (grid, tolerance and e0 not compared).
ContactTableStatus check_contact_table(const ContactTable& table, const ContactTableParams& expected,
                                       std::uint64_t wheel_fingerprint, std::uint64_t rail_fingerprint);

enum ContactLookupFlag : std::uint8_t {
  kContactLookupInRange = 0,
  kContactLookupBelowRange = 1u << 0,  // y below the first row: the first row returned
  kContactLookupAboveRange = 1u << 1,  // y above the last row: the last row returned
  kContactLookupNotFinite = 1u << 2,   // y NaN or infinite: an empty row (no contact) returned
  kContactLookupEmptyTable = 1u << 3,  // no rows: an empty row returned
};

struct ContactLookup {
  ContactTableRow row{};
  std::uint8_t flags = kContactLookupInRange;
};

// The row at lateral shift y: linear between the two rows around it, each field on its own. A
// point present in both rows is interpolated; present in one only (the ends of a two-point region)
// it is taken as it is from that row while y is in that row's half of the interval, else absent.
// No allocation, no exception.
ContactLookup lookup_contact(const ContactTable& table, double y_m);

}  // namespace derail::model
