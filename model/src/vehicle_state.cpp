#include "derail/model/vehicle_state.hpp"

namespace derail::model {

const char* body_name(int body) {
  constexpr const char* names[kBodies] = {"carbody",   "bogie1",    "bogie2",   "wheelset1",
                                          "wheelset2", "wheelset3", "wheelset4"};
  return (body >= 0 && body < kBodies) ? names[body] : "?";
}

const char* dof_name(int dof) {
  constexpr const char* names[5] = {"y", "z", "roll", "pitch", "yaw"};
  return (dof >= 0 && dof < 5) ? names[dof] : "?";
}

}  // namespace derail::model
