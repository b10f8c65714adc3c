#include "derail/model/contact_geometry.hpp"

#include <cmath>
#include <utility>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/hertz_contact.hpp"
#include "derail/model/kalker_table.hpp"

namespace derail::model {
namespace {

// Relative curvatures of a point: A along x (the wheel's; the rail is straight lengthwise), B
// across (wheel and rail). Near-conformal points (B -> 0, the flange root on the gauge corner)
// are given an ellipse 1000 times longer across than along: far outside Kalker's table, whose end
// row then applies, but a finite Hertz size.
struct Curvatures {
  double A, B;
};
Curvatures relative_curvatures(const ContactPoint& p) {
  double A = 0.5 * p.wheel_longitudinal_curvature_1pm;
  double B = 0.5 * (p.wheel_transverse_curvature_1pm + p.rail_transverse_curvature_1pm);
  constexpr double kMaxRatio = 1000.0;
  if (!(B > A / kMaxRatio)) B = A / kMaxRatio;
  if (!(A > B / kMaxRatio)) A = B / kMaxRatio;
  return {A, B};
}

ContactPatch derive_patch(const ContactPoint& p, double s, double y_m, double roll_rad, double vertical_m) {
  ContactPatch c;
  c.lateral_m = p.track_lateral_m;
  c.rolling_radius_m = p.rolling_radius_m;
  c.sin_angle = deterministic_sin(p.contact_angle_rad);
  c.cos_angle = deterministic_cos(p.contact_angle_rad);
  c.rigid_height_m = vertical_m + roll_rad * (s * p.track_lateral_m - y_m) - p.gap_m;
  const Curvatures k = relative_curvatures(p);
  // Unit load over unit modulus: the semi-axes are then the shape factors of (N / E*)^(1/3).
  const HertzEllipse e = hertz_contact(1.0, k.A, k.B, 1.0).ellipse;
  c.hertz_scale = std::sqrt(e.a_m * e.b_m);
  c.kalker_row = kalker_row_coordinate(e.a_m / e.b_m);
  return c;
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

// Written in place: the tick's look-up builds no temporary patch to copy.
void lerp(const ContactPatch& a, const ContactPatch& b, double f, ContactPatch& out) {
  out.lateral_m = lerp(a.lateral_m, b.lateral_m, f);
  out.rolling_radius_m = lerp(a.rolling_radius_m, b.rolling_radius_m, f);
  out.sin_angle = lerp(a.sin_angle, b.sin_angle, f);
  out.cos_angle = lerp(a.cos_angle, b.cos_angle, f);
  out.rigid_height_m = lerp(a.rigid_height_m, b.rigid_height_m, f);
  out.hertz_scale = lerp(a.hertz_scale, b.hertz_scale, f);
  out.kalker_row = lerp(a.kalker_row, b.kalker_row, f);
}

bool finite(double v) { return v - v == 0.0; }

bool single(std::uint32_t present) { return (present & kSlotBits) == 1u || (present & kSlotBits) == 2u; }

void swap_slots(ContactGeometryRow& r, std::size_t side) {
  std::swap(r.patch[side][0], r.patch[side][1]);
  const std::uint32_t p = r.present[side];
  r.present[side] = (p & ~kSlotBits) | ((p & 1u) << 1) | ((p >> 1) & 1u);
}

// The table puts a point that moved more than its branch step along the wheel into the other slot.
// Where the one touching point of a row and the one of the next are in different slots, with no
// second point in either, it is one patch that swept fast across a nearly conformal stretch (the
// flange root on the gauge corner), not a jump with two patches: it keeps its slot, so the look-up
// interpolates it and the angle passes continuously from the root to the flank over the grid step.
void join_sweeping_patches(std::span<ContactGeometryRow> rows, int centre, std::size_t side) {
  for (const int step : {1, -1}) {
    bool parity = false;
    for (int i = centre + step; i >= 0 && i < static_cast<int>(rows.size()); i += step) {
      ContactGeometryRow& row = rows[static_cast<std::size_t>(i)];
      ContactGeometryRow& previous = rows[static_cast<std::size_t>(i - step)];
      if (parity) swap_slots(row, side);
      const std::uint32_t was = previous.present[side] & kSlotBits;
      if (single(was) && single(row.present[side]) && was != (row.present[side] & kSlotBits)) {
        swap_slots(row, side);
        parity = !parity;
        // The interval between the two rows is a sweep of that slot's patch; the flag sits on
        // the lower row of the interval.
        const int k = was == 1u ? 0 : 1;
        ContactGeometryRow& lower = rows[static_cast<std::size_t>(step > 0 ? i - 1 : i)];
        lower.present[side] |= 1u << (kSweepBit + k);
      }
    }
  }
}

}  // namespace

ContactGeometryRow derive_contact_geometry_row(const ContactTableRow& row, double y_m, double vertical_at_centre_m,
                                               double nominal_radius_m) {
  ContactGeometryRow out;
  out.lateral_position_m = y_m + nominal_radius_m * row.roll_rad;
  for (std::size_t side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const WheelContact& w = row.wheel[side];
    for (int k = 0; k < kContactPointsPerWheel; ++k) {
      if (!w.has(k)) continue;
      out.patch[side][static_cast<std::size_t>(k)] = derive_patch(w.point[static_cast<std::size_t>(k)], s, y_m,
                                                                  row.roll_rad, row.vertical_m - vertical_at_centre_m);
      out.present[side] |= 1u << k;
    }
  }
  return out;
}

ContactGeometry derive_contact_geometry(const ContactTable& table, std::uint64_t table_hash,
                                        std::span<ContactGeometryRow> rows) {
  ContactGeometry g;
  const int centre = -table.first_index;
  if (table.row_count <= 0 || centre < 0 || centre >= table.row_count ||
      rows.size() < static_cast<std::size_t>(table.row_count))
    return g;
  const double v0 = table.rows[static_cast<std::size_t>(centre)].vertical_m;
  for (int i = 0; i < table.row_count; ++i)
    rows[static_cast<std::size_t>(i)] = derive_contact_geometry_row(table.rows[static_cast<std::size_t>(i)],
                                                                    table.y_at(i), v0, table.params.nominal_radius_m);
  for (std::size_t side = 0; side < 2; ++side)
    join_sweeping_patches(rows.first(static_cast<std::size_t>(table.row_count)), centre, side);
  // One wheel profile and one rail profile for both sides: the right wheel at y is the left one at
  // -y, mirrored. The builder's two sides agree only to its solver's tolerance (~1e-10 m), which
  // would show as a left-right asymmetry of the forces; the left side is taken for both.
  if (2 * centre + 1 == table.row_count) {
    for (int i = 0; i <= centre; ++i) {  // row i and its mirror image take each other's left side
      ContactGeometryRow& a = rows[static_cast<std::size_t>(i)];
      ContactGeometryRow& b = rows[static_cast<std::size_t>(table.row_count - 1 - i)];
      // (The sweep marks stay with the left side, the one a mirrored look-up reads.)
      const std::uint32_t a_left = a.present[0] & kSlotBits, b_left = b.present[0] & kSlotBits;
      a.present[1] = b_left;
      a.patch[1] = b.patch[0];
      b.present[1] = a_left;
      b.patch[1] = a.patch[0];
    }
    g.mirrored = true;
  }
  g.rows = rows.data();
  g.row_count = table.row_count;
  g.first_index = table.first_index;
  g.y_step_m = table.y_step_m;
  g.params = table.params;
  g.wheel_profile = table.wheel_profile;
  g.rail_profile = table.rail_profile;
  g.table_hash = table_hash;
  const WheelContact& left = table.rows[static_cast<std::size_t>(centre)].wheel[0];
  const int touching = touching_point(left);
  if (touching < 0) return ContactGeometry{};
  const Curvatures k = relative_curvatures(left.point[static_cast<std::size_t>(touching)]);
  g.centre_approach_scale = hertz_contact(1.0, k.A, k.B, 1.0).approach_m;
  return g;
}

namespace {

// A sweep between two rows: the cubic (Hermite) height through both with their slopes, the angle
// from its slope. dB/dposition is s tan(delta) (s = +1 left, -1 right: a right wheel moving left
// descends).
void sweep_between(const ContactPatch& pa, const ContactPatch& pb, double f, double span, std::size_t sd,
                   ContactPatch& out) {
  const double per_span = 1.0 / span;
  const double sign = sd == 0 ? 1.0 : -1.0;
  const double ma = sign * pa.sin_angle / pa.cos_angle * span, mb = sign * pb.sin_angle / pb.cos_angle * span;
  const double t = f, t2 = t * t, t3 = t2 * t;
  out.rigid_height_m = (2.0 * t3 - 3.0 * t2 + 1.0) * pa.rigid_height_m + (t3 - 2.0 * t2 + t) * ma +
                       (3.0 * t2 - 2.0 * t3) * pb.rigid_height_m + (t3 - t2) * mb;
  // The cubic's slope may overshoot the steeper end a little: no angle beyond the rows' own.
  const double cubic_slope = ((6.0 * t2 - 6.0 * t) * (pa.rigid_height_m - pb.rigid_height_m) +
                              (3.0 * t2 - 4.0 * t + 1.0) * ma + (3.0 * t2 - 2.0 * t) * mb) *
                             per_span;
  const double lo_slope = (ma < mb ? ma : mb) * per_span, hi_slope = (ma < mb ? mb : ma) * per_span;
  const double slope = sign * (cubic_slope < lo_slope ? lo_slope : (cubic_slope > hi_slope ? hi_slope : cubic_slope));
  const double norm = std::sqrt(1.0 + slope * slope);
  out.sin_angle = slope / norm;
  out.cos_angle = 1.0 / norm;
}

}  // namespace

void lookup_wheel_patches(const ContactGeometry& g, int side, double position_m, double shift_hint_m, WheelPatches& r) {
  if (side != 0 && g.mirrored) {
    lookup_wheel_patches(g, 0, -position_m, -shift_hint_m, r);
    r.table_shift_m = -r.table_shift_m;
    return;
  }
  // Every field is set here (absent slots to the default patch): `r` may hold an earlier look-up.
  r.present = 0;
  r.weight = {1.0, 1.0};
  r.table_shift_m = 0.0;
  r.beyond_table = false;
  const std::size_t sd = side == 0 ? 0 : 1;
  if (g.row_count <= 0 || g.rows == nullptr || !finite(position_m)) {
    r.patch = {};
    r.beyond_table = true;
    return;
  }
  const int last = g.row_count - 1;
  const ContactGeometryRow* end = nullptr;
  if (!(position_m > g.rows[0].lateral_position_m))
    end = &g.rows[0];
  else if (!(position_m < g.rows[last].lateral_position_m))
    end = &g.rows[last];
  if (end != nullptr) {
    r.present = end->present[sd] & kSlotBits;
    r.patch = end->patch[sd];
    r.table_shift_m = end == g.rows ? g.y_min_m() : g.y_max_m();
    r.beyond_table = position_m < g.rows[0].lateral_position_m || position_m > g.rows[last].lateral_position_m;
    return;
  }
  // rows[lo].position <= position < rows[lo + 1].position: from the row of the shift (the roll
  // moves the position by r0 (phi - phi_rigid) only, a row or two), walking to it.
  const double guess = shift_hint_m / g.y_step_m - static_cast<double>(g.first_index);
  int lo = guess > 0.0 ? (guess < static_cast<double>(last - 1) ? static_cast<int>(guess) : last - 1) : 0;
  while (lo > 0 && g.rows[lo].lateral_position_m > position_m) --lo;
  while (lo < last - 1 && !(g.rows[lo + 1].lateral_position_m > position_m)) ++lo;
  const int hi = lo + 1;
  const ContactGeometryRow& a = g.rows[lo];
  const ContactGeometryRow& b = g.rows[hi];
  const double span = b.lateral_position_m - a.lateral_position_m;
  const double per_span = 1.0 / span;  // per unit of position
  const double f = (position_m - a.lateral_position_m) * per_span;
  r.table_shift_m = (static_cast<double>(g.first_index + lo) + f) * g.y_step_m;
  for (int k = 0; k < kContactPointsPerWheel; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    const bool in_a = ((a.present[sd] >> k) & 1u) != 0, in_b = ((b.present[sd] >> k) & 1u) != 0;
    if (in_a && in_b) {
      const ContactPatch& pa = a.patch[sd][ks];
      const ContactPatch& pb = b.patch[sd][ks];
      lerp(pa, pb, f, r.patch[ks]);
      if (((a.present[sd] >> (kSweepBit + k)) & 1u) != 0) sweep_between(pa, pb, f, span, sd, r.patch[ks]);
    } else if (in_a || in_b) {
      // Present in one row only: a patch that begins or ends there (a second minimum of the gap
      // that appears within the tolerance, or two minima of a nearly conformal tread that merge).
      // Its row's values, its load faded out across the interval so that no loaded patch vanishes
      // at once.
      r.patch[ks] = in_a ? a.patch[sd][ks] : b.patch[sd][ks];
      r.weight[ks] = in_a ? 1.0 - f : f;
    } else {
      r.patch[ks] = ContactPatch{};
      continue;
    }
    r.present |= 1u << k;
  }
}

}  // namespace derail::model
