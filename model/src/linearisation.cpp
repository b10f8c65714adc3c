#include "derail/model/linearisation.hpp"

#include <cmath>

namespace derail::model {

void linearise(const VehicleDynamics& dynamics, const TrackFrame& frame, const StateVector& x,
               StateJacobian& jacobian) {
  StateVector xp, xm, fp, fm;
  for (int j = 0; j < kStates; ++j) {
    const double h = 1e-7 * (1.0 + std::fabs(x[j]));
    xp = x;
    xm = x;
    xp[j] += h;
    xm[j] -= h;
    dynamics.derivative(frame, 0.0, xp, fp);
    dynamics.derivative(frame, 0.0, xm, fm);
    for (int i = 0; i < kStates; ++i) jacobian(i, j) = (fp[i] - fm[i]) / (2.0 * h);
  }
}

}  // namespace derail::model
