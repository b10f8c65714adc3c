#pragma once
// Deterministic track irregularities: per-rail lateral and vertical displacement as functions of
// the distance along the track, sampled into TrackPoint (track_input.hpp).
//
// A TrackIrregularity holds four channels (left/right rail lateral +y, left/right rail vertical +z,
// in m) on a grid of distances. It is built once (the only heap use: std::vector at construction)
// and then sampled allocation-free by apply() (O(1) on a generated grid, O(log n) on a measured
// one): linear interpolation between grid points, rates = slope of the segment x speed; an
// optional lead-in (set_lead_in) ramps the profile up from zero so a run does not start with a
// step. Integration: per tick, apply(s + x_i, V, input.at[i]) for wheelset i at x_i =
// dynamics().topology().body_x_m[3 + i] ahead of the carbody at s. Two ways to build one:
//
// 1. from_spectrum(): a published track-quality spectrum and a seed (harmonic superposition).
//    Spectra: the German high-speed track spectra, "low interference" and "high interference"
//    (Spectrum::german_low / german_high), one-sided PSDs in the spatial angular frequency
//    Omega [rad/m]:
//      alignment   S_a(W) = A_a Wc^2 / ((W^2 + Wr^2)(W^2 + Wc^2))                    [m^2/(rad/m)]
//      vertical    S_v(W) = A_v Wc^2 / ((W^2 + Wr^2)(W^2 + Wc^2))                    [m^2/(rad/m)]
//      cross level S_c(W) = (A_v/b^2) Wc^2 W^2 / ((W^2 + Wr^2)(W^2 + Wc^2)(W^2 + Ws^2)) [rad^2/(rad/m)]
//      gauge       S_g(W) = A_g Wc^2 W^2 / ((W^2 + Wr^2)(W^2 + Wc^2)(W^2 + Ws^2))   [m^2/(rad/m)]
//    Constants (both levels): Wc = 0.8246, Wr = 0.0206, Ws = 0.4380 rad/m, b = 0.75 m;
//    low interference A_a = 2.119e-7, A_v = 4.032e-7, A_g = 5.32e-8 m rad;
//    high interference A_a = 6.125e-7, A_v = 1.080e-6, A_g = 1.032e-7 m rad.
//    Source: the German high-speed spectra as used throughout the vehicle-dynamics literature
//    (e.g. Zhai, "Vehicle-Track Coupled Dynamics", ch. 2; originally from the DB/ORE B176 work).
//    Checked against independent public implementations (identical constants and formulas); the
//    primary DB/ORE report was not available to us. Read as ONE-SIDED (variance = integral over
//    W from 0 to infinity), so a cosine of amplitude sqrt(2 S(W_k) dW) carries S(W_k) dW of
//    variance. Some authors generate with sqrt(4 S dW) (a two-sided reading): that doubles the
//    variance (x1.41 in RMS). Cross level S_c is of the cross-level ANGLE (A_v/b^2: rad^2/(rad/m)).
//
//    Combination (y left, z up, left rail at +y): alignment a = mean lateral position of the two
//    rails; gauge deviation g = y_L - y_R (g > 0: wider gauge); vertical profile v = mean height;
//    cross-level angle c > 0 raises the left rail, height difference z_L - z_R = 2 b c:
//      y_L = a + g/2, y_R = a - g/2, z_L = v + b c, z_R = v - b c.
//    The four processes a, v, c, g are independent (independent phases).
//
//    Harmonic superposition on a PERIODIC grid: period P = M h (M samples of step h), frequency
//    spacing dW = 2 pi / P, components at every harmonic W_k = k dW inside the wavelength band
//    [min_wavelength, max_wavelength]; the generated band is [(k_lo - 1/2) dW, (k_hi + 1/2) dW]
//    (band_low/high_rad_per_m()). Because every component is a harmonic of the period, the profile
//    is exactly periodic: apply() wraps around beyond the period with no seam. With W_k s_j =
//    2 pi (k j mod M)/M the cosines come from one exact table of M values: generation costs
//    4 M N multiply-adds (N components per channel), well under 0.1 s for the default 3 km.
//    Phases: std::mt19937_64 seeded with the seed, used raw (its output sequence is fixed by the
//    standard; no std:: distribution): phase = 2 pi (u >> 11) 2^-53, drawn for a (k ascending),
//    then v, c, g. Same seed, same options -> the same track bit for bit on one target.
//    Determinism across targets: std::cos / std::sin are evaluated only at construction (the
//    table and the phases); results match across targets only where the C library's cos and sin
//    agree (docs/physics.md, "Bit-reproducible floating point"): check golden results on each target.
//
// 2. from_samples(): a measured profile (e.g. a CSV read by io/track), strictly increasing
//    distances, any spacing, validated (status, never an exception). Outside [first, last]
//    distance the track is ideal (all four channels and rates zero): a profile that does not end
//    at zero gives the model a step there, so taper measured files to zero at both ends.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "derail/model/suspension_topology.hpp"
#include "derail/model/track_input.hpp"

namespace derail::track {

enum class Spectrum { german_low, german_high };

// "german-low" / "german-high" (also "german-low-interference", "german-high-interference");
// nullopt for anything else.
std::optional<Spectrum> parse_spectrum(std::string_view name);
std::string_view spectrum_name(Spectrum spectrum);  // "german-low" / "german-high"

struct GermanSpectrumCoefficients {
  double A_a_m_rad = 0.0;  // alignment
  double A_v_m_rad = 0.0;  // vertical profile (and cross level, divided by b^2)
  double A_g_m_rad = 0.0;  // gauge
  double omega_c_rad_per_m = 0.8246;
  double omega_r_rad_per_m = 0.0206;
  double omega_s_rad_per_m = 0.4380;
  double b_m = 0.75;  // half the distance between the rails' contact points
};
GermanSpectrumCoefficients german_coefficients(Spectrum spectrum);

// The four processes of a spectrum.
enum class IrregularityKind { alignment, vertical, cross_level, gauge };
// One-sided PSD at spatial angular frequency omega [rad/m]: m^2/(rad/m), cross level rad^2/(rad/m).
double spectrum_psd(Spectrum spectrum, IrregularityKind kind, double omega_rad_per_m);

struct SpectrumOptions {
  // Period of the generated profile; rounded to a whole number of steps. 3 km is 36 s at 300 km/h
  // and 25 times the longest wavelength.
  double length_m = 3000.0;
  // Grid step. 0.25 m: the usual sampling interval of track recording cars (EN 13848 asks for
  // <= 0.5 m); 12 samples per shortest default wavelength (between grid points linear
  // interpolation is off by at most 3 % of a 3 m component's amplitude, 29 % of a 1 m one's);
  // and about the distance of one 5 ms tick at 180 km/h: above that speed the model's own input
  // sampling (one TrackInput per tick, rails linear within it) is the coarser one.
  double step_m = 0.25;
  // Wavelength band generated [m]. Default 3-120 m: EN 13848's D1 (3-25 m) and D2 (25-70 m) and
  // most of D3 (70-150 m, relevant above 250 km/h). Not shorter by default: the model takes one
  // track input per 5 ms tick, 0.42 m at 300 km/h and 0.83 m at 600 km/h, so a 1 m wave is
  // barely resolved at 300 km/h and aliased at 600; and the rigid knife-edge contact has no rail
  // mass or Hertz layer for such high-frequency excitation (with 1-120 m the default vehicle at
  // 300 km/h on german-low lifts wheels for a few ticks; with 3-120 m its maximum Y/Q is ~0.3 and
  // unloading ~0.4). Down to 2 steps is accepted (e.g. 1 m) for studies that want it.
  double min_wavelength_m = 3.0;
  double max_wavelength_m = 120.0;
};

enum class IrregularityStatus {
  ok,
  too_few_points,           // fewer than 2 samples
  size_mismatch,            // channels not as long as the distances
  non_finite_value,         // NaN or infinity in a distance or a channel
  non_increasing_distance,  // distance[i] <= distance[i-1]
  bad_options,              // spectrum options out of range (see from_spectrum)
};
std::string_view status_name(IrregularityStatus status);

struct IrregularityResult;

class TrackIrregularity {
 public:
  enum Channel : int { left_lateral = 0, right_lateral = 1, left_vertical = 2, right_vertical = 3 };
  static constexpr int kChannels = 4;
  using Values = std::array<double, kChannels>;

  struct Sample {
    Values value_m{};  // displacements at the distance
    Values slope{};    // d(value)/d(distance), m/m
  };

  // No irregularity: apply() writes zeros.
  TrackIrregularity() = default;

  // Bad options (status bad_options): length, step or wavelengths not finite or <= 0; fewer than
  // 8 steps per period; min_wavelength >= max_wavelength; min_wavelength < 2 steps (aliasing);
  // max_wavelength > length; more than 2^24 steps.
  static IrregularityResult from_spectrum(Spectrum spectrum, std::uint64_t seed, const SpectrumOptions& options = {});

  // A measured profile: distance_m strictly increasing, each channel as long. `channels` in the
  // order of Channel (left lateral, right lateral, left vertical, right vertical), in m.
  static IrregularityResult from_samples(std::span<const double> distance_m, std::span<const double> left_lateral_m,
                                         std::span<const double> right_lateral_m,
                                         std::span<const double> left_vertical_m,
                                         std::span<const double> right_vertical_m);

  // Writes rail_lateral_m / rail_vertical_m (index 0 left, 1 right) and their rates
  // (slope x speed) at the distance; leaves curvature and cant alone. Allocation-free.
  void apply(double distance_m, double speed_mps, model::TrackPoint& point) const;
  // The same, as values and slopes.
  Sample sample(double distance_m) const;

  // Lead-in (off by default): from start_m() to start_m() + length the displacements are scaled
  // by the smoothstep r(u) = u^2 (3 - 2u), u = (s - start)/length (rates include r' x value x
  // speed), and before start_m() they are zero, so a run starting at rest on ideal track at
  // s <= start_m() sees no step. Beyond the lead-in nothing changes (a periodic profile still
  // wraps). length <= 0 or not finite: off.
  void set_lead_in(double length_m) { lead_in_m_ = (length_m > 0.0 && length_m < 1e300) ? length_m : 0.0; }
  double lead_in_m() const { return lead_in_m_; }

  bool empty() const { return values_.empty(); }
  bool periodic() const { return periodic_; }
  // Number of grid points (for a periodic profile: one period, without the repeated end point).
  std::size_t size() const { return periodic_ ? values_.size() - 1 : values_.size(); }
  double distance_at(std::size_t i) const;  // grid distance of point i
  const Values& values_at(std::size_t i) const { return values_[i]; }
  double start_m() const { return start_m_; }
  // Periodic: the period. Samples: last distance - first distance.
  double length_m() const { return length_m_; }
  double step_m() const { return step_m_; }  // 0 for a non-uniform measured grid
  // Generated band (periodic profiles from a spectrum; 0 otherwise).
  double band_low_rad_per_m() const { return band_low_; }
  double band_high_rad_per_m() const { return band_high_; }
  double delta_omega_rad_per_m() const { return delta_omega_; }
  int components_per_channel() const { return components_; }

 private:
  std::vector<Values> values_;      // periodic: M + 1 points, the last equal to the first
  std::vector<double> distance_m_;  // non-uniform grids only
  double start_m_ = 0.0;
  double length_m_ = 0.0;
  double step_m_ = 0.0;
  bool periodic_ = false;
  double band_low_ = 0.0;
  double band_high_ = 0.0;
  double delta_omega_ = 0.0;
  int components_ = 0;
  double lead_in_m_ = 0.0;
};

struct IrregularityResult {
  IrregularityStatus status = IrregularityStatus::ok;
  std::size_t index = 0;  // the offending sample for sample errors
  TrackIrregularity track;
  bool ok() const { return status == IrregularityStatus::ok; }
};

// Writes the rail irregularities under every wheelset into `input`, the carbody being at distance
// s_m along the track (wheelset i at s_m + its offset from the carbody). Allocation-free.
void apply_irregularity(const TrackIrregularity& track, const model::SuspensionTopology& topology, double s_m,
                        double speed_mps, model::TrackInput& input);

}  // namespace derail::track
