#pragma once
// Builds the monitor's curving map (derail/monitor/curving_map.hpp) by running the model: one
// steady-curving run per cell of the grid, on all cores. A host tool: it allocates, uses threads
// and takes seconds (`derail map build`, and at build time for the built-in vehicle). The model's
// arithmetic and deterministic trigonometry only, so the same bits come out on every host, for
// every thread count.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/track_quality.hpp"
#include "derail/track/track_irregularity.hpp"

namespace derail::tools {

// One steady-curving run, as the map does it (exposed for tests): a left-hand curve of curvature
// |kappa| and cant phi >= 0 at a constant speed, with the vehicle's own creep law; maxima over the
// last two windows (and the curve entry). `contact_table` here and below: the vehicle's loaded
// table, as model::Vehicle's (null: the built-in one of the set's hash).
monitor::CurvingCell simulate_steady_curve(const model::VehicleParams& params, const monitor::CurvingMapGrid& grid,
                                           double speed_mps, double curvature_per_m, double cant_rad,
                                           const model::ContactGeometry* contact_table = nullptr);

// A track quality class as the builder runs it: its definition (as the map will hold it) and the
// irregular track of each run (one generated track per seed, or the measured file).
struct QualityClassInput {
  monitor::TrackQualityClass definition;
  std::vector<std::shared_ptr<const track::TrackIrregularity>> runs;
};

// The German spectra (code german-low / german-high): `seeds` generated tracks of the default
// length (3 km) from first_seed on; sections_per_run as many whole sections as fit after the
// lead-in and settling distance.
QualityClassInput spectrum_quality_class(track::Spectrum spectrum, std::uint64_t first_seed, std::uint32_t seeds,
                                         const monitor::QualityStatistics& statistics = {});
// A measured irregularity (one run over the file's extent) under a code in the measured range and
// a name; empty error on success.
struct MeasuredQualityClass {
  QualityClassInput input;
  std::string error;
};
MeasuredQualityClass measured_quality_class(monitor::TrackQualityCode code, const std::string& name,
                                            const track::TrackIrregularity& measured,
                                            const monitor::QualityStatistics& statistics = {});

// One cell over irregular track of a class (exposed for tests and for the spread of the
// estimates): per section (of every run) the percentile of the worst wheel's 2 m mean Y/Q and of
// the largest unloading, as the monitor processes them; the cell's estimated maxima are their means
// plus k_sigma standard deviations.
struct IrregularCurveRun {
  monitor::QualityCell cell;
  std::vector<double> section_dq;  // per section, every run's in order
  std::vector<double> section_unloading;
  double simulated_s = 0.0;
};
IrregularCurveRun simulate_irregular_curve(const model::VehicleParams& params, const monitor::CurvingMapGrid& grid,
                                           const QualityClassInput& quality, double speed_mps, double curvature_per_m,
                                           double cant_rad, const model::ContactGeometry* contact_table = nullptr);

// The statistic itself: nearest-rank percentile of samples (0 for none), and mean + k sd over the
// sections' values (sample standard deviation; sd 0 for one section).
double percentile_nearest_rank(std::vector<double> samples, double percentile);
double estimated_maximum(const std::vector<double>& section_values, double k_sigma);

struct CurvingMapBuild {
  std::unique_ptr<monitor::CurvingMap> map;  // null on error
  std::string error;                         // why the grid cannot be built
  double build_time_s = 0.0;
  bool ok() const { return map != nullptr; }
};

// Runs every cell (threads: 0 = all cores), steady and for every quality class (at most
// CurvingMap::kMaxQualityClasses, distinct codes). Results do not depend on the thread count.
// `cell_done` after each simulated cell, from the worker threads (thread-safe): curving_map_runs
// of them in all.
CurvingMapBuild build_curving_map(const model::VehicleParams& params, const monitor::CurvingMapGrid& grid,
                                  const std::vector<QualityClassInput>& classes = {}, int threads = 0,
                                  const model::ContactGeometry* contact_table = nullptr,
                                  const std::function<void()>& cell_done = {});

// The runs build_curving_map simulates: every curve cell and straight track once, steady and
// on each quality class's irregular track.
long curving_map_runs(const monitor::CurvingMapGrid& grid, std::size_t quality_classes);

}  // namespace derail::tools
