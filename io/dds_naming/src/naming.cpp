// Naming's words, in a library of its own (derail_dds_naming): the monitor's configuration reads
// them in every build, without Cyclone DDS.
#include "derail/dds/naming.hpp"

#include <array>
#include <cstddef>

namespace derail::dds {
namespace {

constexpr auto kNamingNames = std::to_array<std::string_view>({"native", "ros2"});
static_assert(kNamingNames.size() == static_cast<std::size_t>(Naming::ros2) + 1);

}  // namespace

std::string_view to_string(Naming naming) {
  const auto i = static_cast<std::size_t>(naming);
  return i < kNamingNames.size() ? kNamingNames[i] : "unknown";
}

std::optional<Naming> parse_naming(std::string_view text) {
  for (std::size_t i = 0; i < kNamingNames.size(); ++i)
    if (kNamingNames[i] == text) return static_cast<Naming>(i);
  return std::nullopt;
}

}  // namespace derail::dds
