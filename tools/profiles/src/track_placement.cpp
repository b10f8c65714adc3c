#include "derail/profiles/track_placement.hpp"

#include <cmath>
#include <cstdio>

namespace derail::profiles {
namespace {

constexpr double kScanStep_m = 5e-5;  // walks along a profile, then bisection to the exact point

std::string mm_text(double v_m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f mm", v_m * 1000.0);
  return buf;
}

bool finite(double v) { return std::isfinite(v); }

// Bisection of a sign change of f on [a, b] (f(a) and f(b) of opposite signs or zero) to the last bit.
template <class F>
double bisect(F&& f, double a, double b) {
  const bool fa_negative = f(a) < 0.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    if (!(m > a && m < b) && !(m < a && m > b)) break;  // no double left between a and b
    if ((f(m) < 0.0) == fa_negative)
      a = m;
    else
      b = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

double PlacedRail::q_of(double u) const { return q0_ + u * c_ - curve_->at(u).z_m * s_; }
double PlacedRail::z_of(double u) const { return z0_ + u * s_ + curve_->at(u).z_m * c_; }

std::string PlacedRail::place(std::shared_ptr<const ProfileCurve> rail, const TrackParams& p) {
  curve_ = std::move(rail);
  const double t = p.rail_inclination;
  c_ = 1.0 / std::sqrt(1.0 + t * t);
  s_ = t * c_;
  q0_ = z0_ = 0.0;
  const double lo = curve_->y_min_m(), hi = curve_->y_max_m();
  const auto dz = [&](double u) { return s_ + curve_->at(u).slope * c_; };  // dz/du of the turned rail

  // Top of the turned head: the highest sample, then the zero of dz/du beside it.
  const int samples = static_cast<int>(std::ceil((hi - lo) / kScanStep_m));
  const auto sample_u = [&](int k) { return k >= samples ? hi : lo + k * kScanStep_m; };
  int best = 0;
  double best_z = z_of(lo);
  for (int k = 1; k <= samples; ++k) {
    const double z = z_of(sample_u(k));
    if (z > best_z) best_z = z, best = k;
  }
  u_top_ = sample_u(best);
  if (dz(u_top_) > 0.0 && best < samples)
    u_top_ = bisect(dz, u_top_, sample_u(best + 1));
  else if (dz(u_top_) < 0.0 && best > 0)
    u_top_ = bisect(dz, sample_u(best - 1), u_top_);
  const double z_top = z_of(u_top_);

  // Gauge point: walking from the top toward the gauge side (smaller u), the first point
  // gauge_depth below the top.
  const double target = z_top - p.gauge_depth_m;
  const auto above = [&](double u) { return z_of(u) - target; };
  for (double u = u_top_;;) {
    const double next = u - kScanStep_m < lo ? lo : u - kScanStep_m;
    if (next == u)
      return "rail profile " + curve_->name() + " does not reach " + mm_text(p.gauge_depth_m) +
             " below its top on the gauge side (its first point is " + mm_text(z_top - z_of(lo)) + " below)";
    if (above(next) <= 0.0) {
      u_gauge_ = bisect(above, next, u);
      break;
    }
    u = next;
  }

  // Where the turned rail is a graph no steeper than kMaxRailSlope, walking out from the top
  // and bisecting to the last point that is.
  const auto graph = [&](double v) {
    const double w1 = curve_->at(v).slope;
    const double dq = c_ - w1 * s_;
    return dq > 0.0 && std::fabs(s_ + w1 * c_) <= kMaxRailSlope * dq;
  };
  const auto limit = [&](double step, double end) {
    double ok = u_top_;
    while (true) {
      double next = ok + step;
      const bool past_end = step < 0.0 ? next <= end : next >= end;
      if (past_end) next = end;
      if (!graph(next)) {
        double bad = next;
        for (int i = 0; i < 200; ++i) {
          const double m = 0.5 * (ok + bad);
          if (m == ok || m == bad) break;
          if (graph(m))
            ok = m;
          else
            bad = m;
        }
        return ok;
      }
      ok = next;
      if (past_end) return ok;
    }
  };
  u_lo_ = limit(-kScanStep_m, lo);
  u_hi_ = limit(kScanStep_m, hi);

  q0_ = 0.5 * p.gauge_m - q_of(u_gauge_);
  z0_ = -z_top;
  q_lo_ = q_of(u_lo_);
  q_hi_ = q_of(u_hi_);
  return "";
}

bool PlacedRail::height_at(double q, double u_guess, RailHeight& out) const {
  if (!(q >= q_lo_ && q <= q_hi_)) return false;
  // Safeguarded Newton on q_of(u) = q (increasing in u on [u_lo, u_hi]), bisection when a step
  // would leave the bracket.
  double a = u_lo_, b = u_hi_;
  double u = u_guess < a ? a : (u_guess > b ? b : u_guess);
  for (int i = 0; i < 60; ++i) {
    const ProfileSample w = curve_->at(u);
    const double f = q0_ + u * c_ - w.z_m * s_ - q;
    if (f < 0.0)
      a = u;
    else if (f > 0.0)
      b = u;
    else
      break;
    double next = u - f / (c_ - w.slope * s_);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (next == u) break;
    const bool converged = std::fabs(next - u) <= 1e-15;
    u = next;
    if (converged) break;
  }
  const ProfileSample w = curve_->at(u);
  const double dq = c_ - w.slope * s_;
  out.u_m = u;
  out.z_m = z0_ + u * s_ + w.z_m * c_;
  out.slope = (s_ + w.slope * c_) / dq;
  out.second_derivative_1pm = w.second_derivative_1pm / (dq * dq * dq);
  return true;
}

WheelsetTrackResult place_wheelset(std::shared_ptr<const ProfileCurve> wheel, std::shared_ptr<const ProfileCurve> rail,
                                   const TrackParams& params) {
  return place_wheelset({wheel, wheel}, {rail, rail}, params);
}

WheelsetTrackResult place_wheelset(const std::array<std::shared_ptr<const ProfileCurve>, 2>& wheels,
                                   const std::array<std::shared_ptr<const ProfileCurve>, 2>& rails,
                                   const TrackParams& p) {
  WheelsetTrackResult r;
  if (!finite(p.rail_inclination) || std::fabs(p.rail_inclination) > 0.2) {
    r.error = "rail inclination must be between -1:5 and 1:5";
    return r;
  }
  if (!finite(p.gauge_m) || !(p.gauge_m > 0.5 && p.gauge_m < 2.5)) {
    r.error = "gauge must be between 500 and 2500 mm";
    return r;
  }
  if (!finite(p.gauge_depth_m) || !(p.gauge_depth_m >= 0.0 && p.gauge_depth_m < 0.05)) {
    r.error = "gauge depth must be between 0 and 50 mm";
    return r;
  }
  if (!finite(p.flange_back_spacing_m) || !(p.flange_back_spacing_m > 0.3 && p.flange_back_spacing_m < p.gauge_m)) {
    r.error = "flange-back spacing must be above 300 mm and below the gauge";
    return r;
  }
  if (!finite(p.nominal_radius_m) || !(p.nominal_radius_m > 0.1 && p.nominal_radius_m < 2.0)) {
    r.error = "nominal rolling radius must be between 100 and 2000 mm";
    return r;
  }
  r.track.params = p;
  for (std::size_t side = 0; side < 2; ++side) {
    if (!wheels[side] || !rails[side]) {
      r.error = "missing wheel or rail profile";
      return r;
    }
    const std::string e = r.track.rail[side].place(rails[side], p);
    if (!e.empty()) {
      r.error = e;
      return r;
    }
    r.track.wheel[side].curve = wheels[side];
    r.track.wheel[side].taping_q_m = 0.5 * p.flange_back_spacing_m - p.wheel_flange_back_y_m;
  }
  r.ok = true;
  return r;
}

}  // namespace derail::profiles
