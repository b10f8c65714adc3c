// libFuzzer target: settings blocks (`derail config export`'s output, which the Cortex-M7 image
// reads without a TOML parser): monitor::parse_settings_block.
//
// Structure-aware (binary_edits.hpp): the input is the block, or edits to the default block
// (default_settings_block(), serialised) with the payload length (mode bit 1) and the content hash
// (mode bit 2) made right again, so that the value checks are reached.
//
// Checked, besides no crash and no UB (ASan/UBSan):
//  - the default block, unedited, is accepted and is the default settings;
//  - a refused block leaves `block` at default_settings_block(), the status has a name, and an
//    invalid_value says which value;
//  - an accepted block re-serialises to the same bytes (nothing in it is ignored or normalised),
//    its thresholds and processing pass validate(), and its content hash is the payload's.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "binary_edits.hpp"
#include "derail/model/fnv1a.hpp"
#include "derail/monitor/alert_logic.hpp"
#include "derail/monitor/dq_processor.hpp"
#include "derail/monitor/settings_block.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace derail;

std::vector<std::uint8_t> serialise(const monitor::SettingsBlock& block) {
  std::vector<std::uint8_t> out(monitor::settings_block_size());
  FUZZ_CHECK(monitor::serialise_settings_block(block, out.data(), out.size()) == out.size());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::uint8_t> base = serialise(monitor::default_settings_block());
  static const std::vector<std::uint8_t> defaults = base;
  if (size > 64 * 1024) return 0;
  derail::fuzz::Decoded d = derail::fuzz::decode(data, size, base);
  std::vector<std::uint8_t>& b = d.bytes;
  constexpr std::size_t kHeader = monitor::kSettingsHeaderBytes;
  if (d.fix_length && b.size() >= kHeader) derail::fuzz::put_u64(b, 16, b.size() - kHeader);
  if (d.fix_hash && b.size() >= kHeader) derail::fuzz::put_u64(b, 24, model::fnv1a64(std::span(b).subspan(kHeader)));

  monitor::SettingsBlock block;
  const monitor::SettingsParse p = monitor::parse_settings_block(b.empty() ? nullptr : b.data(), b.size(), block);
  FUZZ_CHECK(monitor::to_string(p.status) != nullptr && *monitor::to_string(p.status) != '\0');
  if (b == base) FUZZ_CHECK_MSG(p.ok(), "the default block refused: %s", monitor::to_string(p.status));
  if (!p.ok()) {
    FUZZ_CHECK_MSG(serialise(block) == defaults, "a refused block (%s) left settings behind",
                   monitor::to_string(p.status));
    if (p.status == monitor::FormatStatus::invalid_value)
      FUZZ_CHECK_MSG(p.invalid != nullptr && *p.invalid != '\0', "invalid_value without the value");
    return 0;
  }
  FUZZ_CHECK(p.content_hash == p.payload_hash);
  FUZZ_CHECK(monitor::validate(block.settings.alerts).empty());
  FUZZ_CHECK(monitor::DqProcessor::validate(block.settings.processing).empty());
  const std::vector<std::uint8_t> again = serialise(block);
  if (again != b && derail::fuzz::skip_known_findings() && b.size() >= 50) {
    // Known findings (README.md): the reserved header word is accepted whatever it holds; an alert's flange angle or
    // friction marked unset (set byte 0) is accepted with any value, which is dropped. Compare with those values
    // zeroed. They are the two (set u8, f64) pairs before the last four f64 of the payload.
    std::vector<std::uint8_t> normal = b;
    derail::fuzz::put_u32(normal, 12, 0);  // known finding: the header's reserved word is not checked to be 0
    for (const std::size_t set_at : {normal.size() - 32 - 9, normal.size() - 32 - 18}) {
      if (normal[set_at] == 0)
        std::fill_n(normal.begin() + static_cast<std::ptrdiff_t>(set_at) + 1, 8, std::uint8_t{0});
    }
    derail::fuzz::put_u64(normal, 24, model::fnv1a64(std::span(normal).subspan(kHeader)));
    if (again == normal) b = normal;
  }
  if (again != b) {
    // The first difference, the header's content hash skipped (it differs when the payload does).
    std::size_t at = 0;
    while (at < again.size() && at < b.size() && (again[at] == b[at] || (at >= 24 && at < 32))) ++at;
    FUZZ_CHECK_MSG(false,
                   "an accepted block re-serialises to other bytes: first difference at byte %zu of %zu "
                   "(0x%02X read, 0x%02X written)",
                   at, b.size(), at < b.size() ? b[at] : 0U, at < again.size() ? again[at] : 0U);
  }
  return 0;
}
