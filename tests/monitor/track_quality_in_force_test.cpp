// The track quality class in force (docs/criteria.md 7.5): the configured class until the train's
// bus names one, then the last one received; a class the map does not hold is an input error
// (DS_Flags bit 9, a counter, QF_NotHeld) and the look-ups take the envelope. On its own
// (QualityInForce, with maps made here) and in the monitor's tick (the built-in map, which holds
// german-low and german-high): the advisory follows a switch on the bus at the tick it arrives.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "derail/can/message_codec.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/monitor/quality_in_force.hpp"
#include "monitor_support.hpp"
#include "support/builtin_map.hpp"

using namespace derail;
using namespace derail::monitor;

namespace {

constexpr double kCurve = 1.0 / 1500.0;
constexpr double kCant_m = 0.150;

// The curve as the monitor gets it: TG_CurvaturePerM carries 1e-7 1/m, so 1/1500 arrives as a hair
// sharper (R 1499.93 m), and the map's safe speeds are those of that geometry.
double on_the_bus(double curvature_per_m) {
  can::E2eReceiver fresh;
  can::TrackGeometry g;
  EXPECT_TRUE(
      can::decode(can::encode(can::TrackGeometry{curvature_per_m, kCant_m * 1e3, true, 0}).frame, fresh, g).accepted());
  return g.curvature_per_m;
}

// An empty map on the built-in map's grid holding the given classes (their cells zero: the
// class logic alone is under test here, not the values).
std::unique_ptr<CurvingMap> map_holding(std::initializer_list<TrackQualityClass> classes) {
  auto m = std::make_unique<CurvingMap>(test::builtin_curving_map().grid());
  for (const TrackQualityClass& c : classes) EXPECT_TRUE(m->add_quality_class(c)) << int{c.code};
  return m;
}

TrackQualityClass quality_class(TrackQualityCode code, const char* name) {
  TrackQualityClass c;
  c.code = code;
  c.name = make_quality_name(name);
  return c;
}

const TrackQualityClass kLow = quality_class(kQualityGermanLow, "german-low");
const TrackQualityClass kHigh = quality_class(kQualityGermanHigh, "german-high");

}  // namespace

TEST(QualityInForce, TheConfiguredClassIsInForceBeforeAnyIsReceived) {
  const auto map = map_holding({kLow, kHigh});
  const QualityInForce q(map.get(), kDefaultTrackQualityName);
  EXPECT_EQ(q.code(), kQualityGermanLow);
  EXPECT_FALSE(q.from_bus());
  EXPECT_FALSE(q.not_held());
  EXPECT_EQ(q.pick(), map->pick(kQualityGermanLow));
  EXPECT_EQ(q.pick().slot, 0);
  EXPECT_STREQ(q.name(), "german-low");
  EXPECT_EQ(q.not_held_frames(), 0U);
}

TEST(QualityInForce, AReceivedClassIsInForceUntilAnotherIsReceived) {
  const auto map = map_holding({kLow, kHigh});
  QualityInForce q(map.get(), kDefaultTrackQualityName);
  q.on_received(kQualityGermanHigh);
  EXPECT_EQ(q.code(), kQualityGermanHigh);
  EXPECT_TRUE(q.from_bus());
  EXPECT_EQ(q.pick().slot, 1);
  EXPECT_STREQ(q.name(), "german-high");
  q.on_received(kQualityIdeal);  // ideal is always held: the steady cells
  EXPECT_EQ(q.pick(), QualityPick::ideal());
  EXPECT_FALSE(q.not_held());
  EXPECT_STREQ(q.name(), "ideal");
  q.on_received(kQualityGermanLow);
  EXPECT_EQ(q.pick().slot, 0);
  EXPECT_EQ(q.not_held_frames(), 0U);
}

TEST(QualityInForce, AClassTheMapDoesNotHoldIsFlaggedCountedAndTakesTheEnvelope) {
  const auto map = map_holding({kLow});
  QualityInForce q(map.get(), kDefaultTrackQualityName);
  q.on_received(kQualityGermanHigh);  // a class code, but not one this map holds
  EXPECT_TRUE(q.not_held());
  EXPECT_EQ(q.code(), kQualityGermanHigh);
  EXPECT_EQ(q.pick(), QualityPick::envelope());
  EXPECT_EQ(q.not_held_frames(), 1U);
  EXPECT_STREQ(q.name(), "german-high");
  q.on_received(200);  // not a class code at all
  EXPECT_TRUE(q.not_held());
  EXPECT_EQ(q.pick(), QualityPick::envelope());
  EXPECT_EQ(q.not_held_frames(), 2U);
  EXPECT_EQ(q.name(), nullptr);      // no name for it: the timeline shows its code
  q.on_received(kQualityGermanLow);  // a held class ends the error; the count stays
  EXPECT_FALSE(q.not_held());
  EXPECT_EQ(q.pick().slot, 0);
  EXPECT_EQ(q.not_held_frames(), 2U);
}

TEST(QualityInForce, AConfiguredClassTheMapDoesNotHoldIsTheEnvelopeNeverIdeal) {
  const auto map = map_holding({});
  const QualityInForce q(map.get(), kDefaultTrackQualityName);
  EXPECT_TRUE(q.not_held());
  EXPECT_EQ(q.code(), kQualityGermanLow);
  EXPECT_EQ(q.pick(), QualityPick::envelope());
  EXPECT_EQ(q.not_held_frames(), 0U);  // a configuration, not a frame: the start-up refuses it
}

TEST(QualityInForce, AMeasuredClassIsFoundByTheNameTheMapGivesIt) {
  const auto map = map_holding({kLow, quality_class(17, "line-7-up")});
  QualityInForce q(map.get(), quality_name_literal("line-7-up"));
  EXPECT_EQ(q.code(), 17);
  EXPECT_EQ(q.pick().slot, 1);
  EXPECT_STREQ(q.name(), "line-7-up");
  q.on_received(16);  // a measured code the map does not hold
  EXPECT_TRUE(q.not_held());
  EXPECT_EQ(q.name(), nullptr);
  q.on_received(17);
  EXPECT_STREQ(q.name(), "line-7-up");
}

TEST(QualityInForce, WithoutAMapOnlyAByteThatIsNoClassCodeIsAnError) {
  QualityInForce q(nullptr, quality_name_literal("line-7-up"));
  EXPECT_EQ(q.code(), kQualityUnresolved);  // a measured class: no map to give its code
  EXPECT_FALSE(q.not_held());
  EXPECT_STREQ(q.name(), "line-7-up");
  EXPECT_EQ(q.pick(), QualityPick::ideal());  // nothing is looked up without a map
  q.on_received(20);
  EXPECT_FALSE(q.not_held());
  q.on_received(3);  // between the built-in and the measured codes: no class
  EXPECT_TRUE(q.not_held());
  EXPECT_EQ(q.not_held_frames(), 1U);
  EXPECT_EQ(QualityInForce(nullptr, kDefaultTrackQualityName).code(), kQualityGermanLow);
}

TEST(QualityInForce, ClassNamesAreOneToFifteenPrintableCharactersWithoutSpaces) {
  EXPECT_TRUE(valid_quality_name(quality_name_literal("german-low")));
  EXPECT_TRUE(valid_quality_name(quality_name_literal("x")));
  EXPECT_TRUE(valid_quality_name(quality_name_literal("fifteen-chars-x")));
  EXPECT_FALSE(valid_quality_name(quality_name_literal("")));
  EXPECT_FALSE(valid_quality_name(quality_name_literal("a b")));
  EXPECT_FALSE(valid_quality_name(quality_name_literal("tab\there")));
  QualityName full{};
  full.fill('a');  // 16 characters: no room for the NUL
  EXPECT_FALSE(valid_quality_name(full));
  QualityName after_nul = quality_name_literal("ok");
  after_nul[5] = 'x';  // bytes after the NUL must be NUL too
  EXPECT_FALSE(valid_quality_name(after_nul));
  EXPECT_EQ(builtin_quality_code("german-high"), kQualityGermanHigh);
  EXPECT_EQ(builtin_quality_code("ideal"), kQualityIdeal);
  EXPECT_EQ(builtin_quality_code("line-7-up"), -1);
}

// ---- In the monitor's tick, with the built-in map ----

namespace {

struct CurveRun {
  const CurvingMap& map = test::builtin_curving_map();
  CanMonitor m;
  test::InputFeeder in;
  can::E2eCounter tq;
  TickFrames out;
  long k = 0;

  explicit CurveRun(const MonitorSettings& s = test::default_settings()) : m(s, &map) {
    in.speed_kmh = 200.0;
    in.curvature_per_m = kCurve;  // in the curve from the start, and the same curve previewed ahead
    in.cant_mm = kCant_m * 1e3;
    in.preview_distance_m = 5000.0;
    in.preview_curvature_per_m = kCurve;
    in.preview_cant_mm = kCant_m * 1e3;
  }
  void send_quality(TrackQualityCode code) {
    m.receive(can::encode(can::TrackQuality{code, tq.next()}).frame, test::tick_ns(k));
  }
  const TickReport& tick() {
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    ++k;
    return r;
  }
  void run(long ticks) {
    for (long i = 0; i < ticks; ++i) tick();
  }
  // The curve's safe speed for a class (what the advisory reads once every wheelset is in it).
  double curve_kmh(QualityPick pick) const {
    const double bus = on_the_bus(kCurve);
    return model::mps_to_kmh(map.safe_speed_mps(bus, model::cant_angle_rad(kCant_m, bus), 0.65, 0.6, pick));
  }
  // The frames of this tick with that id.
  int count(can::MessageId id) const {
    int n = 0;
    for (int i = 0; i < out.count; ++i) n += out.frame[static_cast<unsigned>(i)].id == static_cast<std::uint32_t>(id);
    return n;
  }
  can::TrackQualityInForce quality_frame() const {
    for (int i = 0; i < out.count; ++i) {
      const can::CanFrame& f = out.frame[static_cast<unsigned>(i)];
      if (f.id != static_cast<std::uint32_t>(can::MessageId::track_quality_in_force)) continue;
      can::E2eReceiver fresh;
      can::TrackQualityInForce q;
      EXPECT_TRUE(can::decode(f, fresh, q).accepted());
      return q;
    }
    ADD_FAILURE() << "no TrackQualityInForce at tick " << k - 1;
    return {};
  }
  std::uint16_t status_flags() const {
    can::E2eReceiver fresh;
    can::DerailmentStatus s;
    EXPECT_TRUE(can::decode(out.frame[0], fresh, s).accepted());
    return s.flags;
  }
};

}  // namespace

// The geometry stays the same; only the class changes, on the bus, at tick 2000 (in the curve for
// 10 s, every wheelset in it): the advisory is german-low's curve speed up to the tick before and
// german-high's from that tick on, and the class goes out at once.
TEST(MonitorTrackQuality, ASwitchOnTheBusChangesTheAdvisoryAtTheTickItArrives) {
  CurveRun r;
  const double low = r.curve_kmh(r.map.pick(kQualityGermanLow));
  const double high = r.curve_kmh(r.map.pick(kQualityGermanHigh));
  ASSERT_LT(high, low - 10.0) << "the classes must differ in this curve for the test to show the switch";
  r.run(1999);
  const TickReport before = r.tick();
  EXPECT_EQ(before.quality, kQualityGermanLow);
  EXPECT_FALSE(before.quality_from_bus);
  EXPECT_EQ(before.safe_speed_kmh, low);
  EXPECT_EQ(before.safe_speed_source, SafeSpeedSource::under_train);
  r.send_quality(kQualityGermanHigh);
  const TickReport& at = r.tick();
  EXPECT_EQ(at.quality, kQualityGermanHigh);
  EXPECT_TRUE(at.quality_from_bus);
  EXPECT_FALSE(at.quality_not_held);
  EXPECT_STREQ(at.quality_name, "german-high");
  EXPECT_EQ(at.safe_speed_kmh, high);
  const can::TrackQualityInForce q = r.quality_frame();  // sent on the change, not a second later
  EXPECT_EQ(q.quality_class, kQualityGermanHigh);
  EXPECT_TRUE(q.from_bus);
  EXPECT_FALSE(q.not_held);
  // In force until another is received.
  r.run(400);
  EXPECT_EQ(r.m.report().safe_speed_kmh, high);
  r.send_quality(kQualityGermanLow);
  EXPECT_EQ(r.tick().safe_speed_kmh, low);
}

TEST(MonitorTrackQuality, AClassTheMapDoesNotHoldIsFlaggedCountedAndTheEnvelopeIsUsed) {
  CurveRun r;
  ASSERT_FALSE(r.map.holds(16));
  r.run(1000);
  EXPECT_EQ(r.status_flags() & monitor::status_flag::track_quality_not_held, 0);
  r.send_quality(16);
  const TickReport& t = r.tick();
  EXPECT_TRUE(t.quality_not_held);
  EXPECT_EQ(t.quality, 16);
  EXPECT_EQ(t.quality_pick, QualityPick::envelope());
  EXPECT_EQ(t.safe_speed_kmh, r.curve_kmh(QualityPick::envelope()));
  EXPECT_LE(t.safe_speed_kmh, r.curve_kmh(r.map.pick(kQualityGermanHigh)));  // the most severe held class
  EXPECT_NE(r.status_flags() & monitor::status_flag::track_quality_not_held, 0);
  EXPECT_EQ(r.m.counters().quality_not_held, 1U);
  const can::TrackQualityInForce q = r.quality_frame();
  EXPECT_TRUE(q.not_held);
  EXPECT_EQ(q.quality_class, 16);
  EXPECT_EQ(q.not_held_frames, 1U);
  // Not a class code at all: the same, counted again; the alert does not change for it.
  r.send_quality(0xFF);
  EXPECT_TRUE(r.tick().quality_not_held);
  EXPECT_EQ(r.m.counters().quality_not_held, 2U);
  // Until a held class is received.
  r.run(100);
  EXPECT_NE(r.status_flags() & monitor::status_flag::track_quality_not_held, 0);
  r.send_quality(kQualityGermanHigh);
  const TickReport& back = r.tick();
  EXPECT_FALSE(back.quality_not_held);
  EXPECT_EQ(back.safe_speed_kmh, r.curve_kmh(r.map.pick(kQualityGermanHigh)));
  EXPECT_EQ(r.status_flags() & monitor::status_flag::track_quality_not_held, 0);
  EXPECT_EQ(r.m.counters().quality_not_held, 2U);
  EXPECT_EQ(r.quality_frame().not_held_frames, 2U);
}

// Trust rules as for every input: a bad CRC or a repeated counter is rejected, counted and changes
// nothing.
TEST(MonitorTrackQuality, ARejectedFrameIsCountedAndLeavesTheClassInForce) {
  CurveRun r;
  r.run(10);
  can::CanFrame bad = can::encode(can::TrackQuality{kQualityGermanHigh, r.tq.next()}).frame;
  bad.data[0] ^= 0x01;
  r.m.receive(bad, test::tick_ns(r.k));
  const TickReport& t = r.tick();
  EXPECT_EQ(t.quality, kQualityGermanLow);
  EXPECT_FALSE(t.quality_from_bus);
  EXPECT_EQ(r.m.counters().inputs_rejected, 1U);
  EXPECT_EQ(r.m.decoder().quality_receiver().reject_count(can::RejectReason::crc_mismatch), 1U);
  EXPECT_NE(t.flags & monitor::status_flag::frames_rejected_last_second, 0);
  r.send_quality(kQualityGermanHigh);
  EXPECT_EQ(r.tick().quality, kQualityGermanHigh);
  const can::CanFrame repeated = can::encode(can::TrackQuality{kQualityIdeal, 1}).frame;  // the last counter again
  r.m.receive(repeated, test::tick_ns(r.k));
  EXPECT_EQ(r.tick().quality, kQualityGermanHigh);
  EXPECT_EQ(r.m.decoder().quality_receiver().reject_count(can::RejectReason::counter_repeated), 1U);
  EXPECT_EQ(r.m.counters().quality_not_held, 0U);
}

// TrackQualityInForce: at the first tick, every second while nothing changes, and at a change.
TEST(MonitorTrackQuality, TheClassInForceGoesOutAtTheFirstTickEverySecondAndOnAChange) {
  CurveRun r;
  r.tick();
  EXPECT_EQ(r.count(can::MessageId::track_quality_in_force), 1);
  EXPECT_EQ(r.quality_frame().quality_class, kQualityGermanLow);
  EXPECT_FALSE(r.quality_frame().from_bus);
  int sent = 0;
  for (int i = 1; i < 600; ++i) {
    r.tick();
    const int n = r.count(can::MessageId::track_quality_in_force);
    sent += n;
    EXPECT_EQ(n, i % 200 == 0 ? 1 : 0) << "tick " << i;
  }
  EXPECT_EQ(sent, 2);
  r.run(50);
  r.send_quality(kQualityGermanLow);  // the same class, now from the bus: a change of QF_FromBus
  r.tick();
  EXPECT_EQ(r.count(can::MessageId::track_quality_in_force), 1);
  EXPECT_TRUE(r.quality_frame().from_bus);
  r.send_quality(kQualityGermanLow);  // repeated: nothing changed, nothing sent
  r.tick();
  EXPECT_EQ(r.count(can::MessageId::track_quality_in_force), 0);
}

TEST(MonitorTrackQuality, TheConfiguredClassIsTheOneLookedUpBeforeTheBusNamesOne) {
  for (const char* name : {"ideal", "german-low", "german-high"}) {
    MonitorSettings s = test::default_settings();
    s.track_quality = quality_name_literal(name);
    CurveRun r(s);
    r.run(2000);
    const TickReport& t = r.m.report();
    const TrackQualityCode code = static_cast<TrackQualityCode>(builtin_quality_code(name));
    EXPECT_EQ(t.quality, code) << name;
    EXPECT_STREQ(t.quality_name, name);
    EXPECT_EQ(t.safe_speed_kmh, r.curve_kmh(r.map.pick(code))) << name;
  }
}

// The DBC's value tables of TQ_Class and QF_Class name the built-in classes as the core does
// (builtin_quality_name): a receiver reading the DBC reads the same names as the configuration.
TEST(MonitorTrackQuality, TheDbcNamesTheBuiltInClassesAsTheCoreDoes) {
  std::ifstream in(DERAIL_SOURCE_DIR "/io/derail.dbc");
  ASSERT_TRUE(in) << "io/derail.dbc";
  const std::string dbc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string table;
  for (const TrackQualityCode c : {kQualityGermanHigh, kQualityGermanLow, kQualityIdeal})
    table += std::to_string(c) + " \"" + builtin_quality_name(c) + "\" ";
  EXPECT_NE(dbc.find("VAL_ 290 TQ_Class " + table + ";"), std::string::npos) << table;
  EXPECT_NE(
      dbc.find("VAL_ 562 QF_Class " + std::to_string(kQualityUnresolved) + " \"measured, no map\" " + table + ";"),
      std::string::npos)
      << table;
}
