// Names of the codec's small enums, for logs and reports.
#include <array>
#include <cstddef>

#include "derail/can/encode_status.hpp"
#include "derail/can/reject_reason.hpp"

namespace derail::can {

namespace {

// Names in the order of the enum's values, which run from 0 without a gap.
constexpr std::array<std::string_view, kRejectReasonCount> kRejectReasonNames{
    "none", "unknown_id", "wrong_dlc", "crc_mismatch", "counter_repeated", "counter_skipped", "signal_out_of_range"};
static_assert(static_cast<std::size_t>(RejectReason::signal_out_of_range) + 1 == kRejectReasonNames.size());

constexpr std::array<std::string_view, 3> kEncodeStatusNames{"ok", "clamped", "not_finite"};
static_assert(static_cast<std::size_t>(EncodeStatus::not_finite) + 1 == kEncodeStatusNames.size());

template <class Enum, std::size_t N>
std::string_view name_of(Enum value, const std::array<std::string_view, N>& names) {
  const auto i = static_cast<std::size_t>(value);
  // cppcheck-suppress returnDanglingLifetime ; false positive: views of static literals
  return i < N ? names[i] : "invalid";
}

}  // namespace

std::string_view to_string(RejectReason reason) { return name_of(reason, kRejectReasonNames); }

std::string_view to_string(EncodeStatus status) { return name_of(status, kEncodeStatusNames); }

}  // namespace derail::can
