#pragma once
// The curving map: the model's steady response to a steady curve, built ahead of time by a host
// tool (`derail map build`, tools/curving_map_builder.hpp) and looked up per tick (bounded,
// deterministic, allocation-free). The map itself is plain data of fixed capacity: it lives in
// flash on a microcontroller (the built-in vehicle's map) or is read from a map file
// (curving_map_format.hpp).
//
// The steady curving response of the vehicle depends mainly on the curvature |kappa| and on the
// unbalanced lateral acceleration in the track plane
//     a = V^2 |kappa| cos(phi) - g sin(phi)        (phi: cant angle, > 0 when the outer rail is raised)
// so the map is a table over (|kappa|, a). Each cell is one run of the model, from static
// equilibrium on straight track, through a transition into the steady curve, recording the largest
// Y/Q of any wheel on the rail and the largest wheel unloading (1 if a wheel lifted or the model
// reset). The speed and cant of each cell are chosen to realise its (kappa, a) at a representative
// speed (CurvingMapGrid and cell_operating_point()).
//
// Lookups: bilinear in (|kappa|, a), clamped below the a grid, UNSAFE (beyond_map) above the a grid
// or above the sharpest tabulated curve; between straight track and the gentlest tabulated curve the
// gentlest curve's row is used (never interpolated toward straight track). A cell where a wheel
// lifted or the model reset makes every lookup that gives it a positive weight report a lift.
// Trigonometry goes through the model's deterministic functions: the same bits on every target.
//
// Track quality: besides the steady cells (ideal track), a map may hold up to kMaxQualityClasses
// classes of irregular track (track_quality.hpp); for each, every cell also holds the estimated
// maxima over irregular track of that class (QualityCell). A look-up names which values it uses
// (QualityPick): the steady ones, one class's, or the worst over everything the map holds (the
// answer for a class the map does not hold: the most severe held class, cell by cell).
// What irregular track adds depends on the speed, not on the unbalanced acceleration: a class's
// look-up is the steady value at (|kappa|, a) plus the class's excess over the steady value, taken
// along each curvature row by SPEED from the cells' operating speeds (linear between them, the
// slowest cell's below it, unsafe above the fastest; a failed cell fails the speeds up to the next
// slower cell's). At a cell's own operating point that is the cell's estimate; at another cant
// (a transition's first metres, an uncanted curve) the excess of the same speed, not that of a
// cell run much faster. Straight track takes the gentlest curve's excess.
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "derail/model/physical_constants.hpp"
#include "derail/monitor/track_quality.hpp"

namespace derail::monitor {

// Ascending nodes of one axis of the map, fixed capacity.
template <std::size_t Capacity>
class MapAxis {
 public:
  static constexpr std::size_t kCapacity = Capacity;
  constexpr MapAxis() = default;
  // More nodes than the capacity are dropped (CurvingMapGrid::valid() then fails).
  constexpr MapAxis(std::initializer_list<double> nodes) {
    for (double x : nodes) push_back(x);
  }
  constexpr bool push_back(double x) {
    if (count_ == Capacity) {
      overflow_ = true;
      return false;
    }
    node_[count_++] = x;
    return true;
  }
  constexpr std::size_t size() const { return count_; }
  constexpr bool overflowed() const { return overflow_; }
  constexpr double operator[](std::size_t i) const { return node_[i]; }
  constexpr double back() const { return node_[count_ - 1]; }
  constexpr const double* begin() const { return node_.data(); }
  constexpr const double* end() const { return node_.data() + count_; }

 private:
  std::array<double, Capacity> node_{};
  std::size_t count_ = 0;
  bool overflow_ = false;
};

// The table's axes and how each cell is simulated.
struct CurvingMapGrid {
  static constexpr std::size_t kMaxCurvatures = 16;
  static constexpr std::size_t kMaxAccelerations = 24;

  // |kappa| nodes, 1/m, ascending; the first must be 0 (straight track, one run at straight_speed_mps).
  MapAxis<kMaxCurvatures> curvature_per_m;
  // Unbalanced lateral acceleration nodes, m/s^2, ascending (at least two).
  MapAxis<kMaxAccelerations> unbalanced_mps2;

  // Cell operating point: the cant is nominal_cant_m unless that would put the cell's speed below
  // the floor (total lateral V^2 kappa cos(phi) < min_total_lateral_mps2: more cant) or above
  // max_cell_speed_mps (less cant, down to none); within [0, max_cant_m].
  // 150 mm: the cant of a high-speed curve; with cant the transition twists the track, which
  // excites roll at the curve entry more than an uncanted transition does (conservative).
  double nominal_cant_m = 0.150;
  double max_cant_m = 0.200;
  double min_total_lateral_mps2 = 0.25;
  double max_cell_speed_mps = model::kmh_to_mps(650.0);  // the model's proven envelope; faster: unsafe
  double straight_speed_mps = model::kmh_to_mps(250.0);

  // Each run: the curvature and cant ramp in linearly over transition_m; from settle_s (transition
  // included) the run is cut into windows of window_s. It ends after a window whose maxima of Y/Q and
  // unloading exceed the previous window's by at most steady_tolerance (not growing; a transient
  // decaying from above is accepted, its maxima are conservative) and whose Y/Q and unloading each
  // vary by at most steady_tolerance inside it (steady), or at max_run_s (a slowly
  // growing oscillation: on gentle curves at high speed the model reaches a flange-contact limit
  // cycle only after about 9 s). The cell's values are the maxima over the last two windows.
  // The curve is entered as the monitor's track follower enters one: linear over this distance
  // (TrackFollowerConfig::transition_m); the entry's own peaks count in the cell (they are what a
  // vehicle meets first), taken from the start of the run, not only from settle_s.
  double transition_m = 100.0;
  double settle_s = 4.0;
  double window_s = 1.0;
  double steady_tolerance = 0.002;
  double max_run_s = 16.0;

  // Largest speed safe_speed_mps() returns, and its resolution (it rounds down to a multiple).
  double max_speed_mps = model::kmh_to_mps(650.0);
  double speed_resolution_mps = model::kmh_to_mps(0.1);
  // safe_speed_mps() keeps the prediction this far below each limit: the interpolation error (the
  // response is not linear between nodes: Y/Q up to 0.015 and unloading up to 0.002 below a direct
  // run on the test grid, less on the standard one) and the settling of the runs.
  // Also the entry dynamics of a real curve, entered at another speed and cant than the cell's
  // operating point (seen: +0.02 in unloading at R 1500 m / 150 mm / 255 km/h): 0.05 in all.
  double safety_margin = 0.05;

  // The monitor's grid: 12 curvatures (straight, then R = 10000 m ... 150 m) x 19 accelerations
  // (-1.0, -0.5, then 0 ... 4.0 m/s^2 by 0.25: the FRA unloading limit 0.9 lies near 3.8 m/s^2).
  static CurvingMapGrid standard();
  // A small grid for tests (builds in well under a second on two cores).
  static CurvingMapGrid reduced();

  // Empty if the axes are usable (curvatures from 0 ascending, at least two of each, within the
  // capacity, finite settings), else the reason.
  const char* invalid_reason() const;
};

// The grid's scalar settings, once, in a fixed order: the map format and the map's identity hash
// iterate this list.
inline constexpr std::array<double CurvingMapGrid::*, 13> kCurvingMapGridSettings{
    &CurvingMapGrid::nominal_cant_m,     &CurvingMapGrid::max_cant_m,         &CurvingMapGrid::min_total_lateral_mps2,
    &CurvingMapGrid::max_cell_speed_mps, &CurvingMapGrid::straight_speed_mps, &CurvingMapGrid::transition_m,
    &CurvingMapGrid::settle_s,           &CurvingMapGrid::window_s,           &CurvingMapGrid::steady_tolerance,
    &CurvingMapGrid::max_run_s,          &CurvingMapGrid::max_speed_mps,      &CurvingMapGrid::speed_resolution_mps,
    &CurvingMapGrid::safety_margin};

struct CurvingPrediction {
  double dq_max = 0.0;         // largest Y/Q of any wheel on the rail
  double unloading_max = 0.0;  // largest (Q0 - Q)/Q0; 1 = lift
  // A contributing cell lifted a wheel, reset or was not simulated, or beyond the map: unloading_max
  // is then 1. Never safe.
  bool wheel_lift = false;
  bool beyond_map = false;  // outside the tabulated range on the unsafe side: treat as unsafe
};

// One tabulated cell, as simulated.
struct CurvingCell {
  double dq_max = 0.0;
  double unloading_max = 0.0;
  bool wheel_lift = false;        // a wheel lifted in the last two windows (unloading_max is then 1)
  bool reset = false;             // the model reset during the run (dq_max = kUnsafeDq, unloading 1)
  bool outside_envelope = false;  // its speed is above the model's envelope: not simulated, as reset
  bool failed() const { return wheel_lift || reset || outside_envelope; }
  double speed_mps = 0.0;  // the operating point it was simulated at
  double cant_rad = 0.0;   // >= 0 (outer rail raised)
  double run_s = 0.0;      // simulated time (steady detection)
  bool steady = false;     // ended by the steady test, not by max_run_s
};

// One cell's estimated maxima over irregular track of one class (the statistic: track_quality.hpp,
// QualityStatistics).
struct QualityCell {
  double dq_max = 0.0;            // estimated maximum of the worst wheel's processed (2 m mean) Y/Q
  double unloading_max = 0.0;     // estimated maximum of the largest unloading (1 with a lift)
  bool wheel_lift = false;        // a wheel lifted in a section
  bool reset = false;             // the model reset in a run (dq_max = kUnsafeDq, unloading 1)
  bool outside_envelope = false;  // not simulated: the cell's speed is above the model's envelope
  bool failed() const { return wheel_lift || reset || outside_envelope; }
};

// Which of a map's values a look-up uses.
struct QualityPick {
  static constexpr int kIdeal = -1;     // the steady cells
  static constexpr int kEnvelope = -2;  // the worst of the steady cells and every held class
  int slot = kIdeal;                    // >= 0: the map's class in that slot
  static constexpr QualityPick ideal() { return {kIdeal}; }
  static constexpr QualityPick envelope() { return {kEnvelope}; }
  friend constexpr bool operator==(QualityPick a, QualityPick b) { return a.slot == b.slot; }
};

// The operating point of a (|kappa|, a) cell under a grid's rules: speed and cant angle (>= 0).
struct CellOperatingPoint {
  double speed_mps = 0.0;
  double cant_rad = 0.0;
};
CellOperatingPoint cell_operating_point(const CurvingMapGrid& grid, double curvature_per_m, double unbalanced_mps2);

class CurvingMap {
 public:
  static constexpr double kUnsafeDq = 10.0;  // Y/Q reported for reset cells and beyond the map
  static constexpr std::size_t kMaxCells = CurvingMapGrid::kMaxCurvatures * CurvingMapGrid::kMaxAccelerations;
  static constexpr std::size_t kMaxQualityClasses = 4;

  // An empty map on a grid (every cell zero): the builder or the map reader fills the cells.
  // The grid must be valid (CurvingMapGrid::invalid_reason() empty).
  CurvingMap() = default;
  explicit CurvingMap(const CurvingMapGrid& grid) { set_grid(grid); }
  // Takes a grid and zeroes every cell; false (and an empty map) if the grid is not usable.
  bool set_grid(const CurvingMapGrid& grid);
  void clear() { set_grid(CurvingMapGrid{}); }

  // Predicted response at this speed on a curve of signed curvature and signed cant (the model's
  // convention: cant_rad has the curvature's sign when the outer rail is raised): the steady values
  // (ideal track) or the estimated maxima over irregular track of the picked class.
  CurvingPrediction predict(double speed_mps, double curvature_per_m, double cant_rad,
                            QualityPick pick = QualityPick::ideal()) const;

  // Highest speed (m/s, a multiple of the grid's resolution, at most its max_speed_mps) such that
  // the prediction stays below both limits less the grid's safety_margin at every speed from
  // standstill up to it, with no wheel lift; 0 if not even standstill qualifies (or the curve is
  // sharper than the map). Bounded cost: one pass over the a nodes, no heap.
  double safe_speed_mps(double curvature_per_m, double cant_rad, double dq_limit, double unloading_limit,
                        QualityPick pick = QualityPick::ideal()) const;

  // Track quality classes. add_quality_class() appends a class (its cells zero, for the builder or
  // the reader to fill); false if the map is full, the code is not a class code, is ideal or is
  // already held.
  bool add_quality_class(const TrackQualityClass& quality);
  std::size_t quality_count() const { return quality_count_; }
  const TrackQualityClass& quality_class(std::size_t slot) const { return quality_[slot]; }
  const QualityCell& quality_cell(std::size_t slot, std::size_t i, std::size_t j) const {
    return quality_cells_[slot * kMaxCells + i * na_ + j];
  }
  QualityCell& quality_cell(std::size_t slot, std::size_t i, std::size_t j) {
    return quality_cells_[slot * kMaxCells + i * na_ + j];
  }
  // Ideal is always held (the steady cells); a class code is held if one of the slots has it.
  bool holds(TrackQualityCode code) const;
  // The values for a class: ideal -> the steady cells, a held class -> its slot, anything else
  // (not held, or not a class code) -> the envelope (the most severe held class, cell by cell).
  QualityPick pick(TrackQualityCode code) const;
  // The code of the class of that name ("ideal" included); -1 if the map holds none of that name.
  int find_quality(const char* name) const;

  // Unbalanced lateral acceleration for a speed, signed curvature and signed cant (0 on straight).
  static double unbalanced_acceleration(double speed_mps, double curvature_per_m, double cant_rad);

  const CurvingMapGrid& grid() const { return grid_; }
  std::size_t cell_count() const { return nk_ * na_; }
  // Cell (curvature index i, acceleration index j).
  const CurvingCell& cell(std::size_t i, std::size_t j) const { return cells_[i * na_ + j]; }
  CurvingCell& cell(std::size_t i, std::size_t j) { return cells_[i * na_ + j]; }

 private:
  struct RowBlend {
    std::size_t lo = 0, hi = 0;  // curvature rows
    double w_hi = 0.0;           // weight of row hi
    bool straight = false;
    bool beyond = false;
  };
  RowBlend blend(double abs_curvature) const;
  // Steady value of the blended rows at a-node j, and the steady prediction at a.
  void node_values(const RowBlend& b, std::size_t j, double& dq, double& unl, bool& failed) const;
  CurvingPrediction at(const RowBlend& b, double a) const;
  // What a class adds at this speed on one curvature row, and on the blended rows.
  struct Excess {
    double dq = 0.0, unloading = 0.0;
    bool failed = false;
  };
  Excess cell_excess(std::size_t row, std::size_t j, QualityPick pick) const;
  Excess row_excess(std::size_t row, double speed_mps, QualityPick pick) const;
  Excess excess(const RowBlend& b, double speed_mps, QualityPick pick) const;
  // The steady prediction at (b, a) with the class's excess at this speed added.
  CurvingPrediction at_speed(const RowBlend& b, double a, double speed_mps, QualityPick pick) const;
  // What both safe-speed searches start from: the limits less the margin, the top speed on the
  // speed grid, the blended rows; usable is false off the map or for a non-finite geometry.
  struct SafeSpeedQuery {
    double dq_limit = 0.0, unloading_limit = 0.0;
    double res = 0.0, vmax = 0.0;
    RowBlend b;
    bool usable = false;
  };
  SafeSpeedQuery safe_speed_query(double curvature_per_m, double cant_rad, double dq_limit,
                                  double unloading_limit) const;
  double class_safe_speed_mps(double curvature_per_m, double cant_rad, double dq_limit, double unloading_limit,
                              QualityPick pick) const;

  CurvingMapGrid grid_;
  std::size_t nk_ = 0, na_ = 0;
  std::array<CurvingCell, kMaxCells> cells_{};
  std::size_t quality_count_ = 0;
  std::array<TrackQualityClass, kMaxQualityClasses> quality_{};
  std::array<QualityCell, kMaxCells * kMaxQualityClasses> quality_cells_{};
};

}  // namespace derail::monitor
