// Round trips of every message: at the limits of every signal, at random values on the signal
// grid (deterministic seed), and clamping of out-of-range values on encode.
#include "derail/can/message_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/signal_codec.hpp"

namespace derail::can {
namespace {

template <class Msg>
Msg round_trip(const Msg& in) {
  const EncodeResult enc = encode(in);
  EXPECT_EQ(enc.status, EncodeStatus::ok);
  E2eReceiver receiver;
  Msg out{};
  const DecodeResult dec = decode(enc.frame, receiver, out);
  EXPECT_TRUE(dec.accepted()) << to_string(dec.reason);
  return out;
}

// Every signal of every message at raw min, raw max, 0 and random raw values, through the
// generic table codec: raw values must survive exactly.
TEST(FrameCodec, EverySignalOfEveryMessageRoundTripsAtLimitsAndRandomValues) {
  std::mt19937_64 rng(4);
  for (const MessageDescriptor& m : kFrameSet) {
    for (int trial = 0; trial < 500; ++trial) {
      PhysicalValues values{};
      std::array<std::int64_t, kMaxSignalsPerMessage> raws{};
      for (std::size_t i = 0; i < m.signals.size(); ++i) {
        const SignalDescriptor& s = m.signals[i];
        const std::int64_t lo = s.raw_min();
        const std::int64_t hi = s.raw_max();
        std::int64_t raw = 0;
        switch (trial) {
          case 0: raw = lo; break;
          case 1: raw = hi; break;
          case 2: raw = std::clamp<std::int64_t>(0, lo, hi); break;
          default: raw = lo + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
        }
        raws[i] = raw;
        values[i] = raw_to_physical(s, raw);
      }
      const auto counter = static_cast<std::uint8_t>(trial % 16);
      const EncodeResult enc = encode_frame(m, values, counter);
      ASSERT_EQ(enc.status, EncodeStatus::ok) << m.name;
      ASSERT_EQ(enc.frame.id, m.id);
      ASSERT_EQ(enc.frame.dlc, 8);
      PhysicalValues decoded{};
      std::uint8_t rx_counter = 0xFF;
      ASSERT_EQ(decode_frame(m, enc.frame, decoded, rx_counter), RejectReason::none) << m.name;
      EXPECT_EQ(rx_counter, counter);
      const std::uint64_t payload = load_payload(enc.frame);
      for (std::size_t i = 2; i < m.signals.size(); ++i) {
        const SignalDescriptor& s = m.signals[i];
        EXPECT_EQ(unpack_bits(payload, s.start_bit, s.length, s.is_signed), raws[i]) << m.name << "." << s.name;
        EXPECT_NEAR(decoded[i], values[i], 1e-9 * std::max(1.0, std::abs(values[i]))) << m.name << "." << s.name;
      }
    }
  }
}

TEST(MessageCodec, VehicleMotionLimits) {
  for (const VehicleMotion in : {VehicleMotion{0.0, -32.768, false, 0}, VehicleMotion{655.35, 32.767, true, 15},
                                 VehicleMotion{123.45, -0.001, true, 7}}) {
    const VehicleMotion out = round_trip(in);
    EXPECT_NEAR(out.speed_kmh, in.speed_kmh, 1e-9);
    EXPECT_NEAR(out.accel_mps2, in.accel_mps2, 1e-9);
    EXPECT_EQ(out.valid, in.valid);
    EXPECT_EQ(out.counter, in.counter);
  }
}

TEST(MessageCodec, KnownVehicleMotionFrame) {
  // Hand-computed: speed 100 km/h = 10000 = 0x2710, accel -1 m/s2 = -1000 = 0xFC18, valid.
  const EncodeResult enc = encode(VehicleMotion{100.0, -1.0, true, 3});
  EXPECT_EQ(enc.frame.id, 0x110U);
  const std::array<std::uint8_t, 7> tail{0x03, 0x10, 0x27, 0x18, 0xFC, 0x01, 0x00};
  for (std::size_t i = 0; i < tail.size(); ++i) EXPECT_EQ(enc.frame.data[i + 1], tail[i]) << i;
  EXPECT_EQ(enc.frame.data[0], e2e_crc(enc.frame, 0x10));
}

TEST(MessageCodec, KnownWheelsFrameKeepsWheelOrder) {
  // Hand-computed: 1L 0.758 = 0x2F6 at 16, 1R -0.001 = 0xFFF at 28, 2L 2.047 = 0x7FF at 40,
  // 2R -2.048 = 0x800 at 52; counter 12. Payload 0x8007FFFFF2F60C00 + CRC.
  const EncodeResult enc = encode(DerailmentWheelsA{{0.758, -0.001, 2.047, -2.048}, 12});
  EXPECT_EQ(enc.status, EncodeStatus::ok);
  EXPECT_EQ(enc.frame.id, 0x211U);
  const std::array<std::uint8_t, 7> tail{0x0C, 0xF6, 0xF2, 0xFF, 0xFF, 0x07, 0x80};
  for (std::size_t i = 0; i < tail.size(); ++i) EXPECT_EQ(enc.frame.data[i + 1], tail[i]) << i;
  EXPECT_EQ(enc.frame.data[0], e2e_crc(enc.frame, 0x91));
}

// Hand-computed raws: exceeded 0x82 (track shift and Weinstock) at bit 12, EN 0.812 = 406 at 20,
// duration -0.004 = -2 = 0x7FE (11-bit two's complement) at 31, FRA wheel 2.046 = 1023 at 42,
// truck side 0 at 53, counter 5 at 8: the payload is assembled here by shifts, not by the codec.
TEST(MessageCodec, KnownCriteriaFrame) {
  const EncodeResult enc = encode(DerailmentCriteriaA{0x82, 0.812, -0.004, 2.046, 0.0, 5});
  EXPECT_EQ(enc.status, EncodeStatus::ok);
  EXPECT_EQ(enc.frame.id, 0x214U);
  std::uint64_t payload = 0;
  payload |= std::uint64_t{5} << 8;
  payload |= std::uint64_t{0x82} << 12;
  payload |= std::uint64_t{406} << 20;
  payload |= std::uint64_t{0x7FE} << 31;  // -2 in 11 bits
  payload |= std::uint64_t{1023} << 42;
  for (std::size_t i = 1; i < 8; ++i) EXPECT_EQ(enc.frame.data[i], static_cast<std::uint8_t>(payload >> (8 * i))) << i;
  EXPECT_EQ(enc.frame.data[0], e2e_crc(enc.frame, 0x94));
  E2eReceiver rx;
  DerailmentCriteriaA back;
  ASSERT_TRUE(decode(enc.frame, rx, back).accepted());
  EXPECT_EQ(back.exceeded, 0x82);
  EXPECT_NEAR(back.wheel_dq_2m, 0.812, 1e-12);
  EXPECT_NEAR(back.wheel_dq_sustained, -0.004, 1e-12);
}

TEST(MessageCodec, CriteriaAndLimitsRoundTripAtTheirRanges) {
  const DerailmentCriteriaB b = round_trip(DerailmentCriteriaB{204.7, 2.046, -1.024, 4.094, 1.022, 3});
  EXPECT_NEAR(b.track_shift_kN, 204.7, 1e-9);
  EXPECT_NEAR(b.axle_lateral_ratio, 2.046, 1e-12);
  EXPECT_NEAR(b.wheel_unloading_5ft, -1.024, 1e-12);
  EXPECT_NEAR(b.weinstock_sum, 4.094, 1e-12);
  EXPECT_NEAR(b.unloading_max, 1.022, 1e-12);
  const DerailmentLimits l = round_trip(DerailmentLimits{0.65, 0.8, 1.2, 0.947, 1.447, 43.37, 2});
  EXPECT_NEAR(l.caution_dq, 0.65, 1e-12);
  EXPECT_NEAR(l.critical_dq, 1.2, 1e-12);
  EXPECT_NEAR(l.wheel_nadal, 0.95, 1e-12);  // 0.01 resolution
  EXPECT_NEAR(l.weinstock_limit, 1.45, 1e-12);
  EXPECT_NEAR(l.track_shift_kN, 43.4, 1e-9);
  // Beyond the range: saturated, reported.
  const EncodeResult over = encode(DerailmentCriteriaB{300.0, 0, 0, 0, 0, 0});
  EXPECT_EQ(over.status, EncodeStatus::clamped);
}

TEST(MessageCodec, TrackGeometryAndPreviewLimits) {
  const TrackGeometry g_in{-0.8388608, 655.35, true, 1};
  const TrackGeometry g = round_trip(g_in);
  EXPECT_NEAR(g.curvature_per_m, g_in.curvature_per_m, 1e-12);
  EXPECT_NEAR(g.cant_mm, g_in.cant_mm, 1e-9);
  EXPECT_TRUE(g.valid);
  const TrackGeometry g_max = round_trip(TrackGeometry{0.8388607, 0.0, false, 2});
  EXPECT_NEAR(g_max.curvature_per_m, 0.8388607, 1e-12);
  const TrackPreview p_in{32767.5, 1.0 / 300.0, 255.0, 9};
  const TrackPreview p = round_trip(p_in);
  EXPECT_NEAR(p.distance_m, 32767.5, 1e-9);
  EXPECT_NEAR(p.curvature_per_m, 1.0 / 300.0, 0.5e-7);
  EXPECT_NEAR(p.cant_mm, 255.0, 1e-9);
}

TEST(MessageCodec, StatusAlertWheelsAxlesHealth) {
  const DerailmentStatus s_in{monitor::AlertLevel::critical, -3.2768, 7, monitor::status_flag::all, 6.5535, 4};
  const DerailmentStatus s = round_trip(s_in);
  EXPECT_EQ(s.level, monitor::AlertLevel::critical);
  EXPECT_NEAR(s.dq_max, -3.2768, 1e-12);
  EXPECT_EQ(s.wheel, 7);
  EXPECT_EQ(s.flags, monitor::status_flag::all);
  EXPECT_NEAR(s.dq_limit, 6.5535, 1e-12);
  EXPECT_EQ(round_trip(DerailmentStatus{monitor::AlertLevel::normal, 0, kNoWheel, 0xFFF, 0, 0}).flags, 0xFFF);

  const DerailmentWheelsA a = round_trip(DerailmentWheelsA{{-2.048, 2.047, -0.001, 0.8}, 5});
  EXPECT_NEAR(a.dq[0], -2.048, 1e-12);
  EXPECT_NEAR(a.dq[1], 2.047, 1e-12);
  EXPECT_NEAR(a.dq[2], -0.001, 1e-12);
  EXPECT_NEAR(a.dq[3], 0.8, 1e-12);
  const DerailmentWheelsB b = round_trip(DerailmentWheelsB{{2.047, -2.048, 0.0, -1.234}, 6});
  EXPECT_NEAR(b.dq[0], 2.047, 1e-12);
  EXPECT_NEAR(b.dq[1], -2.048, 1e-12);
  EXPECT_NEAR(b.dq[3], -1.234, 1e-12);
  const AxleForces f = round_trip(AxleForces{{-204.8, 204.7, 0.1, -12.3}, 7});
  EXPECT_NEAR(f.sum_y_kN[0], -204.8, 1e-9);
  EXPECT_NEAR(f.sum_y_kN[1], 204.7, 1e-9);
  EXPECT_NEAR(f.sum_y_kN[3], -12.3, 1e-9);

  const DerailmentAlert al_in{
      monitor::AlertLevel::warning,         1.2345, 3, monitor::AlertReason::dq_predicted_ahead, 25.4, 819.1,
      monitor::SafeSpeedSource::transition, 8};
  const DerailmentAlert al = round_trip(al_in);
  EXPECT_EQ(al.level, monitor::AlertLevel::warning);
  EXPECT_EQ(al.reason, monitor::AlertReason::dq_predicted_ahead);
  ASSERT_TRUE(al.time_to_limit_s.has_value());
  EXPECT_NEAR(*al.time_to_limit_s, 25.4, 1e-9);
  EXPECT_NEAR(al.safe_speed_kmh, 819.1, 1e-9);
  EXPECT_EQ(al.safe_speed_source, monitor::SafeSpeedSource::transition);
  const DerailmentAlert none =
      round_trip(DerailmentAlert{monitor::AlertLevel::caution, 0, kNoWheel, monitor::AlertReason::inputs_lost,
                                 std::nullopt, 0, monitor::SafeSpeedSource::current_speed, 9});
  EXPECT_FALSE(none.time_to_limit_s.has_value());
  EXPECT_EQ(none.wheel, kNoWheel);

  const MonitorHealth h = round_trip(MonitorHealth{65535, 4999, 0, 10});
  EXPECT_EQ(h.overruns, 65535U);
  EXPECT_EQ(h.cycle_max_us, 4999U);
  EXPECT_EQ(h.rejected_frames, 0U);
  EXPECT_EQ(h.fault, monitor::MonitorFault::none);
}

// MH_Fault: a monitor that refuses to start says why in bits 12..15 of its one MonitorHealth; a
// running one its pair's failure or a missed deadline.
TEST(MessageCodec, MonitorHealthCarriesTheStartUpFault) {
  for (const monitor::MonitorFault f :
       {monitor::MonitorFault::none, monitor::MonitorFault::curving_map_rejected,
        monitor::MonitorFault::configuration_rejected, monitor::MonitorFault::channel_disagreement,
        monitor::MonitorFault::tick_deadline_missed}) {
    MonitorHealth sent;
    sent.fault = f;
    sent.counter = 3;
    const EncodeResult e = encode(sent);
    ASSERT_EQ(e.status, EncodeStatus::ok);
    EXPECT_EQ(e.frame.data[1] >> 4, static_cast<int>(f));
    EXPECT_EQ(e.frame.data[1] & 0x0F, 3);
    EXPECT_EQ(round_trip(sent).fault, f);
  }
  EXPECT_EQ(label(monitor::MonitorFault::curving_map_rejected), "curving map rejected");
  EXPECT_EQ(label(monitor::MonitorFault::configuration_rejected), "configuration rejected");
  EXPECT_EQ(label(monitor::MonitorFault::channel_disagreement), "channel disagreement");
  EXPECT_EQ(label(monitor::MonitorFault::tick_deadline_missed), "tick deadline missed");
  // Codes the frame set does not define are out of range.
  MonitorHealth unknown;
  unknown.fault = static_cast<monitor::MonitorFault>(9);
  const EncodeResult e = encode(unknown);
  E2eReceiver rx;
  MonitorHealth out;
  EXPECT_EQ(decode(e.frame, rx, out).reason, RejectReason::signal_out_of_range);
}

TEST(MessageCodec, RandomTypedRoundTrips) {
  std::mt19937_64 rng(20250404);
  std::uniform_int_distribution<int> speed_raw(0, 65535);
  std::uniform_int_distribution<int> s12(-2048, 2047);
  std::uniform_int_distribution<int> s16(-32768, 32767);
  std::uniform_int_distribution<int> s24(-8388608, 8388607);
  for (int i = 0; i < 2000; ++i) {
    const VehicleMotion vm{speed_raw(rng) * 0.01, s16(rng) * 0.001, (i & 1) != 0, static_cast<std::uint8_t>(i % 16)};
    EXPECT_EQ(round_trip(vm).speed_kmh, std::round(vm.speed_kmh / 0.01) * 0.01);
    const VehicleMotion out = round_trip(vm);
    EXPECT_NEAR(out.speed_kmh, vm.speed_kmh, 1e-9);
    EXPECT_NEAR(out.accel_mps2, vm.accel_mps2, 1e-9);
    const TrackGeometry tg{s24(rng) * 1e-7, speed_raw(rng) * 0.01, true, 0};
    EXPECT_NEAR(round_trip(tg).curvature_per_m, tg.curvature_per_m, 1e-13);
    const DerailmentWheelsA wa{{s12(rng) * 0.001, s12(rng) * 0.001, s12(rng) * 0.001, s12(rng) * 0.001}, 0};
    const DerailmentWheelsA wa_out = round_trip(wa);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(wa_out.dq[k], wa.dq[k], 1e-12);
    const AxleForces af{{s12(rng) * 0.1, s12(rng) * 0.1, s12(rng) * 0.1, s12(rng) * 0.1}, 0};
    const AxleForces af_out = round_trip(af);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(af_out.sum_y_kN[k], af.sum_y_kN[k], 1e-9);
  }
}

TEST(MessageCodec, OutOfRangeValuesAreClampedAndReported) {
  const EncodeResult enc = encode(VehicleMotion{800.0, -50.0, true, 0});
  EXPECT_EQ(enc.status, EncodeStatus::clamped);
  EXPECT_EQ(enc.clamped_signals, 2);
  E2eReceiver rx;
  VehicleMotion out{};
  ASSERT_TRUE(decode(enc.frame, rx, out).accepted());
  EXPECT_NEAR(out.speed_kmh, 655.35, 1e-9);
  EXPECT_NEAR(out.accel_mps2, -32.768, 1e-9);

  EXPECT_EQ(encode(DerailmentWheelsA{{3.0, 0, 0, 0}, 0}).status, EncodeStatus::clamped);
  EXPECT_EQ(encode(VehicleMotion{std::numeric_limits<double>::quiet_NaN(), 0, true, 0}).status,
            EncodeStatus::not_finite);
  EXPECT_EQ(encode(MonitorHealth{70000, 0, 0, 0}).status, EncodeStatus::clamped);
  EXPECT_EQ(encode(DerailmentStatus{static_cast<monitor::AlertLevel>(9), 0, 0, 0, 0, 0}).status, EncodeStatus::clamped);
  // Invalid wheel codes 8..14 are sent as "none" and reported.
  const EncodeResult bad_wheel = encode(DerailmentStatus{monitor::AlertLevel::normal, 0, 9, 0, 0, 0});
  EXPECT_EQ(bad_wheel.status, EncodeStatus::clamped);
  E2eReceiver rx2;
  DerailmentStatus st{};
  ASSERT_TRUE(decode(bad_wheel.frame, rx2, st).accepted());
  EXPECT_EQ(st.wheel, kNoWheel);
  // A real time to limit above 25.4 s stays a time (25.4), never becomes "none".
  const EncodeResult ttl = encode(DerailmentAlert{monitor::AlertLevel::caution, 0, 0, monitor::AlertReason::dq_now,
                                                  100.0, 0, monitor::SafeSpeedSource::current_speed, 0});
  EXPECT_EQ(ttl.status, EncodeStatus::clamped);
  E2eReceiver rx3;
  DerailmentAlert al{};
  ASSERT_TRUE(decode(ttl.frame, rx3, al).accepted());
  ASSERT_TRUE(al.time_to_limit_s.has_value());
  EXPECT_NEAR(*al.time_to_limit_s, 25.4, 1e-9);
}

// A paired channel's record frames: one layout, each channel at its own ids; the decoder tells whose a frame was.
TEST(MessageCodec, ChannelCheckFramesGoToTheSendersIdsAndRoundTripAtTheirLimits) {
  using monitor::PairRole;
  for (const PairRole role : {PairRole::master, PairRole::checker}) {
    const auto& ids = kChannelCheckMessages[static_cast<std::size_t>(role)];
    const ChannelCheckTick t{role, 1023, 1023, 0xFFFFFFFFU, 15};
    const ChannelCheckInputs in{role, 0xFFFFFFFFU, 0xFFFF, 15};
    const ChannelCheckResult res{role, 0xFFFF, 0xFFFFFFFFU, 15};
    EXPECT_EQ(encode(t).frame.id, static_cast<std::uint32_t>(ids[0]));
    EXPECT_EQ(encode(in).frame.id, static_cast<std::uint32_t>(ids[1]));
    EXPECT_EQ(encode(res).frame.id, static_cast<std::uint32_t>(ids[2]));
    EXPECT_EQ(round_trip(t), t);
    EXPECT_EQ(round_trip(in), in);
    EXPECT_EQ(round_trip(res), res);
    const ChannelCheckTick zero{role, 0, 0, 0, 0};
    EXPECT_EQ(round_trip(zero), zero);
  }
  // Intel order: the tick is bytes 4..7, little end first; the counts share bytes 1..3 with the counter.
  const CanFrame f = encode(ChannelCheckTick{PairRole::master, 0x2AB, 0x155, 0x12345678U, 3}).frame;
  EXPECT_EQ(f.data[4], 0x78);
  EXPECT_EQ(f.data[7], 0x12);
  EXPECT_EQ(load_payload(f) >> 8 & 0xFFFFFFU, 0x3U | (0x2ABU << 4) | (0x155U << 14));
  // A count over 10 bits is not sent as it is: clamped and reported.
  EXPECT_EQ(encode(ChannelCheckTick{PairRole::checker, 1024, 0, 0, 0}).status, EncodeStatus::clamped);
  // A checker's frame is not a master's: it fails the master's CRC when moved to the master's id.
  CanFrame moved = encode(ChannelCheckInputs{PairRole::checker, 7, 7, 0}).frame;
  moved.id = static_cast<std::uint32_t>(MessageId::channel_check_inputs_a);
  E2eReceiver rx;
  ChannelCheckInputs out{};
  EXPECT_EQ(decode(moved, rx, out).reason, RejectReason::crc_mismatch);
}

TEST(MessageCodec, CounterIsTakenModSixteen) {
  const EncodeResult enc = encode(VehicleMotion{0, 0, true, 17});
  EXPECT_EQ(enc.frame.data[1] & 0x0F, 1);
  E2eCounter counter;
  for (int i = 0; i < 40; ++i) EXPECT_EQ(counter.next(), i % 16);
}

}  // namespace
}  // namespace derail::can
