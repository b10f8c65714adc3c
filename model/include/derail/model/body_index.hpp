#pragma once
// The bodies and degrees of freedom of the 31-DOF vehicle, by index (no Eigen, no state): the one
// place that spells the layout. Carbody 0, bogies 1..2 (1 leads), wheelsets 3..6 (3 leads, two per
// bogie). Positions q[0..30], then velocities q[31..61]:
//   carbody  y z phi theta psi     q[0..4]
//   bogie 1  y z phi theta psi     q[5..9]     (leading bogie, x = +half bogie spacing)
//   bogie 2  y z phi theta psi     q[10..14]
//   wheelset 1..4  y z phi psi     q[15..30]   (no pitch: spin is the nominal V/r0)

namespace derail::model {

inline constexpr int kBodies = 7;  // carbody, 2 bogies, 4 wheelsets
inline constexpr int kDof = 31;
inline constexpr int kStates = 2 * kDof;

enum class Body : int {
  carbody = 0,
  bogie1 = 1,
  bogie2 = 2,
  wheelset1 = 3,
  wheelset2 = 4,
  wheelset3 = 5,
  wheelset4 = 6
};
// Body indices by role.
inline constexpr int kCarbodyBody = 0;
constexpr int bogie_body(int j) { return 1 + j; }
constexpr int wheelset_body(int i) { return 3 + i; }
constexpr int bogie_body_of_wheelset(int i) { return bogie_body(i / 2); }
enum class Dof : int { y = 0, z = 1, roll = 2, pitch = 3, yaw = 4 };

constexpr bool has_pitch(int body) { return body < wheelset_body(0); }
constexpr int body_dof_count(int body) { return has_pitch(body) ? 5 : 4; }

// Index of a body's first position coordinate in q.
constexpr int body_offset(int body) { return body < 3 ? 5 * body : 15 + 4 * (body - 3); }

// Index of (body, dof) in the position half of q, or -1 where the DOF does not exist (wheelset pitch).
constexpr int dof_index(int body, int dof) {
  if (has_pitch(body)) return body_offset(body) + dof;
  if (dof == static_cast<int>(Dof::pitch)) return -1;
  return body_offset(body) + (dof < 3 ? dof : dof - 1);
}
constexpr int dof_index(Body body, Dof dof) { return dof_index(static_cast<int>(body), static_cast<int>(dof)); }

}  // namespace derail::model
