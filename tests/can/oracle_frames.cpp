// Writes frames encoded by derail_can, one JSON object per line, for tests/can/oracle_check.py
// to decode with independent implementations (python3-canmatrix loading io/derail.dbc,
// python3-crccheck for the CRC). The expected values are written here by signal name, by hand,
// so a codec that puts a field into the wrong signal is caught too.
//   {"table": ...}   one line per message: the codec's descriptor table
//   {"frame": ...}   one line per encoded frame with the expected physical values
// With --decode it works the other way: reads "<id> <hex data>" lines (frames canmatrix encoded)
// from stdin and prints {"reason": ..., "signals": {...}} decoded by the table codec.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "derail/can/frame_codec.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"

namespace dc = derail::can;

namespace {

using Expected = std::vector<std::pair<std::string, double>>;

void emit(const dc::EncodeResult& enc, std::uint8_t counter, const Expected& expected) {
  std::string data;
  for (std::size_t i = 0; i < enc.frame.dlc; ++i) data += fmt::format("{:02X}", enc.frame.data[i]);
  std::string signals;
  for (const auto& [name, value] : expected) {
    signals += fmt::format("{}\"{}\": {:.10g}", signals.empty() ? "" : ", ", name, value);
  }
  fmt::print(
      "{{\"frame\": {{\"id\": {}, \"data\": \"{}\", \"counter\": {}, \"status\": \"{}\", "
      "\"signals\": {{{}}}}}}}\n",
      enc.frame.id, data, counter, dc::to_string(enc.status), signals);
}

void emit_tables() {
  for (const dc::MessageDescriptor& m : dc::kFrameSet) {
    std::string sigs;
    for (const dc::SignalDescriptor& s : m.signals) {
      sigs += fmt::format(
          "{}{{\"name\": \"{}\", \"start\": {}, \"length\": {}, \"signed\": {}, \"factor\": {:.17g}, "
          "\"offset\": {:.17g}, \"min\": {:.17g}, \"max\": {:.17g}, \"unit\": \"{}\"}}",
          sigs.empty() ? "" : ", ", s.name, s.start_bit, s.length, s.is_signed ? "true" : "false", s.factor, s.offset,
          s.min, s.max, s.unit);
    }
    fmt::print(
        "{{\"table\": {{\"id\": {}, \"name\": \"{}\", \"dlc\": {}, \"data_id\": {}, "
        "\"sender\": \"{}\", \"signals\": [{}]}}}}\n",
        m.id, m.name, m.dlc, m.e2e_data_id, m.sender, sigs);
  }
}

void emit_frames() {
  std::mt19937_64 rng(42);
  auto grid = [&](int lo, int hi, double factor) {
    return static_cast<double>(std::uniform_int_distribution<int>(lo, hi)(rng)) * factor;
  };
  for (int i = 0; i < 24; ++i) {
    const auto c = static_cast<std::uint8_t>(i % 16);
    const bool lim = i < 2;  // first two rounds at the limits
    const bool hi = i == 1;

    const dc::VehicleMotion vm{lim ? (hi ? 655.35 : 0.0) : grid(0, 65535, 0.01),
                               lim ? (hi ? 32.767 : -32.768) : grid(-32768, 32767, 0.001), (i % 2) == 0, c};
    emit(dc::encode(vm), c,
         {{"VM_SpeedKmh", vm.speed_kmh}, {"VM_AccelMps2", vm.accel_mps2}, {"VM_Valid", vm.valid ? 1 : 0}});

    const dc::TrackGeometry tg{lim ? (hi ? 0.8388607 : -0.8388608) : grid(-8388608, 8388607, 1e-7),
                               lim ? (hi ? 655.35 : 0.0) : grid(0, 65535, 0.01), (i % 3) == 0, c};
    emit(dc::encode(tg), c,
         {{"TG_CurvaturePerM", tg.curvature_per_m}, {"TG_CantMm", tg.cant_mm}, {"TG_Valid", tg.valid ? 1 : 0}});

    const dc::TrackPreview tp{lim ? (hi ? 32767.5 : 0.0) : grid(0, 65535, 0.5),
                              lim ? (hi ? 0.8388607 : -0.8388608) : grid(-8388608, 8388607, 1e-7),
                              lim ? (hi ? 255.0 : 0.0) : grid(0, 255, 1.0), c};
    emit(dc::encode(tp), c,
         {{"TP_DistanceM", tp.distance_m}, {"TP_CurvaturePerM", tp.curvature_per_m}, {"TP_CantMm", tp.cant_mm}});

    const dc::TrackQuality tq{static_cast<std::uint8_t>(lim ? (hi ? 255 : 0) : grid(0, 255, 1)), c};
    emit(dc::encode(tq), c, {{"TQ_Class", tq.quality_class}});

    const auto level = static_cast<derail::monitor::AlertLevel>(lim ? (hi ? 3 : 0) : grid(0, 3, 1));
    const std::uint8_t wheel = lim ? (hi ? dc::kNoWheel : std::uint8_t{0}) : static_cast<std::uint8_t>(grid(0, 7, 1));
    const dc::DerailmentStatus ds{level,
                                  lim ? (hi ? 3.2767 : -3.2768) : grid(-32768, 32767, 1e-4),
                                  wheel,
                                  static_cast<std::uint16_t>(lim ? (hi ? 4095 : 0) : grid(0, 511, 1)),
                                  lim ? (hi ? 6.5535 : 0.0) : grid(0, 65535, 1e-4),
                                  c};
    emit(dc::encode(ds), c,
         {{"DS_Level", static_cast<double>(ds.level)},
          {"DS_DqMax", ds.dq_max},
          {"DS_Wheel", ds.wheel},
          {"DS_Flags", ds.flags},
          {"DS_DqLimit", ds.dq_limit}});

    auto dq = [&] { return lim ? (hi ? 2.047 : -2.048) : grid(-2048, 2047, 1e-3); };
    const dc::DerailmentWheelsA wa{{dq(), dq(), dq(), dq()}, c};
    emit(dc::encode(wa), c,
         {{"WA_Dq1L", wa.dq[0]}, {"WA_Dq1R", wa.dq[1]}, {"WA_Dq2L", wa.dq[2]}, {"WA_Dq2R", wa.dq[3]}});
    const dc::DerailmentWheelsB wb{{dq(), dq(), dq(), dq()}, c};
    emit(dc::encode(wb), c,
         {{"WB_Dq3L", wb.dq[0]}, {"WB_Dq3R", wb.dq[1]}, {"WB_Dq4L", wb.dq[2]}, {"WB_Dq4R", wb.dq[3]}});
    auto force = [&] { return lim ? (hi ? 204.7 : -204.8) : grid(-2048, 2047, 0.1); };
    const dc::AxleForces af{{force(), force(), force(), force()}, c};
    emit(dc::encode(af), c,
         {{"AF_SumY1kN", af.sum_y_kN[0]},
          {"AF_SumY2kN", af.sum_y_kN[1]},
          {"AF_SumY3kN", af.sum_y_kN[2]},
          {"AF_SumY4kN", af.sum_y_kN[3]}});

    dc::DerailmentAlert da{level,
                           lim ? (hi ? 3.2767 : -3.2768) : grid(-32768, 32767, 1e-4),
                           wheel,
                           static_cast<derail::monitor::AlertReason>(lim ? (hi ? 5 : 0) : grid(0, 5, 1)),
                           std::nullopt,
                           lim ? (hi ? 819.1 : 0.0) : grid(0, 8191, 0.1),
                           static_cast<derail::monitor::SafeSpeedSource>(lim ? (hi ? 3 : 0) : grid(0, 3, 1)),
                           c};
    if (i % 4 != 1) da.time_to_limit_s = lim ? 0.0 : grid(0, 254, 0.1);
    emit(dc::encode(da), c,
         {{"DA_Level", static_cast<double>(da.level)},
          {"DA_Dq", da.dq},
          {"DA_Wheel", da.wheel},
          {"DA_Reason", static_cast<double>(da.reason)},
          {"DA_TimeToLimitS", da.time_to_limit_s ? *da.time_to_limit_s : 25.5},
          {"DA_SafeSpeedKmh", da.safe_speed_kmh},
          {"DA_SafeSpeedSource", static_cast<double>(da.safe_speed_source)}});

    auto value11 = [&] { return lim ? (hi ? 2.046 : -2.048) : grid(-1024, 1023, 0.002); };
    const dc::DerailmentCriteriaA ca{static_cast<std::uint8_t>(lim ? (hi ? 255 : 0) : grid(0, 255, 1)),
                                     value11(),
                                     value11(),
                                     value11(),
                                     value11(),
                                     c};
    emit(dc::encode(ca), c,
         {{"CA_Exceeded", ca.exceeded},
          {"CA_WheelDq2m", ca.wheel_dq_2m},
          {"CA_WheelDqSustained", ca.wheel_dq_sustained},
          {"CA_WheelLv5ft", ca.wheel_lv_5ft},
          {"CA_TruckSideLv5ft", ca.truck_side_lv_5ft}});
    const dc::DerailmentCriteriaB cb{
        lim ? (hi ? 204.7 : 0.0) : grid(0, 2047, 0.1),        lim ? (hi ? 2.046 : 0.0) : grid(0, 1023, 0.002),
        lim ? (hi ? 1.022 : -1.024) : grid(-512, 511, 0.002), lim ? (hi ? 4.094 : 0.0) : grid(0, 2047, 0.002),
        lim ? (hi ? 1.022 : -1.024) : grid(-512, 511, 0.002), c};
    emit(dc::encode(cb), c,
         {{"CB_TrackShiftKn", cb.track_shift_kN},
          {"CB_AxleLateralRatio", cb.axle_lateral_ratio},
          {"CB_WheelUnloading5ft", cb.wheel_unloading_5ft},
          {"CB_WeinstockSum", cb.weinstock_sum},
          {"CB_UnloadingMax", cb.unloading_max}});
    auto limit8 = [&] { return lim ? (hi ? 2.55 : 0.0) : grid(0, 255, 0.01); };
    const dc::DerailmentLimits dl{limit8(),
                                  limit8(),
                                  limit8(),
                                  limit8(),
                                  lim ? (hi ? 5.11 : 0.0) : grid(0, 511, 0.01),
                                  lim ? (hi ? 102.3 : 0.0) : grid(0, 1023, 0.1),
                                  c};
    emit(dc::encode(dl), c,
         {{"DL_CautionDq", dl.caution_dq},
          {"DL_WarningDq", dl.warning_dq},
          {"DL_CriticalDq", dl.critical_dq},
          {"DL_WheelNadal", dl.wheel_nadal},
          {"DL_WeinstockLimit", dl.weinstock_limit},
          {"DL_TrackShiftKn", dl.track_shift_kN}});

    const dc::TrackQualityInForce qf{static_cast<std::uint8_t>(lim ? (hi ? 255 : 0) : grid(0, 255, 1)), (i % 2) == 1,
                                     (i % 3) == 1,
                                     static_cast<std::uint32_t>(lim ? (hi ? 65535 : 0) : grid(0, 65535, 1)), c};
    emit(dc::encode(qf), c,
         {{"QF_FromBus", qf.from_bus ? 1 : 0},
          {"QF_NotHeld", qf.not_held ? 1 : 0},
          {"QF_Class", qf.quality_class},
          {"QF_NotHeldFrames", qf.not_held_frames}});

    const dc::MonitorHealth mh{static_cast<std::uint32_t>(lim ? (hi ? 65535 : 0) : grid(0, 65535, 1)),
                               static_cast<std::uint32_t>(lim ? (hi ? 65535 : 0) : grid(0, 65535, 1)),
                               static_cast<std::uint32_t>(lim ? (hi ? 65535 : 0) : grid(0, 65535, 1)), c};
    emit(dc::encode(mh), c,
         {{"MH_Overruns", mh.overruns}, {"MH_CycleMaxUs", mh.cycle_max_us}, {"MH_RejectedFrames", mh.rejected_frames}});

    // A paired channel's record frames, both channels (KTA_, KIA_, KRA_ the master's; KTB_, KIB_, KRB_ the checker's).
    auto u32 = [&] { return lim ? (hi ? 4294967295.0 : 0.0) : static_cast<double>(rng() & 0xFFFFFFFFU); };
    auto u16 = [&] { return lim ? (hi ? 65535.0 : 0.0) : grid(0, 65535, 1); };
    auto count10 = [&] { return lim ? (hi ? 1023.0 : 0.0) : grid(0, 1023, 1); };
    for (const auto role : {derail::monitor::PairRole::master, derail::monitor::PairRole::checker}) {
      const std::string ch = role == derail::monitor::PairRole::master ? "A_" : "B_";
      const dc::ChannelCheckTick kt{role, static_cast<std::uint16_t>(count10()), static_cast<std::uint16_t>(count10()),
                                    static_cast<std::uint32_t>(u32()), c};
      emit(dc::encode(kt), c,
           {{"KT" + ch + "InputCount", kt.input_count},
            {"KT" + ch + "PreviousInputCount", kt.previous_input_count},
            {"KT" + ch + "Tick", kt.tick}});
      const dc::ChannelCheckInputs ki{role, static_cast<std::uint32_t>(u32()), static_cast<std::uint16_t>(u16()), c};
      emit(dc::encode(ki), c,
           {{"KI" + ch + "InputsDigest", ki.inputs_digest}, {"KI" + ch + "ReportHashLow", ki.report_hash_low}});
      const dc::ChannelCheckResult kr{role, static_cast<std::uint16_t>(u16()), static_cast<std::uint32_t>(u32()), c};
      emit(dc::encode(kr), c,
           {{"KR" + ch + "ReportHashHigh", kr.report_hash_high}, {"KR" + ch + "StateHash", kr.state_hash}});
    }
  }
}

int decode_stdin() {
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::uint32_t id = 0;
    std::string hex;
    if (!(in >> id >> hex) || hex.size() > 16 || hex.size() % 2 != 0) return 2;
    dc::CanFrame frame{.id = id, .dlc = static_cast<std::uint8_t>(hex.size() / 2), .data = {}};
    for (std::size_t i = 0; i < frame.dlc; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
    }
    const dc::MessageDescriptor* m = dc::find_message(id);
    dc::PhysicalValues values{};
    std::uint8_t counter = 0;
    const dc::RejectReason reason = m ? dc::decode_frame(*m, frame, values, counter) : dc::RejectReason::unknown_id;
    std::string signals;
    if (m && reason == dc::RejectReason::none) {
      for (std::size_t i = 0; i < m->signals.size(); ++i) {
        signals += fmt::format("{}\"{}\": {:.17g}", signals.empty() ? "" : ", ", m->signals[i].name, values[i]);
      }
    }
    fmt::print("{{\"reason\": \"{}\", \"signals\": {{{}}}}}\n", dc::to_string(reason), signals);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--decode") return decode_stdin();
  emit_tables();
  emit_frames();
  return std::fflush(stdout) == 0 ? 0 : 1;
}
