#include "derail/monitor/curving_map.hpp"

#include <algorithm>
#include <cmath>

#include "derail/model/deterministic_math.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"

namespace derail::monitor {
namespace {

constexpr double g = model::kGravity_mps2;

// Cant angle (>= 0) of a cant height on the standard contact spacing.
double cant_of_height(double h_m) { return model::deterministic_asin(h_m / model::kStandardContactSpacing_m); }

}  // namespace

CurvingMapGrid CurvingMapGrid::standard() {
  CurvingMapGrid grid;
  grid.curvature_per_m = {0.0,        1.0 / 10000, 1.0 / 6000, 1.0 / 4000, 1.0 / 2500, 1.0 / 1500,
                          1.0 / 1000, 1.0 / 700,   1.0 / 500,  1.0 / 350,  1.0 / 250,  1.0 / 150};
  grid.unbalanced_mps2 = {-1.0, -0.5};  // excess cant: close to linear in a (checked on a 0.2 grid)
  for (int j = 0; j <= 16; ++j) grid.unbalanced_mps2.push_back(0.25 * j);
  return grid;
}

CurvingMapGrid CurvingMapGrid::reduced() {
  CurvingMapGrid grid;
  grid.curvature_per_m = {0.0, 1.0 / 4000, 1.0 / 1000, 1.0 / 600, 1.0 / 300};
  for (int j = 0; j <= 8; ++j) grid.unbalanced_mps2.push_back(-0.5 + 0.375 * j);  // -0.5 ... 2.5
  return grid;
}

const char* CurvingMapGrid::invalid_reason() const {
  const std::size_t nk = curvature_per_m.size(), na = unbalanced_mps2.size();
  if (curvature_per_m.overflowed() || unbalanced_mps2.overflowed()) return "more nodes than the map can hold";
  if (nk < 2 || curvature_per_m[0] != 0.0 || na < 2)
    return "need curvature nodes starting at 0 and at least two acceleration nodes";
  for (std::size_t i = 1; i < nk; ++i)
    if (!(curvature_per_m[i] > curvature_per_m[i - 1])) return "curvature nodes must increase";
  for (std::size_t j = 1; j < na; ++j)
    if (!(unbalanced_mps2[j] > unbalanced_mps2[j - 1]) || !std::isfinite(unbalanced_mps2[j]))
      return "acceleration nodes must increase";
  if (!std::isfinite(unbalanced_mps2[0]) || !std::isfinite(curvature_per_m[nk - 1])) return "nodes must be finite";
  if (!(speed_resolution_mps > 0.0) || !(max_speed_mps > 0.0) || !std::isfinite(max_speed_mps))
    return "speed resolution and maximum must be > 0";
  // Speeds within the envelope the model's integration is proven over (0-650 km/h): a larger
  // maximum would make safe_speed_mps() answer beyond anything the model ever ran (even inf).
  const double envelope_mps = model::kmh_to_mps(650.0);
  if (max_speed_mps > envelope_mps || max_cell_speed_mps > envelope_mps || straight_speed_mps > envelope_mps ||
      speed_resolution_mps > max_speed_mps)
    return "speeds must be within the model's envelope of 650 km/h (and the resolution below the maximum)";
  // A resolution finer than 1 mm/s means nothing to a driver, and a denormal one overflows the
  // count of steps (safe_speed_mps() answered inf).
  if (speed_resolution_mps < 1e-3) return "speed resolution must be at least 1 mm/s";
  for (double x : {nominal_cant_m, max_cant_m, min_total_lateral_mps2, max_cell_speed_mps, straight_speed_mps,
                   transition_m, settle_s, window_s, steady_tolerance, max_run_s, safety_margin})
    if (!std::isfinite(x) || x < 0.0) return "settings must be finite and >= 0";
  return "";
}

bool CurvingMap::set_grid(const CurvingMapGrid& grid) {
  grid_ = grid;
  cells_.fill(CurvingCell{});
  quality_count_ = 0;
  quality_.fill(TrackQualityClass{});
  quality_cells_.fill(QualityCell{});
  nk_ = grid.curvature_per_m.size();
  na_ = grid.unbalanced_mps2.size();
  if (grid.invalid_reason()[0] == '\0' && nk_ * na_ <= kMaxCells) return true;
  nk_ = na_ = 0;  // an unusable map is empty: every lookup is unsafe
  return false;
}

CellOperatingPoint cell_operating_point(const CurvingMapGrid& grid, double curvature_per_m, double unbalanced_mps2) {
  const double k = std::fabs(curvature_per_m);
  if (k == 0.0) return {grid.straight_speed_mps, 0.0};
  const double a = unbalanced_mps2;
  const double phi_max = cant_of_height(grid.max_cant_m);
  // Cant: nominal, or more to keep the total lateral acceleration (and so the speed) up.
  double phi = cant_of_height(grid.nominal_cant_m);
  const double need = grid.min_total_lateral_mps2 - a;  // g sin(phi) >= need
  if (g * model::deterministic_sin(phi) < need)
    phi = model::deterministic_asin(std::min(need / g, model::deterministic_sin(phi_max)));
  phi = std::min(phi, phi_max);
  double v2 = (a + g * model::deterministic_sin(phi)) / (k * model::deterministic_cos(phi));
  // Too fast: less cant, down to none (fixed-point on cos(phi); converges in a few steps).
  const double cap2 = grid.max_cell_speed_mps * grid.max_cell_speed_mps;
  if (v2 > cap2) {
    for (int it = 0; it < 8; ++it) {
      const double s = (cap2 * k * model::deterministic_cos(phi) - a) / g;
      phi = s <= 0.0 ? 0.0 : model::deterministic_asin(std::min(s, model::deterministic_sin(phi_max)));
    }
    v2 = (a + g * model::deterministic_sin(phi)) / (k * model::deterministic_cos(phi));
  }
  return {v2 > 0.0 ? std::sqrt(v2) : 0.0, phi};
}

double CurvingMap::unbalanced_acceleration(double speed_mps, double curvature_per_m, double cant_rad) {
  if (curvature_per_m == 0.0) return 0.0;
  // Cant in the curve's sense: > 0 when it raises the outer rail.
  const double phi = curvature_per_m > 0.0 ? cant_rad : -cant_rad;
  return speed_mps * speed_mps * std::fabs(curvature_per_m) * model::deterministic_cos(phi) -
         g * model::deterministic_sin(phi);
}

CurvingMap::RowBlend CurvingMap::blend(double k) const {
  RowBlend b;
  if (nk_ < 2 || na_ < 2) {  // an empty map predicts nothing safe
    b.beyond = true;
    return b;
  }
  if (k == 0.0) {
    b.straight = true;
    return b;
  }
  if (!(k <= grid_.curvature_per_m[nk_ - 1])) {  // also NaN
    b.beyond = true;
    return b;
  }
  if (k <= grid_.curvature_per_m[1]) {  // gentler than the first curve: that curve's row (conservative)
    b.lo = b.hi = 1;
    return b;
  }
  std::size_t i = 1;
  while (i + 1 < nk_ - 1 && grid_.curvature_per_m[i + 1] < k) ++i;
  b.lo = i;
  b.hi = i + 1;
  b.w_hi = (k - grid_.curvature_per_m[i]) / (grid_.curvature_per_m[i + 1] - grid_.curvature_per_m[i]);
  return b;
}

bool CurvingMap::add_quality_class(const TrackQualityClass& quality) {
  if (quality_count_ == kMaxQualityClasses || !valid_quality_code(quality.code) || quality.code == kQualityIdeal ||
      holds(quality.code))
    return false;
  quality_[quality_count_] = quality;
  for (std::size_t c = 0; c < kMaxCells; ++c) quality_cells_[quality_count_ * kMaxCells + c] = QualityCell{};
  ++quality_count_;
  return true;
}

bool CurvingMap::holds(TrackQualityCode code) const {
  if (code == kQualityIdeal) return true;
  for (std::size_t s = 0; s < quality_count_; ++s)
    if (quality_[s].code == code) return true;
  return false;
}

QualityPick CurvingMap::pick(TrackQualityCode code) const {
  if (code == kQualityIdeal) return QualityPick::ideal();
  for (std::size_t s = 0; s < quality_count_; ++s)
    if (quality_[s].code == code) return QualityPick{static_cast<int>(s)};
  return QualityPick::envelope();
}

int CurvingMap::find_quality(const char* name) const {
  if (name == nullptr) return -1;
  if (quality_name_equals(make_quality_name("ideal"), name)) return kQualityIdeal;
  for (std::size_t s = 0; s < quality_count_; ++s)
    if (quality_name_equals(quality_[s].name, name)) return quality_[s].code;
  return -1;
}

void CurvingMap::node_values(const RowBlend& b, std::size_t j, double& dq, double& unl, bool& failed) const {
  const CurvingCell& lo = cells_[b.lo * na_ + j];
  const CurvingCell& hi = cells_[b.hi * na_ + j];
  const double w = b.w_hi;
  dq = (1.0 - w) * lo.dq_max + w * hi.dq_max;
  unl = (1.0 - w) * lo.unloading_max + w * hi.unloading_max;
  failed = (w < 1.0 && lo.failed()) || (w > 0.0 && hi.failed());
}

CurvingPrediction CurvingMap::at(const RowBlend& b, double a) const {
  CurvingPrediction p;
  const auto unsafe = [] {
    CurvingPrediction u;
    u.dq_max = kUnsafeDq;
    u.unloading_max = 1.0;
    u.wheel_lift = true;
    u.beyond_map = true;
    return u;
  };
  if (b.beyond || std::isnan(a)) return unsafe();
  if (b.straight) {
    const CurvingCell& s = cells_[0];
    p.dq_max = s.dq_max;
    p.unloading_max = s.unloading_max;
    p.wheel_lift = s.failed();
    if (p.wheel_lift) p.unloading_max = 1.0;
    return p;
  }
  const auto& an = grid_.unbalanced_mps2;
  if (a > an[na_ - 1]) return unsafe();
  double dq0, u0, dq1, u1;
  bool f0, f1;
  if (a <= an[0]) {  // below the grid: clamp
    node_values(b, 0, dq0, u0, f0);
    p.dq_max = dq0;
    p.unloading_max = u0;
    p.wheel_lift = f0;
  } else {
    std::size_t j = 0;
    while (j + 2 < na_ && an[j + 1] < a) ++j;
    const double t = (a - an[j]) / (an[j + 1] - an[j]);
    node_values(b, j, dq0, u0, f0);
    node_values(b, j + 1, dq1, u1, f1);
    p.dq_max = (1.0 - t) * dq0 + t * dq1;
    p.unloading_max = (1.0 - t) * u0 + t * u1;
    p.wheel_lift = (t < 1.0 && f0) || (t > 0.0 && f1);
  }
  if (p.wheel_lift) p.unloading_max = 1.0;
  return p;
}

CurvingMap::Excess CurvingMap::cell_excess(std::size_t row, std::size_t j, QualityPick pick) const {
  const CurvingCell& c = cells_[row * na_ + j];
  Excess e;
  const auto take = [&](std::size_t slot) {
    const QualityCell& q = quality_cells_[slot * kMaxCells + row * na_ + j];
    e.dq = std::max(e.dq, q.dq_max - c.dq_max);
    e.unloading = std::max(e.unloading, q.unloading_max - c.unloading_max);
    e.failed = e.failed || q.failed();
  };
  if (pick.slot >= 0 && static_cast<std::size_t>(pick.slot) < quality_count_) {
    take(static_cast<std::size_t>(pick.slot));
  } else {
    for (std::size_t s = 0; s < quality_count_; ++s) take(s);
  }
  return e;
}

CurvingMap::Excess CurvingMap::row_excess(std::size_t row, double v, QualityPick pick) const {
  // A row's operating speeds never decrease along a (the map reader refuses a map whose do), so
  // the cells around the query speed are found by bisection; cells sharing a speed count as one,
  // their worst.
  const CurvingCell* cells = &cells_[row * na_];
  std::size_t first = 0, count = na_;  // lower bound: the first cell at or above v
  while (count > 0) {
    const std::size_t half = count / 2;
    if (cells[first + half].speed_mps < v) {
      first += half + 1;
      count -= half + 1;
    } else {
      count = half;
    }
  }
  const auto merge_group = [&](std::size_t j, int step) {
    Excess group = cell_excess(row, j, pick);
    const double vj = cells[j].speed_mps;
    for (std::size_t k = j; (step > 0 ? k + 1 < na_ : k > 0) && cells[step > 0 ? k + 1 : k - 1].speed_mps == vj;) {
      k = step > 0 ? k + 1 : k - 1;
      const Excess x = cell_excess(row, k, pick);
      group.dq = std::max(group.dq, x.dq);
      group.unloading = std::max(group.unloading, x.unloading);
      group.failed = group.failed || x.failed;
    }
    return group;
  };
  if (first == na_) {  // faster than any cell of the row: nothing known, unsafe
    Excess u;
    u.dq = kUnsafeDq;
    u.unloading = 1.0;
    u.failed = true;
    return u;
  }
  const Excess hi = merge_group(first, +1);
  const double v_hi = cells[first].speed_mps;
  if (first == 0 || v_hi == v) return hi;  // slower than every cell: the slowest one's
  const Excess lo = merge_group(first - 1, -1);
  const double v_lo = cells[first - 1].speed_mps;
  Excess r;
  if (!(v_hi > v_lo)) {  // a rounding-level step back at the speed cap: the worst of the two
    r.dq = std::max(lo.dq, hi.dq);
    r.unloading = std::max(lo.unloading, hi.unloading);
    r.failed = lo.failed || hi.failed;
    return r;
  }
  const double t = (v - v_lo) / (v_hi - v_lo);
  r.dq = (1.0 - t) * lo.dq + t * hi.dq;
  r.unloading = (1.0 - t) * lo.unloading + t * hi.unloading;
  r.failed = (t < 1.0 && lo.failed) || (t > 0.0 && hi.failed);
  return r;
}

CurvingMap::Excess CurvingMap::excess(const RowBlend& b, double v, QualityPick pick) const {
  if (b.straight) return row_excess(1, v, pick);  // the gentlest curve's: straight ran at one speed only
  const Excess lo = row_excess(b.lo, v, pick);
  if (b.hi == b.lo) return lo;
  const Excess hi = row_excess(b.hi, v, pick);
  const double w = b.w_hi;
  Excess r;
  r.dq = (1.0 - w) * lo.dq + w * hi.dq;
  r.unloading = (1.0 - w) * lo.unloading + w * hi.unloading;
  r.failed = (w < 1.0 && lo.failed) || (w > 0.0 && hi.failed);
  return r;
}

CurvingPrediction CurvingMap::at_speed(const RowBlend& b, double a, double v, QualityPick pick) const {
  CurvingPrediction p = at(b, a);
  if (pick == QualityPick::ideal() || p.beyond_map || quality_count_ == 0) return p;
  const Excess e = excess(b, v, pick);
  p.dq_max += e.dq;
  p.unloading_max += e.unloading;
  p.wheel_lift = p.wheel_lift || e.failed;
  if (p.wheel_lift) p.unloading_max = 1.0;
  return p;
}

CurvingPrediction CurvingMap::predict(double speed_mps, double curvature_per_m, double cant_rad,
                                      QualityPick pick) const {
  const RowBlend b = blend(std::fabs(curvature_per_m));
  const double v = std::fabs(speed_mps);
  return at_speed(b, unbalanced_acceleration(v, curvature_per_m, cant_rad), v, pick);
}

CurvingMap::SafeSpeedQuery CurvingMap::safe_speed_query(double curvature_per_m, double cant_rad, double dq_limit_in,
                                                        double unloading_limit_in) const {
  SafeSpeedQuery q;
  q.dq_limit = dq_limit_in - grid_.safety_margin;
  q.unloading_limit = unloading_limit_in - grid_.safety_margin;
  q.res = grid_.speed_resolution_mps;
  q.vmax = std::floor(grid_.max_speed_mps / q.res) * q.res;
  q.b = blend(std::fabs(curvature_per_m));
  q.usable = !q.b.beyond && std::isfinite(curvature_per_m) && std::isfinite(cant_rad);
  return q;
}

double CurvingMap::class_safe_speed_mps(double curvature_per_m, double cant_rad, double dq_limit_in,
                                        double unloading_limit_in, QualityPick pick) const {
  const SafeSpeedQuery q = safe_speed_query(curvature_per_m, cant_rad, dq_limit_in, unloading_limit_in);
  if (!q.usable) return 0.0;
  const double dq_limit = q.dq_limit, unloading_limit = q.unloading_limit, res = q.res, vmax = q.vmax;
  const RowBlend& b = q.b;
  const auto ok = [&](double v) {
    const CurvingPrediction p = at_speed(b, unbalanced_acceleration(v, curvature_per_m, cant_rad), v, pick);
    return !p.wheel_lift && !p.beyond_map && p.dq_max < dq_limit && p.unloading_max < unloading_limit;
  };
  if (!ok(0.0)) return 0.0;
  // Between the speeds where either part has a node (the steady a nodes at this geometry, the
  // class cells' speeds on the blended rows) the prediction is smooth; walk them upwards, and
  // bisect the first interval whose end is not safe (bounded: at most 3 x 24 nodes and 16 halvings).
  const double k = std::fabs(curvature_per_m);
  const double phi = curvature_per_m > 0.0 ? cant_rad : -cant_rad;
  const double a_stand = -g * model::deterministic_sin(phi);
  const auto speed_of = [&](double a) {
    if (k == 0.0) return vmax;
    const double v2 = (a - a_stand) / (k * model::deterministic_cos(phi));
    return v2 <= 0.0 ? 0.0 : std::min(vmax, std::sqrt(v2));
  };
  const std::size_t rows[2] = {b.straight ? std::size_t{1} : b.lo, b.straight ? std::size_t{1} : b.hi};
  double v_safe = 0.0;
  for (;;) {
    // The next node speed above v_safe.
    double next = vmax;
    for (std::size_t j = 0; j < na_; ++j) {
      const double va = speed_of(grid_.unbalanced_mps2[j]);
      if (va > v_safe && va < next) next = va;
      for (std::size_t r : rows) {
        const double vc = cells_[r * na_ + j].speed_mps;
        if (vc > v_safe && vc < next) next = vc;
      }
    }
    if (next - v_safe < res) next = std::min(vmax, v_safe + res);
    if (!ok(next)) {
      double lo = v_safe, hi = next;
      for (int i = 0; i < 16 && hi - lo > 0.5 * res; ++i) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? lo : hi) = mid;
      }
      v_safe = lo;
      break;
    }
    v_safe = next;
    if (v_safe >= vmax) break;
  }
  double v = std::floor(v_safe / res) * res;
  for (int i = 0; i < 4 && v > 0.0 && !ok(v); ++i) v = std::max(0.0, v - res);
  return ok(v) ? v : 0.0;
}

double CurvingMap::safe_speed_mps(double curvature_per_m, double cant_rad, double dq_limit_in,
                                  double unloading_limit_in, QualityPick pick) const {
  if (!(pick == QualityPick::ideal()) && quality_count_ > 0)
    return class_safe_speed_mps(curvature_per_m, cant_rad, dq_limit_in, unloading_limit_in, pick);
  const SafeSpeedQuery q = safe_speed_query(curvature_per_m, cant_rad, dq_limit_in, unloading_limit_in);
  if (!q.usable) return 0.0;
  const double dq_limit = q.dq_limit, unloading_limit = q.unloading_limit, res = q.res, vmax = q.vmax;
  const RowBlend& b = q.b;
  const auto ok = [&](const CurvingPrediction& p) {
    return !p.wheel_lift && !p.beyond_map && p.dq_max < dq_limit && p.unloading_max < unloading_limit;
  };
  if (b.straight) return ok(at(b, 0.0)) ? vmax : 0.0;

  const double k = std::fabs(curvature_per_m);
  const double phi = curvature_per_m > 0.0 ? cant_rad : -cant_rad;
  const double a_stand = -g * model::deterministic_sin(phi);
  const double a_vmax = vmax * vmax * k * model::deterministic_cos(phi) + a_stand;
  const auto speed_of = [&](double a) {  // inverse of a(V), clamped to [0, vmax]
    const double v2 = (a - a_stand) / (k * model::deterministic_cos(phi));
    return v2 <= 0.0 ? 0.0 : std::min(vmax, std::sqrt(v2));
  };
  if (!ok(at(b, a_stand))) return 0.0;

  // Walk up in a from standstill: the prediction is linear in a between nodes, so the first crossing
  // of a limit is found exactly per segment. a_safe: the largest a known safe (with all below it).
  const auto& an = grid_.unbalanced_mps2;
  double a_safe = a_vmax;
  bool limited = false;
  double prev_a = a_stand;
  double dq_prev, u_prev;
  bool f_prev;
  {
    const CurvingPrediction p0 = at(b, a_stand);
    dq_prev = p0.dq_max;
    u_prev = p0.unloading_max;
    f_prev = p0.wheel_lift;
  }
  for (std::size_t j = 0; j < na_ && !limited; ++j) {
    if (an[j] <= prev_a) continue;
    const double seg_end = std::min(an[j], a_vmax);
    if (seg_end <= prev_a) break;
    double dq1, u1;
    bool f1;
    node_values(b, j, dq1, u1, f1);
    if (seg_end < an[j]) {  // the segment ends at vmax inside the cell: interpolate
      const double t = (seg_end - prev_a) / (an[j] - prev_a);
      dq1 = dq_prev + t * (dq1 - dq_prev);
      u1 = u_prev + t * (u1 - u_prev);
    }
    if (f1) {  // a lifting node: nothing beyond the segment's start is safe
      a_safe = prev_a;
      limited = true;
      break;
    }
    // First crossing of each limit inside (prev_a, seg_end].
    double t_cross = 2.0;
    if (dq1 >= dq_limit) t_cross = std::min(t_cross, (dq_limit - dq_prev) / (dq1 - dq_prev));
    if (u1 >= unloading_limit) t_cross = std::min(t_cross, (unloading_limit - u_prev) / (u1 - u_prev));
    if (t_cross <= 1.0) {
      a_safe = prev_a + std::max(0.0, t_cross) * (seg_end - prev_a);
      limited = true;
      break;
    }
    prev_a = seg_end;
    dq_prev = dq1;
    u_prev = u1;
    f_prev = f1;
  }
  (void)f_prev;
  if (!limited && a_vmax > an[na_ - 1]) {  // beyond the top row: unsafe
    a_safe = an[na_ - 1];
    limited = true;
  }
  double v = limited ? speed_of(a_safe) : vmax;
  v = std::floor(v / res) * res;
  // The crossing is strict: step down until the prediction is below (bounded: a few steps at most).
  for (int i = 0; i < 4 && v > 0.0 && !ok(predict(v, curvature_per_m, cant_rad)); ++i) v = std::max(0.0, v - res);
  if (!ok(predict(v, curvature_per_m, cant_rad))) return 0.0;
  return v;
}

}  // namespace derail::monitor
