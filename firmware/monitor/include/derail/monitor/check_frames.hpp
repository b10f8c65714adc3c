#pragma once
// A paired channel's record (ChannelCheck) on CAN: three frames a tick (ChannelCheckTick, ChannelCheckInputs,
// ChannelCheckResult, in that order), each with the tick number mod 16 as its E2E counter, at the ids of the
// sender's role (master 0x240..0x242, checker 0x244..0x246; io/derail.dbc, docs/safety.md "On the bus").
// The receiving channel puts them back together with CheckFrameAssembler. Freestanding: no heap, no exceptions.
#include <array>
#include <cstdint>

#include "derail/can/can_frame.hpp"
#include "derail/monitor/channel_check.hpp"
#include "derail/monitor/pair_role.hpp"

namespace derail::monitor {

// The largest input count a record frame carries (10 bits); a record with more is not sent.
inline constexpr std::uint16_t kMaxCheckInputCount = 1023;

struct CheckFrames {
  bool ok = false;                        // false: a count above kMaxCheckInputCount, nothing to send
  std::array<can::CanFrame, 3> frames{};  // in sending order, valid when ok
};

// The three frames of `record` as channel `role` sends them.
CheckFrames make_check_frames(PairRole role, const ChannelCheck& record);

enum class CheckFrameResult : std::uint8_t {
  not_a_check_frame,  // another id: the own role's record frames, or any other message
  pending,            // taken: a record is being assembled
  complete,           // the record's third frame: `out` holds the record
  refused,            // not taken: the frame, or the record it belongs to, is dropped (counted)
};

// Why records were dropped. A dropped record is counted once in `records_refused` and once by its cause (a bad
// frame in `bad_frames` however often); the further frames of a record already dropped are refused without a count
// (told by their counter, until the next record completes).
struct CheckFrameCounters {
  std::uint64_t records = 0;           // complete records
  std::uint64_t records_refused = 0;   // records dropped, for any of the causes below
  std::uint64_t bad_frames = 0;        // frames that failed the codec: DLC, E2E CRC, a signal out of range
  std::uint64_t out_of_order = 0;      // a frame that does not continue the record being assembled
  std::uint64_t counter_mismatch = 0;  // a counter not the record's (its tick mod 16)
  std::uint64_t overtaken = 0;         // an incomplete record overtaken by the next record's first frame
};

// Assembles the records of the channel of role `sender` (the other channel's) from the frames received. A record
// is complete when its three frames came in order, with one counter equal to its tick mod 16, each with a valid
// E2E protection; a dropped record does not disturb the next. The sequence of records (a repeated or skipped
// tick) is the cross-check's to judge, by the tick numbers.
class CheckFrameAssembler {
 public:
  explicit CheckFrameAssembler(PairRole sender) : sender_(sender) {}

  // `out` is written only on complete.
  CheckFrameResult accept(const can::CanFrame& frame, ChannelCheck& out);

  PairRole sender() const { return sender_; }
  const CheckFrameCounters& counters() const { return counters_; }

 private:
  // Decodes frame `index` of a record into partial_; its counter, or -1 when the codec rejects it.
  int decode(std::size_t index, const can::CanFrame& frame);
  CheckFrameResult continue_record(std::size_t index, int counter, ChannelCheck& out);
  // Drops the record of `counter` (-1: unknown); drop() also counts it under `cause`.
  void drop_record(int counter);
  CheckFrameResult drop(std::uint64_t& cause, int counter);
  bool already_dropped(int counter) const { return counter >= 0 && ((dropped_ >> counter) & 1U) != 0; }

  PairRole sender_;
  CheckFrameCounters counters_;
  ChannelCheck partial_{};
  std::size_t next_ = 0;       // the index of the frame expected next; 0: no record open
  int counter_ = 0;            // the open record's counter
  std::uint16_t dropped_ = 0;  // counters of the records dropped since the last complete one (all: one unknown)
};

}  // namespace derail::monitor
