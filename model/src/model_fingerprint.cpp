#include "derail/model/model_fingerprint.hpp"

#include "derail/model/fnv1a.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/track_input.hpp"
#include "derail/model/vehicle.hpp"

namespace derail::model {

std::uint64_t model_fingerprint(const VehicleParams& params, const ContactGeometry* contact_table) {
  Vehicle v(params, contact_table);
  VehicleState s;
  // 12 mm: past the flange clearance of the built-in sets, toward the outer rail of the curve.
  for (int i = 0; i < kWheelsets; ++i) s.pos(VehicleState::wheelset(i), Dof::y) = -0.012;
  v.set_state(s);
  const double kappa_per_m = 1.0 / 1500.0;
  const TrackInput in = TrackInput::uniform(kmh_to_mps(250.0), kappa_per_m, cant_angle_rad(0.1, kappa_per_m));
  Fnv1a h;
  for (int k = 0; k < kFingerprintTicks; ++k) {
    const TickOutput& out = v.step(in);
    for (const WheelOutput& w : out.wheel) {
      h.add(w.Y_N);
      h.add(w.Q_N);
    }
    h.add_u64(out.status);
  }
  for (int i = 0; i < kStates; ++i) h.add(v.state().q[i]);
  return h.h;
}

}  // namespace derail::model
