#pragma once
// Built-in parameter sets and the source paper's soft/hard variants.
#include <optional>
#include <string_view>

#include "derail/model/vehicle_params.hpp"

namespace derail::model {

// A high-speed 31-DOF set (docs/physics.md, "Parameter sets"), completed with the documented choices in
// parameter_sets.cpp.
VehicleParams default_high_speed_vehicle();
// Manchester Benchmark vehicle 1 (Iwnicki 1998).
VehicleParams manchester_benchmark_vehicle();

// Sets contact_table_hash to the built-in table of the set's profiles, track and wheel radius
// (builtin_contact_geometries.hpp); false, and hash 0, if none is built in.
bool use_builtin_contact_table(VehicleParams& params);

// The paper's varied parameters and their soft/hard values.
enum class VariedParameter { Kpz, Kpy, Csz, Csy };
enum class Stiffness { soft, hard };

std::optional<VariedParameter> parse_varied_parameter(std::string_view name);
std::optional<Stiffness> parse_stiffness(std::string_view name);
const char* to_string(VariedParameter p);
const char* to_string(Stiffness s);

// Value of the varied parameter in the paper's (and our) variant, SI units.
double variant_value(VariedParameter p, Stiffness s);
void apply_variant(VehicleParams& params, VariedParameter p, Stiffness s);

}  // namespace derail::model
