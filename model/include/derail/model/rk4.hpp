#pragma once
// Classical fixed-step fourth-order Runge-Kutta. The combination is written out coefficient by
// coefficient (no expression templates, no fused multiply-add) so it rounds the same everywhere.
#include <Eigen/Core>

namespace derail::model {

// Workspace for rk4_step: four stage derivatives and one stage state, all fixed size.
template <int N>
struct Rk4Workspace {
  Eigen::Matrix<double, N, 1> k1, k2, k3, k4, stage;
};

// Advances x by h from time t, with w.k1 already holding f(t, x) (computed by the caller for
// something else, e.g. a force sample at that instant): the same bits as rk4_step.
template <int N, class F>
void rk4_step_given_k1(F&& f, double t, double h, Eigen::Matrix<double, N, 1>& x, Rk4Workspace<N>& w) {
  const double half = 0.5 * h;
  for (int i = 0; i < N; ++i) w.stage[i] = x[i] + half * w.k1[i];
  f(t + half, w.stage, w.k2);
  for (int i = 0; i < N; ++i) w.stage[i] = x[i] + half * w.k2[i];
  f(t + half, w.stage, w.k3);
  for (int i = 0; i < N; ++i) w.stage[i] = x[i] + h * w.k3[i];
  f(t + h, w.stage, w.k4);
  const double sixth = h / 6.0;
  for (int i = 0; i < N; ++i) x[i] = x[i] + sixth * (w.k1[i] + 2.0 * w.k2[i] + 2.0 * w.k3[i] + w.k4[i]);
}

// Advances x by h from time t. f(t, x, xdot) evaluates the derivative.
template <int N, class F>
void rk4_step(F&& f, double t, double h, Eigen::Matrix<double, N, 1>& x, Rk4Workspace<N>& w) {
  f(t, x, w.k1);
  rk4_step_given_k1<N>(f, t, h, x, w);
}

}  // namespace derail::model
