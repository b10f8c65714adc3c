#pragma once
// A fingerprint of the model's arithmetic for one parameter set: the hash of the state and outputs
// after a short fixed run (a curve entered at speed from an offset that puts a flange on the rail,
// so suspension, creep, flange and normal-load terms all take part). Data computed from the model
// ahead of time (the curving map) carries it, so a map built by another version of the model is
// recognised as foreign even when the parameters agree.
#include <cstdint>

#include "derail/model/contact_geometry.hpp"
#include "derail/model/vehicle_params.hpp"

namespace derail::model {

inline constexpr int kFingerprintTicks = 40;  // 0.2 s

// `contact_table`: as Vehicle's (null: the built-in table of the set's hash).
std::uint64_t model_fingerprint(const VehicleParams& params, const ContactGeometry* contact_table = nullptr);

}  // namespace derail::model
