// The CAN codec's encode/decode path and the InputDecoder allocate no heap memory, for accepted
// frames and for every kind of rejected frame: malloc and friends are replaced in this binary
// and counted inside the guard (support/alloc_guard.hpp). Results are collected in fixed arrays
// and asserted after the guard, so gtest's own allocations stay outside it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/can/signal_codec.hpp"
#include "support/alloc_guard.hpp"

namespace derail::can {
namespace {

using ReasonCounts = std::array<std::uint64_t, kRejectReasonCount>;

void count(ReasonCounts& seen, RejectReason r) { ++seen[static_cast<std::size_t>(r)]; }

// One message type through encode and decode: accepted, repeated, skipped, CRC, DLC and id.
template <class Msg>
void exercise(Msg msg, ReasonCounts& seen, std::size_t& string_chars) {
  E2eReceiver rx;
  Msg out{};
  msg.counter = 3;
  const EncodeResult enc = encode(msg);
  count(seen, decode(enc.frame, rx, out).reason);  // accepted
  count(seen, decode(enc.frame, rx, out).reason);  // counter_repeated
  msg.counter = 4;
  count(seen, decode(encode(msg).frame, rx, out).reason);  // accepted, in sequence
  msg.counter = 12;
  count(seen, decode(encode(msg).frame, rx, out).reason);  // counter_skipped
  CanFrame bad = encode(msg).frame;
  bad.data[0] = static_cast<std::uint8_t>(bad.data[0] ^ 0x01);
  count(seen, decode(bad, rx, out).reason);  // crc_mismatch
  bad = enc.frame;
  bad.dlc = 7;
  count(seen, decode(bad, rx, out).reason);  // wrong_dlc
  bad = enc.frame;
  bad.id = 0x7FF;
  const DecodeResult unknown = decode(bad, rx, out);  // unknown_id
  count(seen, unknown.reason);
  string_chars += to_string(unknown.reason).size() + to_string(enc.status).size();
}

VehicleMotion motion() { return {.speed_kmh = 287.5, .accel_mps2 = -0.4, .valid = true, .counter = 0}; }
TrackGeometry geometry() { return {.curvature_per_m = 1.0 / 6000.0, .cant_mm = 120.0, .valid = true, .counter = 0}; }
TrackPreview preview() {
  return {.distance_m = 850.0, .curvature_per_m = -1.0 / 1500.0, .cant_mm = 80.0, .counter = 0};
}

// Every message of the frame set, valid and rejected, typed and through the table codec.
void exercise_codec(ReasonCounts& seen, std::array<std::uint8_t, 3>& encode_status, std::size_t& string_chars) {
  exercise(motion(), seen, string_chars);
  exercise(geometry(), seen, string_chars);
  exercise(preview(), seen, string_chars);
  exercise(DerailmentStatus{.level = monitor::AlertLevel::warning,
                            .dq_max = 0.71,
                            .wheel = 2,
                            .flags = 0x15,
                            .dq_limit = 0.8,
                            .counter = 0},
           seen, string_chars);
  exercise(DerailmentWheelsA{.dq = {0.1, -0.2, 0.3, -0.4}, .counter = 0}, seen, string_chars);
  exercise(DerailmentWheelsB{.dq = {0.5, -0.6, 0.7, -0.8}, .counter = 0}, seen, string_chars);
  exercise(AxleForces{.sum_y_kN = {10.5, -20.5, 30.5, -40.5}, .counter = 0}, seen, string_chars);
  exercise(DerailmentAlert{.level = monitor::AlertLevel::critical,
                           .dq = 0.95,
                           .wheel = 5,
                           .reason = monitor::AlertReason::wheel_lift,
                           .time_to_limit_s = 1.5,
                           .safe_speed_kmh = 160.0,
                           .counter = 0},
           seen, string_chars);
  exercise(DerailmentAlert{.level = monitor::AlertLevel::caution,
                           .dq = 0.5,
                           .wheel = kNoWheel,
                           .reason = monitor::AlertReason::dq_predicted_ahead,
                           .time_to_limit_s = std::nullopt,
                           .safe_speed_kmh = 0.0,
                           .counter = 0},
           seen, string_chars);
  exercise(MonitorHealth{.overruns = 70000, .cycle_max_us = 812, .rejected_frames = 3, .counter = 0}, seen,
           string_chars);
  exercise(DerailmentCriteriaA{.exceeded = 0x02,
                               .wheel_dq_2m = 0.5,
                               .wheel_dq_sustained = 0.4,
                               .wheel_lv_5ft = 0.3,
                               .truck_side_lv_5ft = 0.2,
                               .counter = 0},
           seen, string_chars);
  exercise(DerailmentCriteriaB{.track_shift_kN = 44.0,
                               .axle_lateral_ratio = 0.44,
                               .wheel_unloading_5ft = 0.3,
                               .weinstock_sum = 1.0,
                               .unloading_max = 0.3,
                               .counter = 0},
           seen, string_chars);
  exercise(DerailmentLimits{.caution_dq = 0.65,
                            .warning_dq = 0.8,
                            .critical_dq = 1.2,
                            .wheel_nadal = 0.95,
                            .weinstock_limit = 1.45,
                            .track_shift_kN = 43.4,
                            .counter = 0},
           seen, string_chars);

  // Encode never fails, and clamping / NaN take their own paths.
  const EncodeResult clamped = encode(VehicleMotion{.speed_kmh = 1e9, .accel_mps2 = 0, .valid = true, .counter = 0});
  ++encode_status[static_cast<std::size_t>(clamped.status)];
  const EncodeResult nan = encode(TrackGeometry{
      .curvature_per_m = std::numeric_limits<double>::quiet_NaN(), .cant_mm = 0, .valid = true, .counter = 0});
  ++encode_status[static_cast<std::size_t>(nan.status)];
  ++encode_status[static_cast<std::size_t>(encode(motion()).status)];

  // Table codec: every message with a valid CRC but a signal raw value outside its range.
  for (const MessageDescriptor& m : kFrameSet) {
    PhysicalValues values{};
    std::uint8_t counter = 0;
    const EncodeResult enc = encode_frame(m, values, 1);
    count(seen, decode_frame(m, enc.frame, values, counter));
    for (const SignalDescriptor& s : m.signals) {
      if (s.role != SignalRole::data || s.raw_max() >= s.field_max()) continue;
      CanFrame frame = enc.frame;
      store_payload(pack_bits(load_payload(frame), s.start_bit, s.length, s.field_max()), frame);
      frame.data[0] = e2e_crc(frame, m.e2e_data_id);
      count(seen, decode_frame(m, frame, values, counter));  // signal_out_of_range
    }
  }
}

// The monitor's receive path: the three inputs, rejects and unknown ids.
void exercise_input_decoder(ReasonCounts& seen, std::uint64_t& total_rejects) {
  InputDecoder decoder;
  InputFrames state;
  E2eCounter vm_counter;
  E2eCounter tg_counter;
  E2eCounter tp_counter;
  for (int k = 0; k < 40; ++k) {
    VehicleMotion vm = motion();
    vm.counter = vm_counter.next();
    TrackGeometry tg = geometry();
    tg.counter = tg_counter.next();
    TrackPreview tp = preview();
    tp.counter = tp_counter.next();
    const CanFrame vm_frame = encode(vm).frame;
    count(seen, decoder.decode(vm_frame, state).result.reason);
    count(seen, decoder.decode(encode(tg).frame, state).result.reason);
    count(seen, decoder.decode(encode(tp).frame, state).result.reason);
    count(seen, decoder.decode(vm_frame, state).result.reason);  // repeated
    CanFrame bad = vm_frame;
    bad.data[3] = static_cast<std::uint8_t>(bad.data[3] ^ 0x80);
    count(seen, decoder.decode(bad, state).result.reason);  // crc
    bad = vm_frame;
    bad.id = 0x555;
    count(seen, decoder.decode(bad, state).result.reason);  // unknown id
    if (k % 10 == 9) {                                      // a gap: skipped counters
      for (int skip = 0; skip < 5; ++skip) vm_counter.next();
    }
  }
  total_rejects =
      decoder.total_reject_count() + decoder.unknown_id_count() + decoder.motion_receiver().lost_frame_count();
}

TEST(CodecNoHeap, GuardCatchesAnAllocation) {
  derail::test::AllocGuard guard;
  auto v = std::make_unique<std::vector<int>>(100);
  EXPECT_GE(guard.allocations(), 2u);
}

TEST(CodecNoHeap, EncodeDecodeOfEveryMessageAllocatesNothing) {
  ReasonCounts seen{};
  std::array<std::uint8_t, 3> encode_status{};
  std::size_t string_chars = 0;
  std::size_t allocations = 0;
  {
    derail::test::AllocGuard guard;
    exercise_codec(seen, encode_status, string_chars);
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  // Every reject reason was reached, so every path was measured.
  for (std::size_t r = 0; r < kRejectReasonCount; ++r) {
    EXPECT_GT(seen[r], 0u) << to_string(static_cast<RejectReason>(r));
  }
  EXPECT_EQ(seen[static_cast<std::size_t>(RejectReason::unknown_id)], 13u);  // one per message exercised
  EXPECT_EQ(encode_status[static_cast<std::size_t>(EncodeStatus::ok)], 1u);
  EXPECT_EQ(encode_status[static_cast<std::size_t>(EncodeStatus::clamped)], 1u);
  EXPECT_EQ(encode_status[static_cast<std::size_t>(EncodeStatus::not_finite)], 1u);
  EXPECT_GT(string_chars, 0u);
}

TEST(CodecNoHeap, InputDecoderAllocatesNothing) {
  ReasonCounts seen{};
  std::uint64_t total_rejects = 0;
  std::size_t allocations = 0;
  {
    derail::test::AllocGuard guard;
    exercise_input_decoder(seen, total_rejects);
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  // Three gaps (after frames 10, 20, 30) each make the next VehicleMotion a counter_skipped.
  EXPECT_EQ(seen[static_cast<std::size_t>(RejectReason::none)], 40u * 3u - 3u);
  EXPECT_EQ(seen[static_cast<std::size_t>(RejectReason::counter_skipped)], 3u);
  EXPECT_GT(seen[static_cast<std::size_t>(RejectReason::counter_repeated)], 0u);
  EXPECT_GT(seen[static_cast<std::size_t>(RejectReason::crc_mismatch)], 0u);
  EXPECT_GT(seen[static_cast<std::size_t>(RejectReason::unknown_id)], 0u);
  EXPECT_GT(total_rejects, 0u);
}

}  // namespace
}  // namespace derail::can
