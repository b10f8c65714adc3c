// Two paired channels on one CAN bus, frame by frame as the bus carries them: the inputs reach
// both, the master's outputs and records reach the checker, the checker's records reach the master
// a period later. Agreement with the master's outputs byte for byte those of a monitor alone; a
// damaged record frame refused, counted and bridged; a lost record stream, an input one channel
// never received and a restarted checker each put the safe state on the master's bus within a
// bounded number of ticks.
#include "derail/monitor/paired_can_monitor.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "derail/can/frame_set.hpp"
#include "derail/can/message_codec.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/monitor/can_monitor.hpp"

namespace derail::monitor {
namespace {

MonitorSettings settings() {
  MonitorSettings s;
  s.vehicle = model::default_high_speed_vehicle();
  return s;
}

// The train's frames in period k: speed at 100 Hz, geometry at 20 Hz; R 1500 m / 150 mm from
// tick 200 at 230 km/h (the flange works: the model's state moves every tick).
std::vector<can::CanFrame> inputs_at(std::uint32_t k) {
  std::vector<can::CanFrame> out;
  if (k % 2 == 0) {
    can::VehicleMotion m{
        .speed_kmh = 230.0, .accel_mps2 = 0.0, .valid = true, .counter = static_cast<std::uint8_t>(k / 2)};
    out.push_back(can::encode(m).frame);
  }
  if (k % 10 == 0) {
    const bool curve = k >= 200;
    can::TrackGeometry g{.curvature_per_m = curve ? 1.0 / 1500.0 : 0.0,
                         .cant_mm = curve ? 150.0 : 0.0,
                         .valid = true,
                         .counter = static_cast<std::uint8_t>(k / 10)};
    out.push_back(can::encode(g).frame);
  }
  return out;
}

bool is_record_frame(const can::CanFrame& f) { return f.id >= 0x240 && f.id <= 0x246; }

// What a test may do to the bus in period k: drop or alter a frame on its way to one channel.
struct Faults {
  std::function<bool(std::uint32_t k, can::CanFrame&)> to_checker;  // false: the checker never gets it
  std::function<bool(std::uint32_t k, can::CanFrame&)> to_master;
};

struct Bus {
  std::unique_ptr<CanMasterMonitor> a = std::make_unique<CanMasterMonitor>(settings(), nullptr);
  std::unique_ptr<CanCheckerMonitor> b = std::make_unique<CanCheckerMonitor>(settings(), nullptr);
  std::vector<can::CanFrame> from_checker;  // sent by b last period, reaching a now
  std::vector<can::CanFrame> master_out;    // a's frames of the last period
  std::uint32_t k = 0;
  Faults faults;

  void deliver(LoopCore& to, can::CanFrame f, const std::function<bool(std::uint32_t, can::CanFrame&)>& fault) {
    if (fault && !fault(k, f)) return;
    to.receive(f, 0);
  }
  void period() {
    for (const can::CanFrame& f : inputs_at(k)) {
      deliver(*a, f, faults.to_master);
      deliver(*b, f, faults.to_checker);
    }
    for (const can::CanFrame& f : from_checker) deliver(*a, f, faults.to_master);
    TickFrames fa;
    a->tick(0, fa);
    master_out.assign(fa.frame.begin(), fa.frame.begin() + fa.count);
    for (const can::CanFrame& f : master_out) deliver(*b, f, faults.to_checker);
    TickFrames fb;
    b->tick(0, fb);
    from_checker.assign(fb.frame.begin(), fb.frame.begin() + fb.count);
    ++k;
  }
  // The master's DerailmentAlert of the last period, if it sent one.
  const can::CanFrame* master_alert() const {
    for (const can::CanFrame& f : master_out)
      if (f.id == static_cast<std::uint32_t>(can::MessageId::derailment_alert)) return &f;
    return nullptr;
  }
};

int reason_of(const can::CanFrame& alert) { return (alert.data[4] >> 4) & 0x0F; }  // DA_Reason 36|4
int level_of(const can::CanFrame& alert) { return alert.data[1] >> 4; }            // DA_Level 12|4

// Runs until the master's bus carries the safe state; the period it did, or -1 within `limit`.
// Prints the ticks from the fault's (the detection times of docs/safety.md).
int run_until_master_safe_state(Bus& bus, std::uint32_t fault_tick, std::uint32_t limit) {
  while (bus.k < limit) {
    bus.period();
    if (const can::CanFrame* alert = bus.master_alert();
        alert != nullptr && reason_of(*alert) == static_cast<int>(AlertReason::channel_disagreement)) {
      const int at = static_cast<int>(bus.k - 1);
      std::printf("safe state on the master's bus %d ticks after the fault's\n", at - static_cast<int>(fault_tick));
      return at;
    }
  }
  return -1;
}

TEST(PairedCanMonitor, TwoChannelsAgreeOn3000TicksAndTheMastersOutputsAreThoseOfAMonitorAloneByteForByte) {
  Bus bus;
  CanMonitor alone(settings(), nullptr);
  for (std::uint32_t k = 0; k < 3000; ++k) {
    for (const can::CanFrame& f : inputs_at(k)) alone.receive(f, pair_tick_time_ns(k));
    TickFrames expected;
    alone.tick(pair_tick_time_ns(k), expected);
    bus.period();
    std::vector<can::CanFrame> outputs;
    for (const can::CanFrame& f : bus.master_out)
      if (!is_record_frame(f)) outputs.push_back(f);
    ASSERT_EQ(outputs.size(), static_cast<std::size_t>(expected.count)) << "tick " << k;
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      ASSERT_EQ(outputs[i].id, expected.frame[i].id) << "tick " << k;
      ASSERT_EQ(outputs[i].data, expected.frame[i].data) << "tick " << k << " id " << outputs[i].id;
    }
    for (const can::CanFrame& f : bus.from_checker) ASSERT_TRUE(f.id >= 0x244 && f.id <= 0x246) << "records only";
  }
  EXPECT_FALSE(bus.a->verdict().failed()) << to_string(bus.a->verdict().cause);
  EXPECT_FALSE(bus.b->verdict().failed()) << to_string(bus.b->verdict().cause);
  EXPECT_EQ(bus.b->verdict().agreed_ticks, 3000u);
  EXPECT_EQ(bus.a->verdict().agreed_ticks, 2999u) << "the last record is on its way";
  EXPECT_EQ(bus.b->pair_counters().not_inputs, bus.a->counters().frames_sent - 3u * 3000u)
      << "the master's outputs are no inputs of the checker";
  EXPECT_GT(bus.a->report().dq_processed_max, 0.2);
}

TEST(PairedCanMonitor, ARecordFrameWithABadCrcIsRefusedCountedAndItsTickBridged) {
  Bus bus;
  bus.faults.to_checker = [](std::uint32_t k, can::CanFrame& f) {
    if (k == 300 && f.id == 0x241) f.data[0] ^= 0x01;  // the E2E CRC
    return true;
  };
  for (int i = 0; i < 600; ++i) bus.period();
  EXPECT_EQ(bus.b->assembler().counters().records_refused, 1u);
  EXPECT_EQ(bus.b->assembler().counters().bad_frames, 1u);
  EXPECT_FALSE(bus.b->verdict().failed()) << to_string(bus.b->verdict().cause);
  EXPECT_FALSE(bus.a->verdict().failed()) << to_string(bus.a->verdict().cause);
  EXPECT_EQ(bus.b->verdict().agreed_ticks, 599u) << "every tick but the bridged one compared";
}

TEST(PairedCanMonitor, TheMastersRecordsLostFromTick300PutTheSafeStateOnItsBusWithinFourTicks) {
  Bus bus;
  bus.faults.to_checker = [](std::uint32_t k, const can::CanFrame& f) { return !(k >= 300 && is_record_frame(f)); };
  const int at = run_until_master_safe_state(bus, 300, 400);
  ASSERT_GE(at, 300);
  EXPECT_LE(at - 300, 4) << "checker: more than 2 periods without a record; then silent, the master's limit";
  EXPECT_EQ(bus.b->verdict().cause, Disagreement::check_missing);
  EXPECT_EQ(bus.a->verdict().cause, Disagreement::check_missing);
  const can::CanFrame* alert = bus.master_alert();
  ASSERT_NE(alert, nullptr);
  EXPECT_GE(level_of(*alert), static_cast<int>(AlertLevel::warning));
  // Held to the end, never normal again; the health frame says it.
  bool health_said_it = false;
  for (int i = 0; i < 400; ++i) {
    bus.period();
    for (const can::CanFrame& f : bus.master_out) {
      if (f.id == static_cast<std::uint32_t>(can::MessageId::derailment_status))
        ASSERT_GE(f.data[1] >> 4, static_cast<int>(AlertLevel::warning));  // DS_Level 12|4
      if (f.id == static_cast<std::uint32_t>(can::MessageId::monitor_health))
        health_said_it = (f.data[1] >> 4) == static_cast<int>(MonitorFault::channel_disagreement);
    }
  }
  EXPECT_TRUE(health_said_it);
}

TEST(PairedCanMonitor, AnInputFrameOnlyTheMasterReceivedFailsThePairAndReachesTheMastersBusWithinTwoTicks) {
  Bus bus;
  bus.faults.to_checker = [](std::uint32_t k, const can::CanFrame& f) {
    return !(k == 500 && f.id == static_cast<std::uint32_t>(can::MessageId::vehicle_motion));
  };
  const int at = run_until_master_safe_state(bus, 500, 600);
  ASSERT_GE(at, 500);
  // The checker waits a period for the input the master's record names (another transport may
  // bring it late), runs the tick without it, and its record of tick 500 shows the master.
  EXPECT_LE(at - 500, 2);
  EXPECT_EQ(bus.b->verdict().cause, Disagreement::inputs);
  EXPECT_EQ(bus.b->verdict().tick, 500u);
}

TEST(PairedCanMonitor, ACheckerRestartedMidRunFailsThePairWithinFourTicks) {
  Bus bus;
  for (int i = 0; i < 1000; ++i) bus.period();
  bus.b = std::make_unique<CanCheckerMonitor>(settings(), nullptr);
  const int at = run_until_master_safe_state(bus, 1000, 1100);
  ASSERT_GE(at, 1000);
  EXPECT_LE(at - 1000, 4);
  EXPECT_TRUE(bus.b->verdict().failed());
  EXPECT_TRUE(bus.a->verdict().failed());
}

TEST(PairedCanMonitor, AStalledMasterFailsTheCheckerAfterTwoPeriodsWithoutItsRecord) {
  Bus bus;
  for (int i = 0; i < 300; ++i) bus.period();
  for (int i = 0; i < 3; ++i) {
    TickFrames out;
    bus.b->tick(0, out);
    EXPECT_EQ(bus.b->verdict().failed(), i == 2) << "period " << i;
  }
  EXPECT_EQ(bus.b->verdict().cause, Disagreement::check_missing);
  EXPECT_EQ(bus.b->report().alert.reason, AlertReason::channel_disagreement);
}

}  // namespace
}  // namespace derail::monitor
