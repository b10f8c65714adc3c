#include "derail/track/track_irregularity.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "derail/model/body_index.hpp"
#include "derail/model/physical_constants.hpp"

namespace derail::track {

std::optional<Spectrum> parse_spectrum(std::string_view name) {
  if (name == "german-low" || name == "german-low-interference") return Spectrum::german_low;
  if (name == "german-high" || name == "german-high-interference") return Spectrum::german_high;
  return std::nullopt;
}

std::string_view spectrum_name(Spectrum spectrum) {
  return spectrum == Spectrum::german_low ? "german-low" : "german-high";
}

GermanSpectrumCoefficients german_coefficients(Spectrum spectrum) {
  GermanSpectrumCoefficients c;
  if (spectrum == Spectrum::german_low) {
    c.A_a_m_rad = 2.119e-7;
    c.A_v_m_rad = 4.032e-7;
    c.A_g_m_rad = 5.32e-8;
  } else {
    c.A_a_m_rad = 6.125e-7;
    c.A_v_m_rad = 1.080e-6;
    c.A_g_m_rad = 1.032e-7;
  }
  return c;
}

double spectrum_psd(Spectrum spectrum, IrregularityKind kind, double omega) {
  const GermanSpectrumCoefficients c = german_coefficients(spectrum);
  const double w2 = omega * omega;
  const double wc2 = c.omega_c_rad_per_m * c.omega_c_rad_per_m;
  const double wr2 = c.omega_r_rad_per_m * c.omega_r_rad_per_m;
  const double ws2 = c.omega_s_rad_per_m * c.omega_s_rad_per_m;
  const double base = wc2 / ((w2 + wr2) * (w2 + wc2));
  switch (kind) {
    case IrregularityKind::alignment: return c.A_a_m_rad * base;
    case IrregularityKind::vertical: return c.A_v_m_rad * base;
    case IrregularityKind::cross_level: return c.A_v_m_rad / (c.b_m * c.b_m) * base * w2 / (w2 + ws2);
    case IrregularityKind::gauge: return c.A_g_m_rad * base * w2 / (w2 + ws2);
  }
  return 0.0;
}

std::string_view status_name(IrregularityStatus status) {
  switch (status) {
    case IrregularityStatus::ok: return "ok";
    case IrregularityStatus::too_few_points: return "fewer than 2 points";
    case IrregularityStatus::size_mismatch: return "channels and distances differ in length";
    case IrregularityStatus::non_finite_value: return "non-finite value";
    case IrregularityStatus::non_increasing_distance: return "distance not increasing";
    case IrregularityStatus::bad_options: return "spectrum options out of range";
  }
  return "unknown";
}

namespace {

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

constexpr long long kMaxSteps = 1LL << 24;

}  // namespace

IrregularityResult TrackIrregularity::from_spectrum(Spectrum spectrum, std::uint64_t seed, const SpectrumOptions& o) {
  IrregularityResult r;
  r.status = IrregularityStatus::bad_options;
  if (!positive_finite(o.length_m) || !positive_finite(o.step_m) || !positive_finite(o.min_wavelength_m) ||
      !positive_finite(o.max_wavelength_m))
    return r;
  const double steps = std::round(o.length_m / o.step_m);
  if (!(steps >= 8.0) || steps > static_cast<double>(kMaxSteps)) return r;
  if (!(o.min_wavelength_m < o.max_wavelength_m) || o.min_wavelength_m < 2.0 * o.step_m) return r;
  const long long m_count = static_cast<long long>(steps);
  const double period = steps * o.step_m;
  if (o.max_wavelength_m > period) return r;

  // Harmonics k dW with wavelength P/k inside [min, max]: k in [ceil(P/max), floor(P/min)].
  const long long k_lo = std::max(1LL, static_cast<long long>(std::ceil(period / o.max_wavelength_m)));
  long long k_hi = static_cast<long long>(std::floor(period / o.min_wavelength_m));
  if (2 * k_hi >= m_count) k_hi = (m_count - 1) / 2;  // strictly below Nyquist
  if (k_hi < k_lo) return r;

  const std::size_t m = static_cast<std::size_t>(m_count);
  const double d_omega = 2.0 * model::kPi / period;

  // Exact cosine table: cos(W_k s_j) = cos(2 pi ((k j) mod M) / M).
  std::vector<double> cos_table(m), sin_table(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double angle = 2.0 * model::kPi * static_cast<double>(i) / static_cast<double>(m);
    cos_table[i] = std::cos(angle);
    sin_table[i] = std::sin(angle);
  }

  std::mt19937_64 rng(seed);
  const GermanSpectrumCoefficients coef = german_coefficients(spectrum);
  constexpr std::array<IrregularityKind, 4> kinds{IrregularityKind::alignment, IrregularityKind::vertical,
                                                  IrregularityKind::cross_level, IrregularityKind::gauge};
  // Coefficients of every component: a cos(W s + phi) = (a cos phi) cos(W s) - (a sin phi) sin(W s).
  // Phases drawn for a (k ascending), then v, c, g.
  const std::size_t n = static_cast<std::size_t>(k_hi - k_lo + 1);
  std::array<std::vector<double>, 4> cos_coef, sin_coef;
  for (std::size_t p = 0; p < kinds.size(); ++p) {
    cos_coef[p].resize(n);
    sin_coef[p].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double omega = static_cast<double>(k_lo + static_cast<long long>(i)) * d_omega;
      const double amplitude = std::sqrt(2.0 * spectrum_psd(spectrum, kinds[p], omega) * d_omega);
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
      const double phase = 2.0 * model::kPi * u;
      cos_coef[p][i] = amplitude * std::cos(phase);
      sin_coef[p][i] = amplitude * std::sin(phase);
    }
  }
  // process[j] = (a, v, c, g) at grid point j, each summed over k ascending.
  std::vector<std::array<double, 4>> process(m, std::array<double, 4>{0.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t kk = static_cast<std::size_t>(k_lo) + i;
    const std::array<double, 4> ca{cos_coef[0][i], cos_coef[1][i], cos_coef[2][i], cos_coef[3][i]};
    const std::array<double, 4> sa{sin_coef[0][i], sin_coef[1][i], sin_coef[2][i], sin_coef[3][i]};
    std::size_t idx = 0;  // (k j) mod M
    for (std::size_t j = 0; j < m; ++j) {
      const double c = cos_table[idx], s = sin_table[idx];
      auto& x = process[j];
      for (std::size_t p = 0; p < 4; ++p) x[p] += ca[p] * c - sa[p] * s;
      idx += kk;
      if (idx >= m) idx -= m;
    }
  }

  TrackIrregularity t;
  t.values_.resize(m + 1);
  const double b = coef.b_m;
  for (std::size_t j = 0; j < m; ++j) {
    const double a = process[j][0], v = process[j][1], c = process[j][2], g = process[j][3];
    t.values_[j] = Values{a + 0.5 * g, a - 0.5 * g, v + b * c, v - b * c};
  }
  t.values_[m] = t.values_[0];
  t.start_m_ = 0.0;
  t.length_m_ = period;
  t.step_m_ = o.step_m;
  t.periodic_ = true;
  t.delta_omega_ = d_omega;
  t.band_low_ = (static_cast<double>(k_lo) - 0.5) * d_omega;
  t.band_high_ = (static_cast<double>(k_hi) + 0.5) * d_omega;
  t.components_ = static_cast<int>(k_hi - k_lo + 1);

  r.status = IrregularityStatus::ok;
  r.track = std::move(t);
  return r;
}

IrregularityResult TrackIrregularity::from_samples(std::span<const double> distance_m,
                                                   std::span<const double> left_lateral_m,
                                                   std::span<const double> right_lateral_m,
                                                   std::span<const double> left_vertical_m,
                                                   std::span<const double> right_vertical_m) {
  IrregularityResult r;
  const std::size_t n = distance_m.size();
  const std::array<std::span<const double>, kChannels> ch{left_lateral_m, right_lateral_m, left_vertical_m,
                                                          right_vertical_m};
  for (const auto& c : ch) {
    if (c.size() != n) {
      r.status = IrregularityStatus::size_mismatch;
      r.index = std::min(c.size(), n);
      return r;
    }
  }
  if (n < 2) {
    r.status = IrregularityStatus::too_few_points;
    r.index = n;
    return r;
  }
  for (std::size_t i = 0; i < n; ++i) {
    bool finite = std::isfinite(distance_m[i]);
    for (const auto& c : ch) finite = finite && std::isfinite(c[i]);
    if (!finite) {
      r.status = IrregularityStatus::non_finite_value;
      r.index = i;
      return r;
    }
    if (i > 0 && !(distance_m[i] > distance_m[i - 1])) {
      r.status = IrregularityStatus::non_increasing_distance;
      r.index = i;
      return r;
    }
  }
  TrackIrregularity t;
  t.distance_m_.assign(distance_m.begin(), distance_m.end());
  t.values_.resize(n);
  for (std::size_t i = 0; i < n; ++i) t.values_[i] = Values{ch[0][i], ch[1][i], ch[2][i], ch[3][i]};
  t.start_m_ = distance_m[0];
  t.length_m_ = distance_m[n - 1] - distance_m[0];
  t.step_m_ = 0.0;
  t.periodic_ = false;
  r.status = IrregularityStatus::ok;
  r.track = std::move(t);
  return r;
}

double TrackIrregularity::distance_at(std::size_t i) const {
  if (periodic_) return start_m_ + static_cast<double>(i) * step_m_;
  return i < distance_m_.size() ? distance_m_[i] : 0.0;
}

TrackIrregularity::Sample TrackIrregularity::sample(double s) const {
  Sample out;
  if (values_.empty() || !std::isfinite(s)) return out;
  std::size_t i = 0;
  double frac = 0.0;
  double seg = 0.0;
  if (periodic_) {
    const std::size_t m = values_.size() - 1;
    double r = std::fmod(s - start_m_, length_m_);  // exact
    if (r < 0.0) r += length_m_;
    const double u = r / step_m_;
    i = static_cast<std::size_t>(u);
    if (i >= m) i = m - 1;
    frac = u - static_cast<double>(i);
    seg = step_m_;
  } else {
    const std::size_t n = distance_m_.size();
    if (s < distance_m_[0] || s > distance_m_[n - 1]) return out;  // ideal track outside
    // Last segment [n-2, n-1] includes its end point.
    const auto it = std::upper_bound(distance_m_.begin(), distance_m_.end(), s);
    i = static_cast<std::size_t>(it - distance_m_.begin());
    i = (i == 0) ? 0 : i - 1;
    if (i >= n - 1) i = n - 2;
    seg = distance_m_[i + 1] - distance_m_[i];
    frac = (s - distance_m_[i]) / seg;
  }
  const Values& a = values_[i];
  const Values& b = values_[i + 1];
  for (int c = 0; c < kChannels; ++c) {
    const double d = b[c] - a[c];
    out.value_m[c] = a[c] + frac * d;
    out.slope[c] = d / seg;
  }
  if (lead_in_m_ > 0.0 && s < start_m_ + lead_in_m_) {
    const double u = (s - start_m_) / lead_in_m_;
    const double r = u <= 0.0 ? 0.0 : u * u * (3.0 - 2.0 * u);
    const double dr = u <= 0.0 ? 0.0 : 6.0 * u * (1.0 - u) / lead_in_m_;
    for (int c = 0; c < kChannels; ++c) {
      out.slope[c] = r * out.slope[c] + dr * out.value_m[c];
      out.value_m[c] = r * out.value_m[c];
    }
  }
  return out;
}

void TrackIrregularity::apply(double distance_m, double speed_mps, model::TrackPoint& point) const {
  const Sample s = sample(distance_m);
  point.rail_lateral_m[0] = s.value_m[left_lateral];
  point.rail_lateral_m[1] = s.value_m[right_lateral];
  point.rail_vertical_m[0] = s.value_m[left_vertical];
  point.rail_vertical_m[1] = s.value_m[right_vertical];
  point.rail_lateral_rate_mps[0] = s.slope[left_lateral] * speed_mps;
  point.rail_lateral_rate_mps[1] = s.slope[right_lateral] * speed_mps;
  point.rail_vertical_rate_mps[0] = s.slope[left_vertical] * speed_mps;
  point.rail_vertical_rate_mps[1] = s.slope[right_vertical] * speed_mps;
}

void apply_irregularity(const TrackIrregularity& track, const model::SuspensionTopology& topology, double s_m,
                        double speed_mps, model::TrackInput& input) {
  for (int i = 0; i < model::kWheelsets; ++i) {
    const double x = topology.body_x_m[static_cast<unsigned>(model::wheelset_body(i))];
    track.apply(s_m + x, speed_mps, input.at[static_cast<unsigned>(i)]);
  }
}

}  // namespace derail::track
