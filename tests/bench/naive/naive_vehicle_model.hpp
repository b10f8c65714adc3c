#pragma once
// The naive baseline: the same 31-DOF vehicle as derail::model::Vehicle, written the way
// a first implementation usually is, so that the benchmark can measure what the fixed-size,
// allocation-free design buys (tests/bench/baseline_bench.cpp). Not used by the product.
//
// Shared with the real model (the physics, not the architecture):
//   - model::VehicleParams and the built-in parameter sets;
//   - model::ContactParams::from (Hertz ellipse and Kalker coefficients at the static load);
//   - model::wheelset_contact (conical wheel on a flexible knife-edge rail: normal load, creepages,
//     Kalker forces scaled with the load, heuristic saturation, tread normal force, flange);
//   - model::bump_stop_force_N (the bump stop's force table);
//   - the state layout of model::VehicleState (positions 0..30 then velocities 31..61, same order)
//     so that both can start from the same state and be compared coordinate by coordinate.
// Written here, naively:
//   - bodies and suspension connections in std::vector, built at construction;
//   - each body's track frame (curvature, cant, their sin/cos) recomputed at every derivative;
//   - suspension forces through 3 x 31 point Jacobians (Eigen::MatrixXd): deflection J q, force
//     f = -(K d + C J q'), generalised force J^T f; the preload moments through rotation Jacobians;
//   - a 31 x 31 Eigen::MatrixXd mass matrix solved by partial-pivot LU at every derivative;
//   - the state a std::vector<double>, copied into Eigen::VectorXd inside the derivative, which
//     returns a new vector; allocations on every call, as they come;
//   - integration by boost::numeric::odeint's runge_kutta_dopri5 with step-size control
//     (absolute and relative tolerance 1e-6 unless given) over each 5 ms tick. The step size is
//     carried from tick to tick (a fair baseline, not a strawman), and the FSAL derivative is
//     reset at each tick because the track input may change between ticks.
//     Or (NaiveIntegrator::rk4_model_substeps) odeint's classical runge_kutta4 in the real model's
//     fixed sub-steps (its speed band's count): the same arithmetic path as the real model, so
//     the cost of the naive data handling alone can be measured apart from the choice of
//     integrator.
#include <vector>

#include <Eigen/Core>

#include "derail/model/track_input.hpp"
#include "derail/model/vehicle_params.hpp"
#include "derail/model/wheel_rail_contact.hpp"

namespace derail::bench {

enum class NaiveIntegrator {
  adaptive_dopri5,     // odeint runge_kutta_dopri5, controlled (what a user would pick first)
  rk4_model_substeps,  // odeint runge_kutta4, the real model's sub-steps per tick (its scheme, its speed bands)
};

struct NaiveWheelOutput {
  double Y_N = 0.0;  // toward the track centre line, as model::WheelOutput
  double Q_N = 0.0;
  double dq = 0.0;  // Y/Q; 0 when lifted
  bool lifted = false;
};

class NaiveVehicleModel {
 public:
  static constexpr double kTick_s = 0.005;
  static constexpr int kDof = 31;
  static constexpr int kStates = 2 * kDof;

  explicit NaiveVehicleModel(const model::VehicleParams& params,
                             NaiveIntegrator integrator = NaiveIntegrator::adaptive_dopri5, double abs_tolerance = 1e-6,
                             double rel_tolerance = 1e-6);

  // The state in model::VehicleState's layout (kStates values).
  void set_state(const std::vector<double>& x);
  const std::vector<double>& state() const { return x_; }

  // One 5 ms tick on a constant input: integrates, then evaluates the wheel forces at its end.
  const std::vector<NaiveWheelOutput>& step(const model::TrackInput& input);
  const std::vector<NaiveWheelOutput>& output() const { return out_; }

  // xdot = f(x) at tau_s from the start of the tick; fills `wheels` (8 entries) if given.
  std::vector<double> derivative(const model::TrackInput& input, double tau_s, const std::vector<double>& x,
                                 std::vector<NaiveWheelOutput>* wheels = nullptr) const;

  // Derivative evaluations and accepted / rejected steps so far (all ticks).
  long long derivative_count() const { return derivatives_; }
  long long accepted_steps() const { return accepted_steps_; }
  long long rejected_steps() const { return rejected_steps_; }

 private:
  struct Body {
    double mass_kg;
    double inertia_kgm2[3];  // roll, pitch, yaw
    double x_m;              // along the track from the carbody CG
    double height_m;         // CG above the rail plane
    std::vector<int> dof;    // global index of y, z, roll, pitch, yaw; -1 where absent
  };
  struct Spring {
    int parent, child;
    Eigen::Vector3d r_parent, r_child;
    double ds_m;
    Eigen::Matrix3d K, C;
    double preload_N;
  };
  struct CentreLink {
    int bogie;
    Eigen::Vector3d r_carbody, r_bogie;
    double ds_m;
  };

  Eigen::MatrixXd point_jacobian(int body, const Eigen::Vector3d& r, bool with_translation) const;

  model::VehicleParams params_;
  model::ContactParams contact_;
  std::vector<Body> bodies_;
  std::vector<Spring> springs_;
  std::vector<CentreLink> centre_links_;
  Eigen::MatrixXd mass_matrix_;
  NaiveIntegrator integrator_;
  double abs_tolerance_, rel_tolerance_;
  double dt_s_;  // step size proposed by the controller, carried between ticks
  std::vector<double> x_;
  std::vector<NaiveWheelOutput> out_;
  mutable long long derivatives_ = 0;
  long long accepted_steps_ = 0;
  long long rejected_steps_ = 0;
};

}  // namespace derail::bench
