#include "derail/profiles/contact_table_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "derail/model/physical_constants.hpp"

namespace derail::profiles {
namespace {

void copy_name(const std::string& name, std::array<char, model::kContactTableNameBytes>& out) {
  out.fill('\0');
  for (std::size_t i = 0; i < name.size() && i + 1 < out.size(); ++i) {
    const char c = name[i];
    out[i] = (c >= 32 && c < 127) ? c : '_';
  }
}

// The touching point and the other with the smallest gap (the search keeps them within the tolerance).
std::array<int, 2> two_points(const SideContact& s) {
  const int touching = s.touching();
  int other = -1;
  for (int i = 0; i < s.count; ++i) {
    if (i == touching) continue;
    if (other < 0 || s.point[static_cast<std::size_t>(i)].gap_m < s.point[static_cast<std::size_t>(other)].gap_m)
      other = i;
  }
  return {touching, other};
}

// Puts the points of `s` into the slots of `out`, continuing the branches of `previous` (the
// neighbouring row toward y = 0), or by position along the wheel (field side first) without one.
void assign_slots(const SideContact& s, const model::WheelContact* previous, model::WheelContact& out) {
  out = model::WheelContact{};
  const std::array<int, 2> pick = two_points(s);
  std::array<const model::ContactPoint*, 2> points{};
  int n = 0;
  for (int i : pick)
    if (i >= 0) points[static_cast<std::size_t>(n++)] = &s.point[static_cast<std::size_t>(i)];
  if (n == 2 && points[0]->wheel_lateral_m < points[1]->wheel_lateral_m) std::swap(points[0], points[1]);
  std::array<int, 2> slot{-1, -1};
  if (previous != nullptr) {
    // Greedy matching by distance along the wheel, the closest pair first.
    struct Pair {
      double d;
      int point, slot;
    };
    std::array<Pair, 4> pairs{};
    int m = 0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < model::kContactPointsPerWheel; ++k)
        if (previous->has(k)) {
          const double d = std::fabs(points[static_cast<std::size_t>(i)]->wheel_lateral_m -
                                     previous->point[static_cast<std::size_t>(k)].wheel_lateral_m);
          if (d <= kBranchStep_m) pairs[static_cast<std::size_t>(m++)] = {d, i, k};
        }
    std::stable_sort(pairs.begin(), pairs.begin() + m, [](const Pair& a, const Pair& b) { return a.d < b.d; });
    std::array<bool, 2> used{false, false};
    for (int j = 0; j < m; ++j) {
      const Pair& p = pairs[static_cast<std::size_t>(j)];
      if (slot[static_cast<std::size_t>(p.point)] >= 0 || used[static_cast<std::size_t>(p.slot)]) continue;
      slot[static_cast<std::size_t>(p.point)] = p.slot;
      used[static_cast<std::size_t>(p.slot)] = true;
    }
    // New branches: a slot free in the previous row first, then any free one.
    for (int i = 0; i < n; ++i) {
      if (slot[static_cast<std::size_t>(i)] >= 0) continue;
      int choice = -1;
      for (int k = 0; k < 2 && choice < 0; ++k)
        if (!used[static_cast<std::size_t>(k)] && !previous->has(k)) choice = k;
      for (int k = 0; k < 2 && choice < 0; ++k)
        if (!used[static_cast<std::size_t>(k)]) choice = k;
      slot[static_cast<std::size_t>(i)] = choice;
      used[static_cast<std::size_t>(choice)] = true;
    }
  } else {
    for (int i = 0; i < n; ++i) slot[static_cast<std::size_t>(i)] = i;
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(slot[static_cast<std::size_t>(i)]);
    out.point[k] = *points[static_cast<std::size_t>(i)];
    out.present |= 1u << k;
  }
}

}  // namespace

double rolling_radius_difference_m(const model::ContactTableRow& row) {
  const int l = model::touching_point(row.wheel[0]);
  const int r = model::touching_point(row.wheel[1]);
  if (l < 0 || r < 0) return std::numeric_limits<double>::quiet_NaN();
  return row.wheel[0].point[static_cast<std::size_t>(l)].rolling_radius_m -
         row.wheel[1].point[static_cast<std::size_t>(r)].rolling_radius_m;
}

ContactTableBuild build_contact_table(const WheelsetTrack& track, const ContactTableOptions& o) {
  ContactTableBuild b;
  if (!(o.y_step_m > 0.0) || !(o.y_max_m >= 0.0) || !std::isfinite(o.y_step_m) || !std::isfinite(o.y_max_m)) {
    b.error = "the grid step must be > 0 and the range >= 0";
    return b;
  }
  const double half_rows = std::round(o.y_max_m / o.y_step_m);
  if (2.0 * half_rows + 1.0 > static_cast<double>(model::kContactTableMaxRows)) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "%.0f rows (+-%.3f mm at %.4f mm) exceed the table's capacity of %d",
                  2.0 * half_rows + 1.0, o.y_max_m * 1000.0, o.y_step_m * 1000.0, model::kContactTableMaxRows);
    b.error = msg;
    return b;
  }
  const int half = static_cast<int>(half_rows);
  auto t = std::make_unique<model::ContactTable>();
  t->first_index = -half;
  t->y_step_m = o.y_step_m;
  t->row_count = 2 * half + 1;
  const TrackParams& p = track.params;
  t->params.nominal_radius_m = p.nominal_radius_m;
  t->params.gauge_m = p.gauge_m;
  t->params.gauge_depth_m = p.gauge_depth_m;
  t->params.flange_back_spacing_m = p.flange_back_spacing_m;
  t->params.rail_inclination = p.rail_inclination;
  t->params.two_point_gap_m = o.search.two_point_gap_m;
  t->params.taping_half_spacing_m = 0.5 * (track.wheel[0].taping_q_m + track.wheel[1].taping_q_m);
  copy_name(track.wheel[0].curve->name(), t->wheel_profile);
  copy_name(track.rail[0].curve().name(), t->rail_profile);
  t->wheel_fingerprint = track.wheel[0].curve->fingerprint();
  t->rail_fingerprint = track.rail[0].curve().fingerprint();

  // Rows outward from the centre, so each can continue the branches of its inner neighbour.
  std::vector<int> order{half};
  for (int k = 1; k <= half; ++k) {
    order.push_back(half + k);
    order.push_back(half - k);
  }
  for (int i : order) {
    const double y = t->y_at(i);
    const WheelsetContact c = solve_contact(track, y, o.search);
    if (!c.ok()) {
      char msg[160];
      std::snprintf(
          msg, sizeof msg, "no rigid contact at y = %.4f mm (%s)", y * 1000.0,
          c.status == ContactSearchStatus::no_contact ? "a wheel is over no rail" : "the roll did not converge");
      b.error = msg;
      return b;
    }
    model::ContactTableRow& row = t->rows[static_cast<std::size_t>(i)];
    row.roll_rad = c.roll_rad;
    row.vertical_m = c.vertical_m;
    const model::ContactTableRow* inner =
        i == half ? nullptr : &t->rows[static_cast<std::size_t>(i > half ? i - 1 : i + 1)];
    for (std::size_t side = 0; side < 2; ++side)
      assign_slots(c.side[side], inner != nullptr ? &inner->wheel[side] : nullptr, row.wheel[side]);
    if (i == half) {
      const int l = model::touching_point(row.wheel[0]), r = model::touching_point(row.wheel[1]);
      t->params.contact_half_spacing_m = 0.5 * (row.wheel[0].point[static_cast<std::size_t>(l)].track_lateral_m +
                                                row.wheel[1].point[static_cast<std::size_t>(r)].track_lateral_m);
    }
  }
  b.ok = true;
  b.table = std::move(t);
  return b;
}

ContactTableSummary summarize_contact_table(const model::ContactTable& t) {
  ContactTableSummary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.flange_contact_y_m = nan;
  s.first_two_point_y_m = nan;
  constexpr double kFlank_rad = 45.0 * model::kPi / 180.0;
  for (int i = 0; i < t.row_count; ++i) {
    const model::ContactTableRow& row = t.rows[static_cast<std::size_t>(i)];
    const double y = t.y_at(i);
    for (const model::WheelContact& w : row.wheel)
      for (int k = 0; k < model::kContactPointsPerWheel; ++k)
        // Mirror images tie: keep the y >= 0 one.
        if (w.has(k) &&
            (w.point[static_cast<std::size_t>(k)].contact_angle_rad > s.largest_contact_angle_rad + 1e-9 ||
             (y >= 0.0 &&
              w.point[static_cast<std::size_t>(k)].contact_angle_rad >= s.largest_contact_angle_rad - 1e-9 &&
              s.largest_contact_angle_y_m < 0.0))) {
          s.largest_contact_angle_rad = w.point[static_cast<std::size_t>(k)].contact_angle_rad;
          s.largest_contact_angle_y_m = y;
        }
    if (y < 0.0) continue;
    const model::WheelContact& left = row.wheel[0];
    if (left.present == 3u) {
      if (s.two_point_rows == 0) s.first_two_point_y_m = y;
      ++s.two_point_rows;
    }
    const int k = model::touching_point(left);
    if (std::isnan(s.flange_contact_y_m) && k >= 0 &&
        left.point[static_cast<std::size_t>(k)].contact_angle_rad >= kFlank_rad)
      s.flange_contact_y_m = y;
  }
  return s;
}

}  // namespace derail::profiles
