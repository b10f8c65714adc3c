#include "derail/profiles/profile_choice.hpp"

#include "derail/profiles/profile_csv.hpp"
#include "derail/profiles/rail_60e1.hpp"
#include "derail/profiles/s1002_wheel.hpp"

namespace derail::profiles {
namespace {

bool is_csv(const std::string& name) { return name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0; }

ProfileChoice from_file(const std::string& path) {
  ProfileChoice c;
  ProfileLoadResult r = load_profile_csv(path);
  if (r.ok)
    c.curve = std::move(r.profile);
  else
    c.error = std::move(r.error);
  return c;
}

}  // namespace

ProfileChoice choose_wheel_profile(const std::string& name) {
  if (name == "S1002" || name == "s1002") return {std::make_shared<S1002Wheel>(), ""};
  if (is_csv(name)) return from_file(name);
  return {nullptr, "--wheel: '" + name + "' is neither a built-in wheel profile (S1002) nor a FILE.csv"};
}

ProfileChoice choose_rail_profile(const std::string& name) {
  if (name == "60E1" || name == "60e1" || name == "UIC60") return {std::make_shared<Rail60E1>(), ""};
  if (is_csv(name)) return from_file(name);
  return {nullptr, "--rail: '" + name + "' is neither a built-in rail profile (60E1) nor a FILE.csv"};
}

}  // namespace derail::profiles
