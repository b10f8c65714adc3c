#include "derail/hil/pair_records.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "derail/can/frame_set.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/monitor/check_frames.hpp"

namespace derail::hil {
namespace {

constexpr std::uint32_t kAlert = 0x220;
constexpr int kChannelDisagreement = 7;  // DA_Reason

// The records `sender` sent, by tick, as a channel hears them (monitor::CheckFrameAssembler: E2E-checked,
// in order; a record with a bad or missing frame is not one).
std::map<std::uint32_t, monitor::ChannelCheck> records_of(const std::vector<candump::LoggedFrame>& frames,
                                                          monitor::PairRole sender, std::int64_t until_ns) {
  std::map<std::uint32_t, monitor::ChannelCheck> out;
  monitor::CheckFrameAssembler assembler(sender);
  for (const candump::LoggedFrame& f : frames) {
    if (f.time_ns >= until_ns) break;
    if (!is_record_frame(f)) continue;
    const candump::CanFrameConversion c = candump::to_can_frame(f);
    monitor::ChannelCheck record;
    if (c.ok() && assembler.accept(c.frame, record) == monitor::CheckFrameResult::complete) out[record.tick] = record;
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
  const auto a = records_of(master_bus, monitor::PairRole::master, until_ns);
  const auto b = records_of(checker_bus, monitor::PairRole::checker, until_ns);
  PairRecords r;
  r.master = a.size();
  r.checker = b.size();
  std::size_t seen = 0;
  for (const auto& [tick, record] : a) {
    ++seen;
    const auto it = b.find(tick);
    if (it == b.end()) {
      if (a.size() - seen < kRecordsInFlight) continue;
      if (r.missing++ == 0) r.first_missing_tick = tick;
    } else if (it->second == record) {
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
