#include "derail/profiles/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "derail/model/deterministic_math.hpp"

namespace derail::profiles {
namespace {

// The wheelset's pose seen from one side: its shift and roll in that side's frame (sigma y, sigma phi).
struct Pose {
  double shift_m = 0.0;
  double sin_roll = 0.0, cos_roll = 1.0;
  double one_minus_cos = 0.0;  // 1 - cos(roll) without cancellation
};

Pose pose_of(int side, double y_m, double roll_rad) {
  const double sigma = side == 0 ? 1.0 : -1.0;
  const double r = sigma * roll_rad;
  Pose p;
  p.shift_m = sigma * y_m;
  p.sin_roll = model::deterministic_sin(r);
  p.cos_roll = model::deterministic_cos(r);
  p.one_minus_cos = p.sin_roll * p.sin_roll / (1.0 + p.cos_roll);
  return p;
}

// The vertical gap at wheel profile point s and its derivatives.
struct GapPoint {
  bool valid = false;  // a rail under the point
  double s_m = 0.0, g_m = 0.0, dg = 0.0, d2g_1pm = 0.0;
  double dg_droll_m = 0.0;  // d(gap)/d(roll in this side's frame), the wheel point held
  double q_m = 0.0;
  ProfileSample wheel;
  RailHeight rail;
};

class SideGap {
 public:
  SideGap(const PlacedWheel& w, const PlacedRail& r, double r0) : wheel_(w), rail_(r), r0_(r0) {}

  // The stretch of the wheel profile that can be over the rail head in this pose (a little wider:
  // the roll moves points laterally by at most |sin roll| times their radius).
  void over_rail(const Pose& pose, double& s_lo, double& s_hi) const {
    const double margin = std::fabs(pose.sin_roll) * (r0_ + 0.1) + 1e-3;
    s_lo = rail_.q_min_m() - pose.shift_m - wheel_.taping_q_m - margin;
    s_hi = rail_.q_max_m() - pose.shift_m - wheel_.taping_q_m + margin;
  }

  // Wheel point (p, F) hung from the axle and rolled: q = shift + cos p + sin (r0 + F),
  // z = axle height - r0 + sin p + r0 (1 - cos) - cos F; the gap is z less the rail's height
  // (axle height - r0 taken as 0 here: the solver lowers the wheelset afterwards).
  GapPoint at(double s, const Pose& pose, double& u_guess) const {
    GapPoint o;
    o.s_m = s;
    const ProfileSample f = wheel_.curve->at(s);
    const double p = wheel_.taping_q_m + s;
    const double rho = r0_ + f.z_m;
    const double q = pose.shift_m + pose.cos_roll * p + pose.sin_roll * rho;
    if (!rail_.height_at(q, u_guess, o.rail)) return o;
    u_guess = o.rail.u_m;
    const double z = pose.sin_roll * p + r0_ * pose.one_minus_cos - pose.cos_roll * f.z_m;
    const double dq = pose.cos_roll + pose.sin_roll * f.slope;
    const double dz = pose.sin_roll - pose.cos_roll * f.slope;
    const double d2q = pose.sin_roll * f.second_derivative_1pm;
    const double d2z = -pose.cos_roll * f.second_derivative_1pm;
    o.valid = true;
    o.q_m = q;
    o.wheel = f;
    o.g_m = z - o.rail.z_m;
    o.dg = dz - o.rail.slope * dq;
    o.d2g_1pm = d2z - o.rail.second_derivative_1pm * dq * dq - o.rail.slope * d2q;
    o.dg_droll_m = (pose.cos_roll * p + pose.sin_roll * rho) - o.rail.slope * (pose.cos_roll * rho - pose.sin_roll * p);
    return o;
  }

  double s_min() const { return wheel_.curve->y_min_m(); }
  double s_max() const { return wheel_.curve->y_max_m(); }

 private:
  const PlacedWheel& wheel_;
  const PlacedRail& rail_;
  double r0_;
};

// The minimum of the gap in [lo, hi] around the scan's best sample `mid`: Newton on dg/ds while
// dg changes sign over the bracket, golden section otherwise (a minimum at a profile end).
GapPoint refine(const SideGap& side, const Pose& pose, double lo, double hi, const GapPoint& mid) {
  double u = mid.rail.u_m;
  const GapPoint a = side.at(lo, pose, u);
  u = mid.rail.u_m;
  const GapPoint b = side.at(hi, pose, u);
  u = mid.rail.u_m;
  if (a.valid && b.valid && a.dg < 0.0 && b.dg > 0.0) {
    double x_lo = lo, x_hi = hi;
    GapPoint x = mid;
    for (int i = 0; i < 100; ++i) {
      if (x.dg < 0.0)
        x_lo = x.s_m;
      else if (x.dg > 0.0)
        x_hi = x.s_m;
      else
        break;
      double next = x.d2g_1pm > 0.0 ? x.s_m - x.dg / x.d2g_1pm : 0.5 * (x_lo + x_hi);
      if (!(next > x_lo && next < x_hi)) next = 0.5 * (x_lo + x_hi);
      if (next == x.s_m) break;
      const bool converged = std::fabs(next - x.s_m) <= 1e-14;
      const GapPoint y = side.at(next, pose, u);
      if (!y.valid) break;
      x = y;
      if (converged) break;
    }
    return x;
  }
  // Golden section on g (invalid points count as above everything).
  const auto value = [](const GapPoint& p) { return p.valid ? p.g_m : HUGE_VAL; };
  constexpr double kInvPhi = 0.6180339887498949;
  double x0 = lo, x3 = hi;
  double x1 = x3 - kInvPhi * (x3 - x0), x2 = x0 + kInvPhi * (x3 - x0);
  GapPoint p1 = side.at(x1, pose, u), p2 = side.at(x2, pose, u);
  for (int i = 0; i < 80 && x3 - x0 > 1e-13; ++i) {
    if (value(p1) <= value(p2)) {
      x3 = x2;
      x2 = x1;
      p2 = p1;
      x1 = x3 - kInvPhi * (x3 - x0);
      p1 = side.at(x1, pose, u);
    } else {
      x0 = x1;
      x1 = x2;
      p1 = p2;
      x2 = x0 + kInvPhi * (x3 - x0);
      p2 = side.at(x2, pose, u);
    }
  }
  GapPoint best = value(p1) <= value(p2) ? p1 : p2;
  for (const GapPoint* e : {&a, &b})
    if (value(*e) < value(best)) best = *e;
  return best;
}

// The local minima of the gap along the wheel, in the order of s, merged where the gap does
// not rise by the prominence between them.
class MinimaFinder {
 public:
  MinimaFinder(const SideGap& side, const ContactSearchOptions& o) : side_(side), o_(o) {
    const double span = side.s_max() - side.s_min();
    n_ = static_cast<int>(std::ceil(span / o.wheel_scan_step_m));
    samples_.resize(static_cast<std::size_t>(n_) + 1);
  }

  double s_at(int k) const { return k >= n_ ? side_.s_max() : side_.s_min() + k * o_.wheel_scan_step_m; }

  // Fills `minima` (s ascending); returns the index of the smallest, -1 if the wheel is over no rail.
  int find(const Pose& pose, std::vector<GapPoint>& minima) {
    minima.clear();
    // Only the samples that can be over the rail (the grid itself is fixed: the same points in every pose).
    double s_lo = 0.0, s_hi = 0.0;
    side_.over_rail(pose, s_lo, s_hi);
    const double h = o_.wheel_scan_step_m;
    const int k_lo = std::max(0, static_cast<int>(std::floor((s_lo - side_.s_min()) / h)));
    const int k_hi = std::min(n_, static_cast<int>(std::ceil((s_hi - side_.s_min()) / h)));
    double u = 0.0;  // rail point guess, carried along the scan
    for (int k = 0; k <= n_; ++k) {
      if (k < k_lo || k > k_hi)
        samples_[static_cast<std::size_t>(k)].valid = false;
      else
        samples_[static_cast<std::size_t>(k)] = side_.at(s_at(k), pose, u);
    }
    const auto valid = [&](int k) { return k >= 0 && k <= n_ && samples_[static_cast<std::size_t>(k)].valid; };
    const auto g = [&](int k) { return samples_[static_cast<std::size_t>(k)].g_m; };
    std::vector<int>& at = candidate_index_;
    at.clear();
    for (int k = 0; k <= n_; ++k) {
      if (!valid(k)) continue;
      const bool left_ok = k == 0 || (valid(k - 1) && g(k) <= g(k - 1));
      const bool right_ok = k == n_ || (valid(k + 1) && g(k) < g(k + 1));
      if (!left_ok || !right_ok) continue;
      const GapPoint m = refine(side_, pose, s_at(k > 0 ? k - 1 : 0), s_at(k < n_ ? k + 1 : n_),
                                samples_[static_cast<std::size_t>(k)]);
      if (!m.valid) continue;
      // Merge with the previous minimum unless the gap rises by the prominence between them.
      if (!minima.empty()) {
        double hill = -HUGE_VAL;
        for (int j = at.back() + 1; j < k; ++j) hill = std::max(hill, valid(j) ? g(j) : HUGE_VAL);
        if (hill - std::max(m.g_m, minima.back().g_m) < o_.prominence_m) {
          if (m.g_m < minima.back().g_m) {
            minima.back() = m;
            at.back() = k;
          }
          continue;
        }
      }
      minima.push_back(m);
      at.push_back(k);
    }
    int best = -1;
    for (std::size_t i = 0; i < minima.size(); ++i)
      if (best < 0 || minima[i].g_m < minima[static_cast<std::size_t>(best)].g_m) best = static_cast<int>(i);
    return best;
  }

 private:
  const SideGap& side_;
  const ContactSearchOptions& o_;
  int n_ = 0;
  std::vector<GapPoint> samples_;
  std::vector<int> candidate_index_;
};

model::ContactPoint contact_point(const GapPoint& p, double r0, double gap_m) {
  model::ContactPoint c;
  c.wheel_lateral_m = p.s_m;
  c.rail_lateral_m = p.rail.u_m;
  c.track_lateral_m = p.q_m;
  const double rho = r0 + p.wheel.z_m;
  c.rolling_radius_m = rho;
  c.contact_angle_rad = model::deterministic_atan(p.rail.slope);
  // The wheel surface in the rolling direction: a parallel circle of radius rho whose normal
  // makes the profile's angle with the radius, so its normal curvature is cos(angle) / rho.
  c.wheel_longitudinal_curvature_1pm = 1.0 / (std::sqrt(1.0 + p.wheel.slope * p.wheel.slope) * rho);
  // Convex > 0: the wheel lies above its profile curve (its radius excess points down), the rail below.
  c.wheel_transverse_curvature_1pm = -curvature_1pm(p.wheel);
  c.rail_transverse_curvature_1pm =
      -curvature_1pm(ProfileSample{p.rail.z_m, p.rail.slope, p.rail.second_derivative_1pm});
  c.gap_m = gap_m;
  return c;
}

}  // namespace

int SideContact::touching() const {
  int best = -1;
  for (int i = 0; i < count; ++i)
    if (best < 0 || point[static_cast<std::size_t>(i)].gap_m < point[static_cast<std::size_t>(best)].gap_m) best = i;
  return best;
}

WheelsetContact solve_contact(const WheelsetTrack& track, double y_m, const ContactSearchOptions& o) {
  WheelsetContact out;
  out.y_m = y_m;
  const double r0 = track.params.nominal_radius_m;
  const std::array<SideGap, 2> sides{SideGap(track.wheel[0], track.rail[0], r0),
                                     SideGap(track.wheel[1], track.rail[1], r0)};
  std::array<MinimaFinder, 2> finders{MinimaFinder(sides[0], o), MinimaFinder(sides[1], o)};
  std::array<std::vector<GapPoint>, 2> minima;
  std::array<int, 2> best{-1, -1};

  // f(roll) = gap of the left wheel - gap of the right one, increasing with roll (the left wheel
  // rises). At each wheel's smallest gap the gap's derivative in roll is that of the fixed wheel
  // point (the minimum's own shift along the wheel does not change it to first order).
  const auto evaluate = [&](double roll, double& f, double& df) {
    for (int side = 0; side < 2; ++side) {
      const std::size_t i = static_cast<std::size_t>(side);
      best[i] = finders[i].find(pose_of(side, y_m, roll), minima[i]);
      if (best[i] < 0) return false;
    }
    const GapPoint& l = minima[0][static_cast<std::size_t>(best[0])];
    const GapPoint& r = minima[1][static_cast<std::size_t>(best[1])];
    f = l.g_m - r.g_m;
    df = l.dg_droll_m + r.dg_droll_m;  // d(sigma roll)/d(roll) = +1 left, -1 right
    return true;
  };

  double lo = -o.roll_limit_rad, hi = o.roll_limit_rad, roll = 0.0, f = 0.0, df = 0.0;
  bool converged = false;
  for (int i = 0; i < 200; ++i) {
    if (!evaluate(roll, f, df)) return out;  // status no_contact
    if (f < 0.0)
      lo = roll;
    else if (f > 0.0)
      hi = roll;
    else {
      converged = true;
      break;
    }
    double next = df > 0.0 ? roll - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == roll || std::fabs(next - roll) <= 1e-16) {
      converged = std::fabs(f) <= 1e-12;
      break;
    }
    roll = next;
  }
  if (!converged || !(roll > -o.roll_limit_rad && roll < o.roll_limit_rad)) {
    out.status = ContactSearchStatus::roll_not_converged;
    return out;
  }

  out.roll_rad = roll;
  const double gap_l = minima[0][static_cast<std::size_t>(best[0])].g_m;
  const double gap_r = minima[1][static_cast<std::size_t>(best[1])].g_m;
  out.vertical_m = -0.5 * (gap_l + gap_r);
  for (std::size_t side = 0; side < 2; ++side) {
    const double g_min = minima[side][static_cast<std::size_t>(best[side])].g_m;
    // The points within the tolerance, the smallest gaps first if there are too many.
    std::vector<const GapPoint*> kept;
    for (const GapPoint& m : minima[side])
      if (m.g_m - g_min <= o.two_point_gap_m) kept.push_back(&m);
    std::stable_sort(kept.begin(), kept.end(), [](const GapPoint* a, const GapPoint* b) { return a->g_m < b->g_m; });
    if (kept.size() > static_cast<std::size_t>(kMaxPointsPerWheel)) kept.resize(kMaxPointsPerWheel);
    std::sort(kept.begin(), kept.end(), [](const GapPoint* a, const GapPoint* b) { return a->s_m > b->s_m; });
    SideContact& sc = out.side[side];
    sc.count = static_cast<int>(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) sc.point[k] = contact_point(*kept[k], r0, kept[k]->g_m - g_min);
  }
  out.status = ContactSearchStatus::ok;
  return out;
}

}  // namespace derail::profiles
