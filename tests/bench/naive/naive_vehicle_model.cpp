#include "naive/naive_vehicle_model.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>

#include "derail/model/body_index.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/suspension_topology.hpp"
#include "derail/model/vehicle.hpp"
#include "derail/model/wheel_index.hpp"

namespace derail::bench {
namespace {

enum DofName { kY = 0, kZ = 1, kRoll = 2, kPitch = 3, kYaw = 4 };

// Every body's own track frame: the wheelsets' given, a bogie the mean of its wheelsets, the carbody
// the mean of its bogies.
struct BodyTrack {
  std::vector<double> curvature_per_m, cant_rad;
};

// The per-body means of one per-wheelset quantity.
std::vector<double> per_body(const model::TrackInput& in, double model::TrackPoint::*field) {
  std::vector<double> v(7, 0.0);
  for (int i = 0; i < 4; ++i)
    v[static_cast<std::size_t>(model::wheelset_body(i))] = in.at[static_cast<std::size_t>(i)].*field;
  for (int j = 0; j < 2; ++j) {
    const auto b = static_cast<std::size_t>(model::bogie_body(j)),
               w = static_cast<std::size_t>(model::wheelset_body(2 * j));
    v[b] = 0.5 * (v[w] + v[w + 1]);
  }
  v[0] = 0.5 * (v[1] + v[2]);
  return v;
}

BodyTrack body_track(const model::TrackInput& in) {
  return {per_body(in, &model::TrackPoint::curvature_per_m), per_body(in, &model::TrackPoint::cant_rad)};
}

// The same frames' rates of change (a transition): what the dampers see of the curve terms.
BodyTrack body_track_rate(const model::TrackInput& in) {
  return {per_body(in, &model::TrackPoint::curvature_rate_per_m_s), per_body(in, &model::TrackPoint::cant_rate_radps)};
}

// Deflection a child's point sees because its track frame is yawed, shifted and rolled against the
// parent's (mean curvature of the two over the distance ds between them).
Eigen::Vector3d curve_deflection(const BodyTrack& t, int parent, int child, double ds_m, const Eigen::Vector3d& r_child,
                                 double child_height_m) {
  const std::size_t p = static_cast<std::size_t>(parent), c = static_cast<std::size_t>(child);
  const double kappa = 0.5 * (t.curvature_per_m[p] + t.curvature_per_m[c]);
  const double yaw = kappa * ds_m;
  const double lateral = 0.5 * kappa * ds_m * ds_m;
  const double roll = -(t.cant_rad[c] - t.cant_rad[p]);
  return {-yaw * r_child.y(), lateral + yaw * r_child.x() - roll * (child_height_m + r_child.z()), roll * r_child.y()};
}

}  // namespace

NaiveVehicleModel::NaiveVehicleModel(const model::VehicleParams& params, NaiveIntegrator integrator,
                                     double abs_tolerance, double rel_tolerance)
    : params_(params),
      contact_{},
      integrator_(integrator),
      abs_tolerance_(abs_tolerance),
      rel_tolerance_(rel_tolerance),
      dt_s_(1e-4),
      x_(kStates, 0.0),
      out_(8) {
  const model::VehicleParams& p = params_;
  const double h_wheelset = p.wheel_radius_m;
  const double h_bogie = h_wheelset + p.bogie_cg_to_primary_m;
  const double h_carbody = h_bogie + p.bogie_cg_to_secondary_m + p.carbody_cg_to_secondary_m;
  const double lb = p.half_bogie_spacing_m, lw = p.half_wheelbase_m;

  // Bodies: carbody, bogie 1 (leading), bogie 2, wheelsets 1..4; coordinates numbered in that order.
  int next = 0;
  auto add_body = [&](double m, double ixx, double iyy, double izz, double x, double h, bool pitch) {
    Body b{m, {ixx, iyy, izz}, x, h, std::vector<int>(5, -1)};
    for (int d = 0; d < 5; ++d) {
      if (d == kPitch && !pitch) continue;
      b.dof[static_cast<std::size_t>(d)] = next++;
    }
    bodies_.push_back(b);
  };
  add_body(p.carbody_mass_kg, p.carbody_roll_inertia_kgm2, p.carbody_pitch_inertia_kgm2, p.carbody_yaw_inertia_kgm2,
           0.0, h_carbody, true);
  for (double xb : {lb, -lb})
    add_body(p.bogie_mass_kg, p.bogie_roll_inertia_kgm2, p.bogie_pitch_inertia_kgm2, p.bogie_yaw_inertia_kgm2, xb,
             h_bogie, true);
  for (double xw : {lb + lw, lb - lw, -lb + lw, -lb - lw})
    add_body(p.wheelset_mass_kg, p.wheelset_roll_inertia_kgm2, 0.0, p.wheelset_yaw_inertia_kgm2, xw, h_wheelset, false);

  mass_matrix_ = Eigen::MatrixXd::Zero(kDof, kDof);
  for (const Body& b : bodies_) {
    const double diag[5] = {b.mass_kg, b.mass_kg, b.inertia_kgm2[0], b.inertia_kgm2[1], b.inertia_kgm2[2]};
    for (int d = 0; d < 5; ++d) {
      const int i = b.dof[static_cast<std::size_t>(d)];
      if (i >= 0) mass_matrix_(i, i) = diag[d];
    }
  }

  const double primary_preload = (p.carbody_mass_kg + 2.0 * p.bogie_mass_kg) * model::kGravity_mps2 / 8.0;
  const double secondary_preload = p.carbody_mass_kg * model::kGravity_mps2 / 4.0;
  const Eigen::Matrix3d Kp =
      Eigen::Vector3d(p.primary_kx_N_per_m, p.primary_ky_N_per_m, p.primary_kz_N_per_m).asDiagonal();
  const Eigen::Matrix3d Cp =
      Eigen::Vector3d(p.primary_cx_Ns_per_m, p.primary_cy_Ns_per_m, p.primary_cz_Ns_per_m).asDiagonal();
  const Eigen::Matrix3d Ks =
      Eigen::Vector3d(p.secondary_kx_N_per_m, p.secondary_ky_N_per_m, p.secondary_kz_N_per_m).asDiagonal();
  const Eigen::Matrix3d Cs =
      Eigen::Vector3d(p.secondary_cx_Ns_per_m, p.secondary_cy_Ns_per_m, p.secondary_cz_Ns_per_m).asDiagonal();
  for (int ws = 0; ws < 4; ++ws) {
    const int bogie = model::bogie_body_of_wheelset(ws), body = model::wheelset_body(ws);
    const double ds = bodies_[static_cast<std::size_t>(body)].x_m - bodies_[static_cast<std::size_t>(bogie)].x_m;
    for (double y : {p.primary_lateral_semi_spacing_m, -p.primary_lateral_semi_spacing_m})
      springs_.push_back({bogie, body, {ds, y, -p.bogie_cg_to_primary_m}, {0.0, y, 0.0}, ds, Kp, Cp, primary_preload});
  }
  for (int bogie = 1; bogie <= 2; ++bogie) {
    const double ds = bodies_[static_cast<std::size_t>(bogie)].x_m;
    for (double y : {p.secondary_lateral_semi_spacing_m, -p.secondary_lateral_semi_spacing_m})
      springs_.push_back({0,
                          bogie,
                          {ds, y, -p.carbody_cg_to_secondary_m},
                          {0.0, y, p.bogie_cg_to_secondary_m},
                          ds,
                          Ks,
                          Cs,
                          secondary_preload});
    centre_links_.push_back(
        {bogie, {ds, 0.0, -p.carbody_cg_to_secondary_m}, {0.0, 0.0, p.bogie_cg_to_secondary_m}, ds});
  }

  const double total_mass_kg = p.carbody_mass_kg + 2.0 * p.bogie_mass_kg + 4.0 * p.wheelset_mass_kg;
  contact_ = model::ContactParams::from(p, total_mass_kg * model::kGravity_mps2 / 8.0);
}

// Displacement of body point r per unit generalised coordinate (small rotations: u = t + omega x r).
Eigen::MatrixXd NaiveVehicleModel::point_jacobian(int body, const Eigen::Vector3d& r, bool with_translation) const {
  const std::vector<int>& d = bodies_[static_cast<std::size_t>(body)].dof;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, kDof);
  if (with_translation) {
    J(1, d[kY]) = 1.0;
    J(2, d[kZ]) = 1.0;
  }
  J(1, d[kRoll]) = -r.z();
  J(2, d[kRoll]) = r.y();
  if (d[kPitch] >= 0) {
    J(0, d[kPitch]) = r.z();
    J(2, d[kPitch]) = -r.x();
  }
  J(0, d[kYaw]) = -r.y();
  J(1, d[kYaw]) = r.x();
  return J;
}

void NaiveVehicleModel::set_state(const std::vector<double>& x) { x_ = x; }

std::vector<double> NaiveVehicleModel::derivative(const model::TrackInput& input, double tau_s,
                                                  const std::vector<double>& x,
                                                  std::vector<NaiveWheelOutput>* wheels) const {
  ++derivatives_;
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(x.data(), kDof);
  const Eigen::VectorXd qd = Eigen::Map<const Eigen::VectorXd>(x.data() + kDof, kDof);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(kDof);
  const BodyTrack track = body_track(input);
  const BodyTrack track_rate = body_track_rate(input);
  const double V = input.speed_mps, g = model::kGravity_mps2;

  // Centrifugal and cant pseudo-forces in each body's track plane.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = bodies_[b];
    const double k = track.curvature_per_m[b], c = track.cant_rad[b];
    F[body.dof[kY]] += body.mass_kg * (-V * V * k * std::cos(c) + g * std::sin(c));
    F[body.dof[kZ]] += body.mass_kg * (g * (1.0 - std::cos(c)) - V * V * k * std::sin(c));
  }

  // Spring-dampers: relative displacement of the attachment points plus the frames' curve terms.
  for (const Spring& s : springs_) {
    const Eigen::MatrixXd J = point_jacobian(s.child, s.r_child, true) - point_jacobian(s.parent, s.r_parent, true);
    const Eigen::Vector3d d = J * q + curve_deflection(track, s.parent, s.child, s.ds_m, s.r_child,
                                                       bodies_[static_cast<std::size_t>(s.child)].height_m);
    const Eigen::Vector3d dv = J * qd + curve_deflection(track_rate, s.parent, s.child, s.ds_m, s.r_child,
                                                         bodies_[static_cast<std::size_t>(s.child)].height_m);
    const Eigen::Vector3d f = -(s.K * d + s.C * dv);
    F += J.transpose() * f;
    // The static preload stays vertical as the bodies rotate: moments from the rotated lever arms.
    const Eigen::Vector3d rot_p = point_jacobian(s.parent, s.r_parent, false) * q;
    const Eigen::Vector3d rot_c = point_jacobian(s.child, s.r_child, false) * q;
    const std::vector<int>& dp = bodies_[static_cast<std::size_t>(s.parent)].dof;
    const std::vector<int>& dc = bodies_[static_cast<std::size_t>(s.child)].dof;
    F[dp[kRoll]] += s.preload_N * rot_p.y();
    if (dp[kPitch] >= 0) F[dp[kPitch]] -= s.preload_N * rot_p.x();
    F[dc[kRoll]] -= s.preload_N * rot_c.y();
    if (dc[kPitch] >= 0) F[dc[kPitch]] += s.preload_N * rot_c.x();
    // The child carries the preload at the parent's point, d away from its own.
    F[dc[kRoll]] += s.preload_N * d.y();
    if (dc[kPitch] >= 0) F[dc[kPitch]] -= s.preload_N * d.x();
  }

  // Bogie centre: lateral bump stop, anti-roll bar, bogie yaw stiffness.
  for (const CentreLink& c : centre_links_) {
    const Eigen::MatrixXd J = point_jacobian(c.bogie, c.r_bogie, true) - point_jacobian(0, c.r_carbody, true);
    const Eigen::Vector3d cd =
        curve_deflection(track, 0, c.bogie, c.ds_m, c.r_bogie, bodies_[static_cast<std::size_t>(c.bogie)].height_m);
    const double lateral = J.row(1).dot(q) + cd.y();
    const double f_bump = -model::bump_stop_force_N(params_.lateral_bump_stop, lateral);
    F += J.transpose() * Eigen::Vector3d(0.0, f_bump, 0.0);

    const std::vector<int>& db = bodies_[static_cast<std::size_t>(c.bogie)].dof;
    const std::vector<int>& dcar = bodies_[0].dof;
    const std::size_t bg = static_cast<std::size_t>(c.bogie);
    const double kappa = 0.5 * (track.curvature_per_m[0] + track.curvature_per_m[bg]);
    const double roll = q[db[kRoll]] - (track.cant_rad[bg] - track.cant_rad[0]) - q[dcar[kRoll]];
    const double m_roll = -params_.anti_roll_stiffness_Nm_per_rad * roll;
    F[db[kRoll]] += m_roll;
    F[dcar[kRoll]] -= m_roll;
    const double yaw = q[db[kYaw]] + kappa * c.ds_m - q[dcar[kYaw]];
    const double m_yaw = -params_.secondary_yaw_stiffness_Nm_per_rad * yaw;
    F[db[kYaw]] += m_yaw;
    F[dcar[kYaw]] -= m_yaw;
  }

  // Wheel-rail contact (the shared physics) and the spinning wheelsets' gyroscopic couplings.
  const double spin_momentum = params_.wheelset_spin_inertia_kgm2 * V / params_.wheel_radius_m;
  for (int i = 0; i < 4; ++i) {
    const std::size_t b = static_cast<std::size_t>(model::wheelset_body(i));
    const std::vector<int>& d = bodies_[b].dof;
    model::TrackPoint rail = input.at[static_cast<std::size_t>(i)];
    for (std::size_t s = 0; s < 2; ++s) {
      rail.rail_lateral_m[s] += tau_s * rail.rail_lateral_rate_mps[s];
      rail.rail_vertical_m[s] += tau_s * rail.rail_vertical_rate_mps[s];
    }
    const model::WheelsetMotion m{q[d[kY]],  q[d[kZ]],  q[d[kRoll]],  q[d[kYaw]],
                                  qd[d[kY]], qd[d[kZ]], qd[d[kRoll]], qd[d[kYaw]]};
    const double kappa = track.curvature_per_m[b];
    const model::WheelsetContact wc = model::wheelset_contact(contact_, m, rail, V, kappa);
    F[d[kY]] += wc.force_y_N;
    F[d[kZ]] += wc.force_z_N;
    F[d[kRoll]] += wc.moment_x_Nm + spin_momentum * (qd[d[kYaw]] + V * kappa);
    F[d[kYaw]] += wc.moment_z_Nm - spin_momentum * qd[d[kRoll]];
    if (wheels != nullptr) {
      for (std::size_t s = 0; s < 2; ++s) {
        NaiveWheelOutput& o = (*wheels)[static_cast<std::size_t>(2 * i) + s];
        o.Y_N = wc.wheel[s].Y_N;
        o.Q_N = wc.wheel[s].Q_N;
        o.lifted = wc.wheel[s].lifted;
        o.dq = o.lifted ? 0.0 : o.Y_N / o.Q_N;
      }
    }
  }

  // M q'' = F, with a general solver, as one would for a mass matrix of unknown structure.
  const Eigen::VectorXd qdd = mass_matrix_.partialPivLu().solve(F);
  std::vector<double> xdot(kStates);
  for (int i = 0; i < kDof; ++i) {
    xdot[static_cast<std::size_t>(i)] = qd[i];
    xdot[static_cast<std::size_t>(kDof + i)] = qdd[i];
  }
  return xdot;
}

const std::vector<NaiveWheelOutput>& NaiveVehicleModel::step(const model::TrackInput& input) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  auto system = [&](const State& x, State& dxdt, double t) { dxdt = derivative(input, t, x); };
  if (integrator_ == NaiveIntegrator::rk4_model_substeps) {
    odeint::runge_kutta4<State> rk4;
    const int substeps = model::Vehicle::substeps_at(input.speed_mps);  // the real model's band
    const double h = kTick_s / substeps;
    for (int k = 0; k < substeps; ++k) rk4.do_step(system, x_, k * h, h);
    accepted_steps_ += substeps;
    derivative(input, kTick_s, x_, &out_);
    return out_;
  }
  // A fresh controlled stepper per tick: its first-same-as-last derivative belongs to this input.
  auto stepper = odeint::make_controlled(abs_tolerance_, rel_tolerance_, odeint::runge_kutta_dopri5<State>());
  double t = 0.0;
  int rejected_in_a_row = 0;
  while (t < kTick_s * (1.0 - 1e-12) && rejected_in_a_row < 1000) {
    const bool cut_at_tick_end = dt_s_ >= kTick_s - t;
    double h = cut_at_tick_end ? kTick_s - t : dt_s_;
    if (stepper.try_step(system, x_, t, h) == odeint::success) {
      ++accepted_steps_;
      rejected_in_a_row = 0;
      if (!cut_at_tick_end) dt_s_ = h;  // a step cut short at the tick's end says nothing of the size
    } else {
      ++rejected_steps_;
      ++rejected_in_a_row;
      dt_s_ = h;
    }
  }
  derivative(input, kTick_s, x_, &out_);
  return out_;
}

}  // namespace derail::bench
