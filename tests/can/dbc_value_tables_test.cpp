// The value tables of io/derail.dbc (VAL_) and the codec's enums say the same: every DA_Reason
// value is named in the DBC exactly as can::label names it, the table has no other value, and
// the signal's range ends at the last reason. The DBC is read here with its own small parser.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dbc_parser.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/messages.hpp"
#include "derail/monitor/criterion.hpp"

namespace derail::can::test {
namespace {

// The VAL_ table of one signal: value -> text; empty if the DBC has none.
std::map<long, std::string> value_table(const std::string& dbc, const std::string& signal) {
  std::map<long, std::string> table;
  const std::string key = " " + signal + " ";
  for (std::size_t at = dbc.find("VAL_ "); at != std::string::npos; at = dbc.find("VAL_ ", at + 1)) {
    const std::size_t end = dbc.find(';', at);
    const std::string line = dbc.substr(at, end - at);
    const std::size_t name = line.find(key);
    if (name == std::string::npos) continue;
    std::size_t pos = name + key.size();
    while (pos < line.size()) {
      while (pos < line.size() && line[pos] == ' ') ++pos;
      const std::size_t q1 = line.find('"', pos);
      if (q1 == std::string::npos) break;
      const long value = std::stol(line.substr(pos, q1 - pos));
      const std::size_t q2 = line.find('"', q1 + 1);
      table[value] = line.substr(q1 + 1, q2 - q1 - 1);
      pos = q2 + 1;
    }
  }
  return table;
}

TEST(DbcValueTables, EveryAlertReasonIsNamedInTheDbcAsTheCodecLabelsIt) {
  const std::string dbc = read_text_file(DERAIL_DBC_PATH);
  const auto table = value_table(dbc, "DA_Reason");
  ASSERT_EQ(table.size(), monitor::kAlertReasons.size());
  for (const monitor::AlertReason r : monitor::kAlertReasons) {
    const auto it = table.find(static_cast<long>(r));
    ASSERT_NE(it, table.end()) << to_string(r);
    EXPECT_EQ(it->second, label(r)) << to_string(r);
  }
  const SignalDescriptor& s = derailment_alert::kSignals[derailment_alert::reason];
  EXPECT_EQ(s.raw_max(), static_cast<long>(monitor::kAlertReasons.back()));
  EXPECT_EQ(s.raw_min(), 0);
}

TEST(DbcValueTables, SafeSpeedSourcesAreNamedInTheDbcAsTheCodecLabelsThem) {
  const auto table = value_table(read_text_file(DERAIL_DBC_PATH), "DA_SafeSpeedSource");
  ASSERT_EQ(table.size(), monitor::kSafeSpeedSources.size());
  for (const monitor::SafeSpeedSource s : monitor::kSafeSpeedSources) {
    ASSERT_TRUE(table.count(static_cast<long>(s))) << to_string(s);
    EXPECT_EQ(table.at(static_cast<long>(s)), label(s));
  }
  EXPECT_EQ(derailment_alert::kSignals[derailment_alert::safe_speed_source].raw_max(),
            static_cast<long>(monitor::kSafeSpeedSources.back()));
}

// CA_Exceeded is a bit field: its table names each single bit as the codec labels the criterion.
TEST(DbcValueTables, EveryCriterionBitIsNamedInTheDbc) {
  const std::string dbc = read_text_file(DERAIL_DBC_PATH);
  const auto table = value_table(dbc, "CA_Exceeded");
  ASSERT_EQ(table.size(), monitor::kCriterionCount + 1);  // and 0 "none"
  EXPECT_EQ(table.at(0), "none");
  for (const monitor::Criterion c : monitor::kCriteria) {
    const long bit = monitor::criterion_bit(c);
    ASSERT_TRUE(table.count(bit)) << to_string(c);
    EXPECT_EQ(table.at(bit), label(c));
    // The signal's comment lists the bits in the same words.
    EXPECT_NE(dbc.find(std::to_string(static_cast<int>(c)) + " " + std::string(label(c))), std::string::npos)
        << "CA_Exceeded's comment should say bit " << static_cast<int>(c) << " " << label(c);
  }
  EXPECT_EQ(derailment_criteria_a::kSignals[derailment_criteria_a::exceeded].length, monitor::kCriterionCount);
}

TEST(DbcValueTables, ReasonIdentifiersAndLabelsAreDistinct) {
  for (const monitor::AlertReason a : monitor::kAlertReasons) {
    for (const monitor::AlertReason b : monitor::kAlertReasons) {
      if (a == b) continue;
      EXPECT_NE(to_string(a), to_string(b));
      EXPECT_NE(label(a), label(b));
    }
    EXPECT_NE(to_string(a), "invalid");
  }
  // Unloading and lift are different reasons, with different words.
  EXPECT_EQ(label(monitor::AlertReason::wheel_unloading), "wheel unloading");
  EXPECT_EQ(label(monitor::AlertReason::wheel_lift), "wheel lift");
  EXPECT_EQ(label(monitor::AlertReason::track_shift_force), "track-shift force");
}

}  // namespace
}  // namespace derail::can::test
