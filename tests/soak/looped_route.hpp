#pragma once
// A long input for the soak test, made by looping one "lap" of recorded routes: the committed
// replay logs (straight, curves within limits, overspeed into a curve, the safe speed into it)
// played one after another, then a silence (all inputs lost). The logged frames are decoded once
// at start-up; while running, each message is re-encoded with the sender's continuous E2E counter
// (so the laps join without counter jumps), and faults are injected at fixed places of every lap:
// a CRC-corrupted copy of every 997th frame, three lost speed frames (an alive-counter skip), a
// frame with an unknown id, and 1 s of CAN error passive. Every reject is counted here, so the test
// can check the monitor's counters exactly. Nothing allocates after load_lap().
#include <cstdint>
#include <string>
#include <vector>

#include "derail/can/can_frame.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/candump/can_frame_conversion.hpp"
#include "derail/candump/log_reader.hpp"
#include "derail/monitor/can_monitor.hpp"

namespace derail::test {

struct RouteMessage {
  std::int64_t offset_ns = 0;  // from the start of the lap
  std::optional<can::MessageId> message;
  can::VehicleMotion motion;
  can::TrackGeometry geometry;
  can::TrackPreview preview;
};

struct Lap {
  std::vector<RouteMessage> messages;
  std::int64_t duration_ns = 0;  // the recorded part plus the silence at its end
  std::int64_t silence_ns = 0;
};

struct LapLoad {
  Lap lap;
  std::string error;  // "" when loaded
};

// The logs in order, each starting one 5 ms tick after the previous one ended, then silence_ns.
inline LapLoad load_lap(const std::vector<std::string>& logs, std::int64_t silence_ns) {
  LapLoad out;
  std::int64_t cursor_ns = 0;
  for (const std::string& path : logs) {
    const candump::LoadedLog log = candump::load_log(path);
    if (!log.ok() || log.frames.empty()) {
      out.error = path + ": " + (log.ok() ? std::string("no frames") : log.first_error());
      return out;
    }
    can::InputDecoder decoder;  // the recorded sequence is checked as the monitor would check it
    can::InputFrames decoded;
    const std::int64_t t0 = log.frames.front().time_ns;
    for (const candump::LoggedFrame& f : log.frames) {
      const candump::CanFrameConversion c = candump::to_can_frame(f);
      if (!c.ok()) continue;
      const can::InputDecodeResult r = decoder.decode(c.frame, decoded);
      if (!r.result.accepted()) {
        out.error = path + ": a recorded frame was rejected (id " + std::to_string(f.id) + ")";
        return out;
      }
      RouteMessage msg;
      msg.offset_ns = cursor_ns + (f.time_ns - t0);
      msg.message = r.message;
      msg.motion = decoded.motion;
      msg.geometry = decoded.geometry;
      msg.preview = decoded.preview;
      out.lap.messages.push_back(msg);
    }
    constexpr std::int64_t kTick_ns = 5'000'000;
    cursor_ns += (log.frames.back().time_ns - t0) / kTick_ns * kTick_ns + 2 * kTick_ns;
  }
  out.lap.silence_ns = silence_ns;
  out.lap.duration_ns = cursor_ns + silence_ns;
  return out;
}

// What the sender did, to compare with the monitor's counters.
struct SenderCounts {
  std::uint64_t frames_sent = 0;    // every frame handed to CanMonitor::receive
  std::uint64_t corrupted = 0;      // CRC-corrupted copies (rejected: crc)
  std::uint64_t counter_skips = 0;  // frames after three lost ones (rejected: counter_skipped)
  std::uint64_t unknown_ids = 0;    // rejected: unknown_id
  std::uint64_t laps_started = 0;
  std::uint64_t expected_rejects() const { return corrupted + counter_skips + unknown_ids; }
};

class LoopedRouteSender {
 public:
  static constexpr std::size_t kCorruptEvery = 997;      // a corrupted copy before message i % 997 == 500
  static constexpr std::uint64_t kLostSpeedFrom = 3000;  // speed frames 3000..3002 of a lap are lost
  static constexpr std::uint64_t kLostSpeedCount = 3;    // > max delta 2: the next one is a counter skip
  static constexpr std::size_t kUnknownIdAt = 2500;      // an unknown-id frame before message 2500
  static constexpr std::uint32_t kUnknownId = 0x7FF;
  static constexpr std::int64_t kDegradedFrom_ns = 30'000'000'000;  // CAN error passive 30..31 s into a lap
  static constexpr std::int64_t kDegradedFor_ns = 1'000'000'000;

  LoopedRouteSender(const Lap& lap, std::int64_t start_ns) : lap_(lap), lap_start_ns_(start_ns) {
    counts_.laps_started = 1;
  }

  // Hands every message due at or before now_ns to the monitor, stamped now_ns.
  void send_due(monitor::CanMonitor& m, std::int64_t now_ns) {
    for (;;) {
      if (next_ == lap_.messages.size()) {
        next_ = 0;
        lap_start_ns_ += lap_.duration_ns;
        speed_in_lap_ = 0;
        ++counts_.laps_started;
      }
      const RouteMessage& msg = lap_.messages[next_];
      if (lap_start_ns_ + msg.offset_ns > now_ns) return;
      send(m, msg, next_, now_ns);
      ++next_;
    }
  }

  bool can_degraded(std::int64_t now_ns) const {
    const std::int64_t in_lap = now_ns - lap_start_ns_;
    return in_lap >= kDegradedFrom_ns && in_lap < kDegradedFrom_ns + kDegradedFor_ns;
  }
  const SenderCounts& counts() const { return counts_; }

 private:
  void deliver(monitor::CanMonitor& m, const can::CanFrame& f, std::int64_t now_ns) {
    m.receive(f, now_ns);
    ++counts_.frames_sent;
  }

  void send(monitor::CanMonitor& m, const RouteMessage& msg, std::size_t index, std::int64_t now_ns) {
    if (index == kUnknownIdAt) {
      can::CanFrame unknown;
      unknown.id = kUnknownId;
      unknown.dlc = 8;
      deliver(m, unknown, now_ns);
      ++counts_.unknown_ids;
    }
    can::CanFrame f;
    switch (msg.message.value_or(can::MessageId::derailment_status)) {
      case can::MessageId::vehicle_motion: {
        can::VehicleMotion v = msg.motion;
        v.counter = vm_.next();
        const std::uint64_t i = speed_in_lap_++;
        if (i >= kLostSpeedFrom && i < kLostSpeedFrom + kLostSpeedCount) return;  // lost on the bus
        if (i == kLostSpeedFrom + kLostSpeedCount) ++counts_.counter_skips;
        f = can::encode(v).frame;
        break;
      }
      case can::MessageId::track_geometry: {
        can::TrackGeometry g = msg.geometry;
        g.counter = tg_.next();
        f = can::encode(g).frame;
        break;
      }
      case can::MessageId::track_preview: {
        can::TrackPreview p = msg.preview;
        p.counter = tp_.next();
        f = can::encode(p).frame;
        break;
      }
      default: return;
    }
    if (index % kCorruptEvery == 500) {
      can::CanFrame bad = f;
      bad.data[2] ^= 0x01;  // one bit: CRC-8 detects every single-bit error
      deliver(m, bad, now_ns);
      ++counts_.corrupted;
    }
    deliver(m, f, now_ns);
  }

  const Lap& lap_;
  std::int64_t lap_start_ns_;
  std::size_t next_ = 0;
  std::uint64_t speed_in_lap_ = 0;
  can::E2eCounter vm_, tg_, tp_;
  SenderCounts counts_;
};

}  // namespace derail::test
