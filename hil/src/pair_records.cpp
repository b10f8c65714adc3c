#include "derail/hil/pair_records.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

#include "derail/can/frame_set.hpp"

namespace derail::hil {
namespace {

constexpr std::uint32_t kMasterTick = 0x240, kCheckerTick = 0x244;
constexpr std::uint32_t kAlert = 0x220;
constexpr int kChannelDisagreement = 7;        // DA_Reason
using Payload = std::array<std::uint8_t, 21>;  // bytes 1..7 of the record's three frames

// Records by tick: three frames in order from `first_id`, their payloads joined.
std::map<std::uint32_t, Payload> records_of(const std::vector<candump::LoggedFrame>& frames, std::uint32_t first_id,
                                            std::int64_t until_ns) {
  std::map<std::uint32_t, Payload> out;
  Payload partial{};
  std::uint32_t tick = 0;
  std::uint32_t next = 0;  // frames of the open record seen; 0 none
  for (const candump::LoggedFrame& f : frames) {
    if (f.time_ns >= until_ns) break;
    if (f.kind != candump::FrameKind::data || f.id < first_id || f.id > first_id + 2 || f.len != 8) continue;
    const std::uint32_t index = f.id - first_id;
    if (index != next) {  // out of order: start again at the next record's first frame
      next = 0;
      if (index != 0) continue;
    }
    if (index == 0)
      tick = static_cast<std::uint32_t>(f.data[4]) | static_cast<std::uint32_t>(f.data[5]) << 8 |
             static_cast<std::uint32_t>(f.data[6]) << 16 | static_cast<std::uint32_t>(f.data[7]) << 24;
    std::copy(f.data.begin() + 1, f.data.begin() + 8, partial.begin() + 7 * index);
    next = index + 1;
    if (next == 3) {
      out[tick] = partial;
      next = 0;
    }
  }
  return out;
}

}  // namespace

bool is_record_frame(const candump::LoggedFrame& f) {
  return f.kind == candump::FrameKind::data && !f.extended && can::is_channel_check_message(f.id);
}

std::vector<candump::LoggedFrame> without_records(const std::vector<candump::LoggedFrame>& frames) {
  std::vector<candump::LoggedFrame> out;
  out.reserve(frames.size());
  for (const candump::LoggedFrame& f : frames)
    if (!is_record_frame(f)) out.push_back(f);
  return out;
}

PairRecords compare_pair_records(const std::vector<candump::LoggedFrame>& master_bus,
                                 const std::vector<candump::LoggedFrame>& checker_bus, std::int64_t until_ns) {
  const std::map<std::uint32_t, Payload> a = records_of(master_bus, kMasterTick, until_ns);
  const std::map<std::uint32_t, Payload> b = records_of(checker_bus, kCheckerTick, until_ns);
  PairRecords r;
  r.master = a.size();
  r.checker = b.size();
  std::size_t seen = 0;
  for (const auto& [tick, payload] : a) {
    ++seen;
    const auto it = b.find(tick);
    if (it == b.end()) {
      if (a.size() - seen < kRecordsInFlight) continue;
      if (r.missing++ == 0) r.first_missing_tick = tick;
    } else if (it->second == payload) {
      ++r.equal;
    } else if (r.differing++ == 0) {
      r.first_difference_tick = tick;
    }
  }
  for (const candump::LoggedFrame& f : master_bus) {
    if (f.time_ns >= until_ns) break;
    if (f.kind == candump::FrameKind::data && f.id == kAlert && f.len == 8 && (f.data[4] >> 4) == kChannelDisagreement)
      ++r.disagreement_alerts;
  }
  return r;
}

std::vector<Verdict> pair_verdicts(const PairRecords& r) {
  const bool records_ok = r.master > 0 && r.differing == 0 && r.missing == 0;
  std::string seen = fmt::format("{} master records, {} checker records: {} equal, {} differ, {} missing", r.master,
                                 r.checker, r.equal, r.differing, r.missing);
  if (r.first_difference_tick >= 0) seen += fmt::format(" (first difference at tick {})", r.first_difference_tick);
  if (r.first_missing_tick >= 0) seen += fmt::format(" (first missing at tick {})", r.first_missing_tick);
  return {
      Verdict{"pair records agree", records_ok ? VerdictResult::pass : VerdictResult::fail,
              fmt::format("the checker's record of every master tick equal to the master's (the last {} may be in "
                          "flight)",
                          kRecordsInFlight),
              seen},
      Verdict{"pair no disagreement", r.disagreement_alerts == 0 ? VerdictResult::pass : VerdictResult::fail,
              "no DerailmentAlert with reason channel disagreement from the master",
              fmt::format("{} such alerts", r.disagreement_alerts)},
  };
}

}  // namespace derail::hil
