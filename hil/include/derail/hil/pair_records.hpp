#pragma once
// A two-channel pair as the bus shows it (docs/safety.md): the master's (0x240..0x242) and the
// checker's (0x244..0x246) record frames of each tick, compared payload for payload (bytes 1..7:
// the records' fields and the alive counter; byte 0 is each sender's own CRC), and the verdicts a
// paired HIL run adds to its scenario's: every checker record equal to the master's of its tick, one
// for every master tick but the last few in flight, and no channel disagreement on the master's
// outputs. The scenario's own expectations and its golden output see the outputs without records.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "derail/candump/logged_frame.hpp"
#include "derail/hil/expectations.hpp"

namespace derail::hil {

// A record frame of either channel.
bool is_record_frame(const candump::LoggedFrame& f);
std::vector<candump::LoggedFrame> without_records(const std::vector<candump::LoggedFrame>& frames);

struct PairRecords {
  std::size_t master = 0;     // the master's complete records
  std::size_t checker = 0;    // the checker's
  std::size_t equal = 0;      // master ticks whose checker record is the same
  std::size_t differing = 0;  // ... is another
  std::size_t missing = 0;    // master ticks without a checker record (the last kInFlight excepted)
  std::int64_t first_difference_tick = -1;
  std::int64_t first_missing_tick = -1;
  std::size_t disagreement_alerts = 0;  // the master's DerailmentAlert frames with reason "channel disagreement"
};

// The master's ticks at the end whose checker record may still be on its way when the run ends.
inline constexpr std::size_t kRecordsInFlight = 3;

// `master_bus`: what the master sent (outputs and records); `checker_bus`: the checker's records
// (both may be one log). Frames at or after until_ns (a run's stop) are not looked at.
PairRecords compare_pair_records(const std::vector<candump::LoggedFrame>& master_bus,
                                 const std::vector<candump::LoggedFrame>& checker_bus, std::int64_t until_ns);

std::vector<Verdict> pair_verdicts(const PairRecords& records);

}  // namespace derail::hil
