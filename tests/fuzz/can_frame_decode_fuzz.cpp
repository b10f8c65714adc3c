// libFuzzer target: CAN frame decoding.
//
// The input is a configuration byte followed by records of 12 bytes, each one frame:
//   [control] [id lo] [id hi] [dlc] [data 0..7]
//   control bits 0..4  id: n < kMessageCount (20) = the id of kFrameSet[n], the others = the raw
//                      11-bit id from the next two bytes (any id, mostly unknown ones)
//   control bit 5      replace data[0] with the correct E2E CRC for the chosen message, so
//                      the range and counter checks are reached
//   control bit 6      take the DLC from the dlc byte (0..15) instead of 8
//   control bit 7      reset_sequence() on every receiver before this frame
// Configuration byte: bits 0..3 max_delta_counter of every receiver (clamped to 1..15 by
// E2eReceiver itself, so 0 is exercised too).
//
// Every frame goes through fourteen typed decoders (each with its own E2eReceiver; a paired channel's record frame
// decodes either channel's id, so its model takes the descriptor of the frame's id) and through an InputDecoder.
// Checked, besides no crash and no UB (ASan/UBSan):
//  - the reason matches an independent model: id, DLC, CRC-8H2F (own bitwise implementation),
//    every signal's raw range, the wheel codes and the MH_Fault codes, then the alive-counter policy of
//    e2e_receiver.hpp, with the receiver's reference and counts tracked independently;
//  - a rejected frame leaves the output untouched and moves only its reject count (and the
//    reference for counter_skipped);
//  - an accepted frame re-encodes without clamping to the same id, DLC and signal bits, and to
//    the same bytes exactly when the frame's unused bits are zero; the re-encoded frame decodes
//    to the same message;
//  - the InputDecoder gives the same result and state as the standalone decoders, and takes a paired channel's
//    record frame as not an input (no reject).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/input_decoder.hpp"
#include "derail/can/message_codec.hpp"

namespace {

using namespace derail::can;

[[noreturn]] void fail(const char* what, const CanFrame& f) {
  std::fprintf(stderr, "INVARIANT VIOLATED: %s\n  frame id=0x%X dlc=%u data=", what, static_cast<unsigned>(f.id),
               static_cast<unsigned>(f.dlc));
  for (const std::uint8_t b : f.data) std::fprintf(stderr, "%02X", static_cast<unsigned>(b));
  std::fprintf(stderr, "\n");
  std::abort();
}

#define FUZZ_CHECK(cond, frame)      \
  do {                               \
    if (!(cond)) fail(#cond, frame); \
  } while (0)

// Bitwise CRC-8H2F, independent of crc8_h2f.hpp's table/loop.
std::uint8_t reference_crc(const CanFrame& f, std::uint8_t data_id) {
  std::uint8_t reg = 0xFF;
  auto feed = [&reg](std::uint8_t byte) {
    reg ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      reg = (reg & 0x80U) != 0 ? static_cast<std::uint8_t>((reg << 1) ^ 0x2FU) : static_cast<std::uint8_t>(reg << 1);
    }
  };
  for (std::size_t i = 1; i < 8; ++i) feed(f.data[i]);
  feed(data_id);
  return static_cast<std::uint8_t>(reg ^ 0xFFU);
}

std::uint64_t payload_of(const CanFrame& f) {
  std::uint64_t p = 0;
  for (std::size_t i = 0; i < 8; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p;
}

std::uint64_t field_mask(const SignalDescriptor& s) { return ((std::uint64_t{1} << s.length) - 1) << s.start_bit; }

std::int64_t raw_of(std::uint64_t payload, const SignalDescriptor& s) {
  const std::uint64_t u = (payload >> s.start_bit) & ((std::uint64_t{1} << s.length) - 1);
  if (s.is_signed && ((u >> (s.length - 1)) & 1U) != 0) {
    return static_cast<std::int64_t>(u) - (std::int64_t{1} << s.length);
  }
  return static_cast<std::int64_t>(u);
}

// The stateless part of the decision, modelled from the descriptor table alone.
RejectReason expected_stateless(const MessageDescriptor& m, const CanFrame& f, bool has_wheel, bool has_fault) {
  if (f.id != m.id) return RejectReason::unknown_id;
  if (f.dlc != m.dlc) return RejectReason::wrong_dlc;
  if (f.data[0] != reference_crc(f, m.e2e_data_id)) return RejectReason::crc_mismatch;
  const std::uint64_t p = payload_of(f);
  for (const SignalDescriptor& s : m.signals) {
    const std::int64_t raw = raw_of(p, s);
    if (raw < s.raw_min() || raw > s.raw_max()) return RejectReason::signal_out_of_range;
  }
  if (has_wheel) {
    // DS_Wheel and DA_Wheel both sit at 32|4: 0..7 or 15.
    const std::int64_t wheel = static_cast<std::int64_t>((p >> 32) & 0xFU);
    if (wheel >= kWheelCount && wheel != kNoWheel) return RejectReason::signal_out_of_range;
  }
  if (has_fault) {
    // MH_Fault sits at 12|4: 0 none ... 4 tick deadline missed.
    const std::int64_t fault = static_cast<std::int64_t>((p >> 12) & 0xFU);
    if (fault > 4) return RejectReason::signal_out_of_range;
  }
  return RejectReason::none;
}

// Independent model of one E2eReceiver's sequence state and counts.
struct ReceiverModel {
  std::uint8_t max_delta = 1;
  bool has_reference = false;
  std::uint8_t last = 0;
  std::uint64_t accepted = 0;
  std::uint64_t lost = 0;
  std::uint64_t rejects[kRejectReasonCount] = {};
};

template <class Msg>
struct Slot {
  Msg out{};
  E2eReceiver rx;
  ReceiverModel model;
  const MessageDescriptor* desc = nullptr;
  bool has_wheel = false;
  bool has_fault = false;
  const MessageDescriptor* checker_desc = nullptr;  // a paired channel's message: the checker's id
};

// The descriptor a slot's decoder checks a frame with.
template <class Msg>
const MessageDescriptor& desc_for(const Slot<Msg>& slot, const CanFrame& f) {
  return slot.checker_desc != nullptr && f.id == slot.checker_desc->id ? *slot.checker_desc : *slot.desc;
}

bool same_counts(const E2eReceiver& rx, const ReceiverModel& m) {
  if (rx.has_reference() != m.has_reference || rx.accepted_count() != m.accepted || rx.lost_frame_count() != m.lost)
    return false;
  if (m.has_reference && rx.last_counter() != m.last) return false;
  std::uint64_t total = 0;
  for (std::size_t r = 0; r < kRejectReasonCount; ++r) {
    if (rx.reject_count(static_cast<RejectReason>(r)) != m.rejects[r]) return false;
    total += m.rejects[r];
  }
  return rx.total_reject_count() == total;
}

template <class Msg>
DecodeResult feed(Slot<Msg>& slot, const CanFrame& f) {
  const Msg before = slot.out;
  const DecodeResult r = decode(f, slot.rx, slot.out);
  std::ignore = to_string(r.reason);

  // Expected outcome.
  const MessageDescriptor& d = desc_for(slot, f);
  RejectReason expected = expected_stateless(d, f, slot.has_wheel, slot.has_fault);
  const auto counter = static_cast<std::uint8_t>(f.data[1] & 0x0FU);
  std::uint8_t lost = 0;
  if (expected == RejectReason::none && slot.model.has_reference) {
    const auto delta = static_cast<std::uint8_t>((counter + 16U - slot.model.last) % 16U);
    if (delta == 0) {
      expected = RejectReason::counter_repeated;
    } else if (delta > slot.model.max_delta) {
      expected = RejectReason::counter_skipped;
    } else {
      lost = static_cast<std::uint8_t>(delta - 1);
    }
  }
  FUZZ_CHECK(r.reason == expected, f);
  FUZZ_CHECK(r.accepted() == (expected == RejectReason::none), f);

  if (!r.accepted()) {
    FUZZ_CHECK(slot.out == before, f);  // a reject never writes the message
    FUZZ_CHECK(r.lost_frames == 0, f);
    ++slot.model.rejects[static_cast<std::size_t>(r.reason)];
    if (r.reason == RejectReason::counter_skipped) slot.model.last = counter;
    FUZZ_CHECK(same_counts(slot.rx, slot.model), f);
    return r;
  }

  FUZZ_CHECK(r.lost_frames == lost, f);
  FUZZ_CHECK(slot.out.counter == counter, f);
  if constexpr (requires { slot.out.sender; }) {
    FUZZ_CHECK(slot.out.sender ==
                   (&d == slot.checker_desc ? derail::monitor::PairRole::checker : derail::monitor::PairRole::master),
               f);
  }
  slot.model.has_reference = true;
  slot.model.last = counter;
  ++slot.model.accepted;
  slot.model.lost += lost;
  FUZZ_CHECK(same_counts(slot.rx, slot.model), f);

  // Re-encode: every decoded value lies in range, so nothing may be clamped, and every signal
  // bit comes back. Bits no signal covers are zero in an encoded frame: when they were zero in
  // the input too, the frame (CRC included) must come back byte for byte.
  const EncodeResult e = encode(slot.out);
  FUZZ_CHECK(e.status == EncodeStatus::ok && e.clamped_signals == 0, f);
  FUZZ_CHECK(e.frame.id == f.id && e.frame.dlc == f.dlc, f);
  std::uint64_t used = 0;
  for (const SignalDescriptor& s : d.signals) {
    if (s.role != SignalRole::e2e_crc) used |= field_mask(s);
  }
  const std::uint64_t in = payload_of(f);
  const std::uint64_t re = payload_of(e.frame);
  FUZZ_CHECK((in & used) == (re & used), f);
  FUZZ_CHECK((re & ~used & ~std::uint64_t{0xFF}) == 0, f);
  if ((in & ~used & ~std::uint64_t{0xFF}) == 0) FUZZ_CHECK(e.frame == f, f);
  FUZZ_CHECK(e.frame.data[0] == reference_crc(e.frame, d.e2e_data_id), f);

  // The re-encoded frame decodes (fresh receiver) to the same message.
  E2eReceiver fresh;
  Msg again{};
  const DecodeResult r2 = decode(e.frame, fresh, again);
  FUZZ_CHECK(r2.accepted() && r2.lost_frames == 0, e.frame);
  FUZZ_CHECK(again == slot.out, e.frame);
  return r;
}

const MessageDescriptor& desc(MessageId id) { return message(id); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto max_delta = static_cast<std::uint8_t>(data[0] & 0x0FU);
  ++data;
  --size;

  Slot<VehicleMotion> vm{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::vehicle_motion)};
  Slot<TrackGeometry> tg{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::track_geometry)};
  Slot<TrackPreview> tp{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::track_preview)};
  Slot<TrackQuality> tq{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::track_quality)};
  Slot<TrackQualityInForce> qf{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::track_quality_in_force)};
  Slot<DerailmentStatus> ds{
      .rx = E2eReceiver(max_delta), .desc = &desc(MessageId::derailment_status), .has_wheel = true};
  Slot<DerailmentWheelsA> wa{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::derailment_wheels_a)};
  Slot<DerailmentWheelsB> wb{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::derailment_wheels_b)};
  Slot<AxleForces> af{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::axle_forces)};
  Slot<DerailmentAlert> da{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::derailment_alert), .has_wheel = true};
  Slot<MonitorHealth> mh{.rx = E2eReceiver(max_delta), .desc = &desc(MessageId::monitor_health), .has_fault = true};
  Slot<ChannelCheckTick> kt{.rx = E2eReceiver(max_delta),
                            .desc = &desc(MessageId::channel_check_tick_a),
                            .checker_desc = &desc(MessageId::channel_check_tick_b)};
  Slot<ChannelCheckInputs> ki{.rx = E2eReceiver(max_delta),
                              .desc = &desc(MessageId::channel_check_inputs_a),
                              .checker_desc = &desc(MessageId::channel_check_inputs_b)};
  Slot<ChannelCheckResult> kr{.rx = E2eReceiver(max_delta),
                              .desc = &desc(MessageId::channel_check_result_a),
                              .checker_desc = &desc(MessageId::channel_check_result_b)};
  const std::uint8_t effective_delta = vm.rx.max_delta_counter();
  FUZZ_CHECK(effective_delta >= 1 && effective_delta <= 15, CanFrame{});
  FUZZ_CHECK(effective_delta == (max_delta == 0 ? 1 : max_delta), CanFrame{});
  for (auto* m : {&vm.model, &tg.model, &tp.model, &tq.model, &qf.model, &ds.model, &wa.model, &wb.model, &af.model,
                  &da.model, &mh.model, &kt.model, &ki.model, &kr.model}) {
    m->max_delta = effective_delta;
  }

  InputDecoder input(max_delta);
  InputFrames state{};
  std::uint64_t unknown = 0;
  std::uint64_t check_frames = 0;

  constexpr std::size_t kRecord = 12;
  for (std::size_t off = 0; off + kRecord <= size; off += kRecord) {
    const std::uint8_t* rec = data + off;
    const std::uint8_t control = rec[0];
    CanFrame f{};
    const unsigned pick = control & 0x1FU;
    const MessageDescriptor* target = nullptr;
    if (pick < kMessageCount) {
      target = &kFrameSet[pick];
      f.id = target->id;
    } else {
      f.id = (std::uint32_t{rec[1]} | (std::uint32_t{rec[2]} << 8)) & 0x7FFU;
      target = find_message(f.id);
    }
    f.dlc = (control & 0x40U) != 0 ? static_cast<std::uint8_t>(rec[3] & 0x0FU) : std::uint8_t{8};
    for (std::size_t i = 0; i < 8; ++i) f.data[i] = rec[4 + i];
    if ((control & 0x20U) != 0 && target != nullptr) {
      f.data[0] = e2e_crc(f, target->e2e_data_id);
      FUZZ_CHECK(f.data[0] == reference_crc(f, target->e2e_data_id) || f.dlc != 8, f);
    }
    if ((control & 0x80U) != 0) {
      vm.rx.reset_sequence();
      tg.rx.reset_sequence();
      tp.rx.reset_sequence();
      tq.rx.reset_sequence();
      qf.rx.reset_sequence();
      ds.rx.reset_sequence();
      wa.rx.reset_sequence();
      wb.rx.reset_sequence();
      af.rx.reset_sequence();
      da.rx.reset_sequence();
      mh.rx.reset_sequence();
      kt.rx.reset_sequence();
      ki.rx.reset_sequence();
      kr.rx.reset_sequence();
      for (auto* m : {&vm.model, &tg.model, &tp.model, &tq.model, &qf.model, &ds.model, &wa.model, &wb.model, &af.model,
                      &da.model, &mh.model, &kt.model, &ki.model, &kr.model}) {
        m->has_reference = false;
      }
      // The InputDecoder has no reset of its own: a new one with the same tolerance has no
      // reference either (its counts restart, hence `unknown` too).
      input = InputDecoder(max_delta);
      unknown = 0;
      check_frames = 0;
    }

    const DecodeResult rvm = feed(vm, f);
    const DecodeResult rtg = feed(tg, f);
    const DecodeResult rtp = feed(tp, f);
    const DecodeResult rtq = feed(tq, f);
    feed(qf, f);
    feed(ds, f);
    feed(wa, f);
    feed(wb, f);
    feed(af, f);
    feed(da, f);
    feed(mh, f);
    feed(kt, f);
    feed(ki, f);
    feed(kr, f);

    // InputDecoder: routes by id; same decision as the standalone decoder of that input (whose
    // receiver saw the same frames of that id: other ids are unknown_id there, which does not
    // move the reference), and only that member may change.
    const InputFrames before = state;
    const InputDecodeResult ri = input.decode(f, state);
    switch (f.id) {
      case static_cast<std::uint32_t>(MessageId::vehicle_motion):
        FUZZ_CHECK(ri.message == MessageId::vehicle_motion, f);
        FUZZ_CHECK(ri.result.reason == rvm.reason && ri.result.lost_frames == rvm.lost_frames, f);
        FUZZ_CHECK(
            state.geometry == before.geometry && state.preview == before.preview && state.quality == before.quality, f);
        if (!ri.result.accepted()) FUZZ_CHECK(state.motion == before.motion, f);
        break;
      case static_cast<std::uint32_t>(MessageId::track_geometry):
        FUZZ_CHECK(ri.message == MessageId::track_geometry, f);
        FUZZ_CHECK(ri.result.reason == rtg.reason && ri.result.lost_frames == rtg.lost_frames, f);
        FUZZ_CHECK(state.motion == before.motion && state.preview == before.preview && state.quality == before.quality,
                   f);
        if (!ri.result.accepted()) FUZZ_CHECK(state.geometry == before.geometry, f);
        break;
      case static_cast<std::uint32_t>(MessageId::track_preview):
        FUZZ_CHECK(ri.message == MessageId::track_preview, f);
        FUZZ_CHECK(ri.result.reason == rtp.reason && ri.result.lost_frames == rtp.lost_frames, f);
        FUZZ_CHECK(
            state.motion == before.motion && state.geometry == before.geometry && state.quality == before.quality, f);
        if (!ri.result.accepted()) FUZZ_CHECK(state.preview == before.preview, f);
        break;
      case static_cast<std::uint32_t>(MessageId::track_quality):
        FUZZ_CHECK(ri.message == MessageId::track_quality, f);
        FUZZ_CHECK(ri.result.reason == rtq.reason && ri.result.lost_frames == rtq.lost_frames, f);
        FUZZ_CHECK(
            state.motion == before.motion && state.geometry == before.geometry && state.preview == before.preview, f);
        if (!ri.result.accepted()) FUZZ_CHECK(state.quality == before.quality, f);
        break;
      default:
        if (is_channel_check_message(f.id)) {  // not an input, whatever its content
          ++check_frames;
          FUZZ_CHECK(ri.not_an_input && !ri.message && ri.result.accepted(), f);
          FUZZ_CHECK(state.motion == before.motion && state.geometry == before.geometry &&
                         state.preview == before.preview && state.quality == before.quality,
                     f);
          break;
        }
        FUZZ_CHECK(!ri.not_an_input, f);
        ++unknown;
        FUZZ_CHECK(!ri.message && ri.result.reason == RejectReason::unknown_id, f);
        FUZZ_CHECK(state.motion == before.motion && state.geometry == before.geometry &&
                       state.preview == before.preview && state.quality == before.quality,
                   f);
        break;
    }
    // Same decisions on the same frames: the InputDecoder's state is the standalone outputs.
    FUZZ_CHECK(state.motion == vm.out && state.geometry == tg.out && state.preview == tp.out && state.quality == tq.out,
               f);
    FUZZ_CHECK(input.unknown_id_count() == unknown, f);
    FUZZ_CHECK(input.channel_check_frame_count() == check_frames, f);
    FUZZ_CHECK(input.total_reject_count() == input.motion_receiver().total_reject_count() +
                                                 input.geometry_receiver().total_reject_count() +
                                                 input.preview_receiver().total_reject_count() +
                                                 input.quality_receiver().total_reject_count() + unknown,
               f);
  }
  return 0;
}
