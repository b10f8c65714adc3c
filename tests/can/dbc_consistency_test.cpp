// io/derail.dbc and the codec's table (frame_set.hpp) must describe the same frames. The test
// parses the DBC and compares every message and signal with kFrameSet; the mutation tests show
// that the comparison does fail on a drift.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "dbc_parser.hpp"
#include "derail/can/frame_set.hpp"
#include "derail/can/messages.hpp"

namespace derail::can::test {
namespace {

std::string dbc_text() { return read_text_file(DERAIL_DBC_PATH); }

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(DbcConsistency, DbcFileMatchesTheCodecTable) {
  const std::string text = dbc_text();
  ASSERT_FALSE(text.empty()) << "cannot read " << DERAIL_DBC_PATH;
  const DbcFile dbc = parse_dbc(text);
  EXPECT_EQ(dbc.messages.size(), kMessageCount);
  EXPECT_EQ(dbc.nodes, (std::vector<std::string>{"Train", "DerailMonitor", "DerailMonitorA", "DerailMonitorB"}));
  const std::vector<std::string> diffs = compare_with_frame_set(dbc);
  EXPECT_TRUE(diffs.empty()) << join(diffs);
}

TEST(DbcConsistency, HeaderIsPresent) {
  const std::string text = dbc_text();
  EXPECT_EQ(text.rfind("VERSION ", 0), 0U);
  EXPECT_NE(text.find("\nNS_ :"), std::string::npos);
  EXPECT_NE(text.find("\nBS_:"), std::string::npos);
  EXPECT_NE(text.find("BA_DEF_ BO_ \"E2EDataId\" INT 0 255;"), std::string::npos);
}

// The value table `VAL_ <id> <signal> <n> "<name>" ... ;` of a signal, or empty.
std::map<int, std::string> value_table(const std::string& text, const std::string& id_and_signal) {
  std::map<int, std::string> values;
  const std::string key = "VAL_ " + id_and_signal + " ";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return values;
  std::size_t pos = at + key.size();
  const std::size_t end = text.find(';', pos);
  while (pos < end) {
    const std::size_t opening = text.find('"', pos);
    if (opening >= end) break;
    const std::size_t closing = text.find('"', opening + 1);
    values[std::stoi(text.substr(pos, opening - pos))] = text.substr(opening + 1, closing - opening - 1);
    pos = closing + 1;
  }
  return values;
}

// MH_Fault's value table names each MonitorFault as the codec's label() does.
TEST(DbcConsistency, FaultValueTableMatchesTheCodec) {
  const std::map<int, std::string> dbc = value_table(dbc_text(), "560 MH_Fault");
  std::map<int, std::string> codec;
  for (const monitor::MonitorFault f :
       {monitor::MonitorFault::none, monitor::MonitorFault::curving_map_rejected,
        monitor::MonitorFault::configuration_rejected, monitor::MonitorFault::channel_disagreement,
        monitor::MonitorFault::tick_deadline_missed})
    codec[static_cast<int>(f)] = std::string(label(f));
  EXPECT_EQ(dbc, codec);
}

// Replaces the first occurrence of `from` and checks the comparison then reports a difference.
void expect_drift_detected(const std::string& from, const std::string& to) {
  std::string text = dbc_text();
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  EXPECT_FALSE(compare_with_frame_set(parse_dbc(text)).empty()) << "undetected: " << to;
}

TEST(DbcConsistency, DriftIsDetected) {
  expect_drift_detected("WA_Dq1R : 28|12@1-", "WA_Dq1R : 27|12@1-");  // start bit
  expect_drift_detected("WA_Dq1R : 28|12@1-", "WA_Dq1R : 28|11@1-");  // length
  expect_drift_detected("WA_Dq1R : 28|12@1-", "WA_Dq1R : 28|12@1+");  // signedness
  expect_drift_detected("WA_Dq1R : 28|12@1-", "WA_Dq1R : 28|12@0-");  // byte order
  expect_drift_detected("(0.01,0) [0|655.35] \"km/h\" DerailMonitor",
                        "(0.02,0) [0|655.35] \"km/h\" DerailMonitor");            // factor
  expect_drift_detected("[0|3] \"\" Train", "[0|4] \"\" Train");                  // range
  expect_drift_detected("BO_ 560 MonitorHealth: 8", "BO_ 560 MonitorHealth: 7");  // DLC
  expect_drift_detected("BO_ 560 MonitorHealth", "BO_ 561 MonitorHealth");        // id
  expect_drift_detected("BA_ \"E2EDataId\" BO_ 272 16;", "BA_ \"E2EDataId\" BO_ 272 17;");
  expect_drift_detected(" SG_ VM_Valid : 48|1@1+ (1,0) [0|1] \"\" DerailMonitor\n", "");
  expect_drift_detected("\"m/s2\"", "\"m/s^2\"");  // unit
  expect_drift_detected("BO_ 580 ChannelCheckTickB: 8 DerailMonitorB",
                        "BO_ 580 ChannelCheckTickB: 8 DerailMonitorA");  // sender
  expect_drift_detected("KTB_Tick : 32|32@1+", "KTB_Tick : 32|31@1+");
  expect_drift_detected("BA_ \"E2EDataId\" BO_ 578 194;", "BA_ \"E2EDataId\" BO_ 578 198;");
}

// A paired channel's record frames: each channel sends only its own three ids (no two nodes send one id), and no
// two messages share an E2E Data ID (a frame at a wrong id then fails its CRC).
TEST(DbcConsistency, EachChannelSendsItsOwnCheckFramesAndNoDataIdIsShared) {
  for (std::size_t role = 0; role < kChannelCheckMessages.size(); ++role) {
    for (const MessageId id : kChannelCheckMessages[role]) {
      const MessageDescriptor* m = find_message(static_cast<std::uint32_t>(id));
      ASSERT_NE(m, nullptr);
      EXPECT_EQ(m->sender, role == 0 ? "DerailMonitorA" : "DerailMonitorB") << m->name;
      EXPECT_FALSE(is_input_message(m->id)) << m->name;
    }
  }
  for (std::size_t i = 0; i < kFrameSet.size(); ++i)
    for (std::size_t j = i + 1; j < kFrameSet.size(); ++j)
      EXPECT_NE(kFrameSet[i].e2e_data_id, kFrameSet[j].e2e_data_id) << kFrameSet[i].name << " " << kFrameSet[j].name;
}

}  // namespace
}  // namespace derail::can::test
