#include "derail/monitor/format_status.hpp"

#include <array>

namespace derail::monitor {
namespace {

// In FormatStatus order; the file's name goes before it in every message.
constexpr std::array<const char*, kFormatStatusCount> kTexts{
    "ok",
    "truncated (shorter than its header says)",
    "not this kind of file (bad magic)",
    "unsupported format version",
    "a reserved header word is not 0",
    "longer than its header says",
    "damaged (content hash mismatch)",
    "a value no configuration can have",
    "its grid is not usable",
    "built from other inputs than this configuration",
    "built for another curve transition than this configuration",
    "a cell holds a non-finite value or undefined flag bits",
    "a track quality class is not usable (code, name, source or statistics)",
};
static_assert(static_cast<std::size_t>(FormatStatus::bad_quality_class) + 1 == kTexts.size());

}  // namespace

const char* to_string(FormatStatus s) {
  const auto i = static_cast<std::size_t>(s);
  // cppcheck-suppress CastIntegerToAddressAtReturn ; false positive: both arms are string literals
  return i < kTexts.size() ? kTexts[i] : "?";
}

}  // namespace derail::monitor
