// Every accepted line form, field by field.
#include <gtest/gtest.h>

#include "derail/candump/line_parser.hpp"

namespace derail::candump {
namespace {

LoggedFrame parse_ok(std::string_view line) {
  const LineParse r = parse_line(line);
  EXPECT_EQ(r.kind, LineKind::frame) << line << ": " << to_string(r.error);
  return r.frame;
}

TEST(LineParser, StandardDataFrame) {
  const LoggedFrame f = parse_ok("(1579857014.345944) can0 123#DEADBEEF");
  EXPECT_EQ(f.time_ns, 1579857014345944000);
  EXPECT_EQ(f.iface.view(), "can0");
  EXPECT_EQ(f.kind, FrameKind::data);
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_FALSE(f.extended);
  EXPECT_FALSE(f.fd);
  ASSERT_EQ(f.len, 4);
  EXPECT_EQ(f.data[0], 0xDE);
  EXPECT_EQ(f.data[3], 0xEF);
  EXPECT_EQ(f.data[4], 0);
  EXPECT_EQ(f.direction, Direction::unspecified);
  EXPECT_EQ(socketcan_id(f), 0x123u);
}

TEST(LineParser, NineDecimalTimestampIsExact) {
  // 1.6e18 ns is beyond a double's 53-bit mantissa: only integer parsing keeps the last digit.
  EXPECT_EQ(parse_ok("(1700000000.123456789) vcan0 110#").time_ns, 1700000000123456789);
  EXPECT_EQ(parse_ok("(0000000000.000000001) vcan0 110#").time_ns, 1);
  EXPECT_EQ(parse_ok("(9223372036.854775807) vcan0 110#").time_ns, INT64_MAX);
}

TEST(LineParser, EmptyAndFullClassicData) {
  EXPECT_EQ(parse_ok("(1.000000) can0 7FF#").len, 0);
  const LoggedFrame f = parse_ok("(1.000000) can0 7ff#0011223344556677");
  EXPECT_EQ(f.id, 0x7FFu);
  ASSERT_EQ(f.len, 8);
  EXPECT_EQ(f.data[7], 0x77);
}

TEST(LineParser, LowerCaseAndDotSeparatedData) {
  const LoggedFrame a = parse_ok("(1.000000) can0 123#11.22.33.44.55.66.77.88");
  const LoggedFrame b = parse_ok("(1.000000) can0 123#11.2233.44556677.88");
  const LoggedFrame c = parse_ok("(1.000000) can0 123#1122334455667788");
  const LoggedFrame d = parse_ok("(1.000000) can0 123#aabbcc");
  EXPECT_EQ(a, c);
  EXPECT_EQ(b, c);
  EXPECT_EQ(d.data[0], 0xAA);
  EXPECT_EQ(d.len, 3);
}

TEST(LineParser, ExtendedId) {
  const LoggedFrame f = parse_ok("(1.000000) can1 1FFFFFFF#01");
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, 0x1FFFFFFFu);
  EXPECT_EQ(socketcan_id(f), 0x9FFFFFFFu);
  // An 8-digit id with a small value is still extended.
  const LoggedFrame g = parse_ok("(1.000000) can1 00000123#");
  EXPECT_TRUE(g.extended);
  EXPECT_EQ(g.id, 0x123u);
}

TEST(LineParser, RemoteFrames) {
  const LoggedFrame r = parse_ok("(1.000000) can0 123#R");
  EXPECT_EQ(r.kind, FrameKind::remote);
  EXPECT_EQ(r.len, 0);
  EXPECT_EQ(socketcan_id(r), 0x40000123u);
  EXPECT_EQ(parse_ok("(1.000000) can0 123#r").kind, FrameKind::remote);
  EXPECT_EQ(parse_ok("(1.000000) can0 123#R0").len, 0);
  EXPECT_EQ(parse_ok("(1.000000) can0 123#R7").len, 7);
  const LoggedFrame e = parse_ok("(1.000000) can0 12345678#R3");
  EXPECT_TRUE(e.extended);
  EXPECT_EQ(e.len, 3);
  const LoggedFrame raw = parse_ok("(1.000000) can0 123#R8_F");
  EXPECT_EQ(raw.len, 8);
  EXPECT_EQ(raw.raw_dlc, 15);
}

TEST(LineParser, CanFdFrames) {
  const LoggedFrame f = parse_ok("(1.000000) can0 123##1112233");
  EXPECT_TRUE(f.fd);
  EXPECT_EQ(f.fd_flags, kCanFdBrs);
  EXPECT_EQ(f.len, 3);
  EXPECT_EQ(f.data[0], 0x11);
  const LoggedFrame empty = parse_ok("(1.000000) can0 123##3");
  EXPECT_EQ(empty.fd_flags, kCanFdBrs | kCanFdEsi);
  EXPECT_EQ(empty.len, 0);
  std::string line = "(1.000000) can0 12345678##0";
  for (int i = 0; i < 64; ++i) line += "A5";
  const LoggedFrame full = parse_ok(line);
  EXPECT_TRUE(full.extended);
  EXPECT_EQ(full.len, 64);
  EXPECT_EQ(full.data[63], 0xA5);
}

TEST(LineParser, ErrorFrames) {
  const LoggedFrame f = parse_ok("(1.000000) can0 20000004#0004000000000000");
  EXPECT_EQ(f.kind, FrameKind::error);
  EXPECT_FALSE(f.extended);
  EXPECT_EQ(f.id, 0x4u);  // CAN_ERR_CRTL
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(f.data[1], 0x04);  // CAN_ERR_CRTL_RX_PASSIVE
  EXPECT_EQ(socketcan_id(f), 0x20000004u);
  EXPECT_EQ(parse_ok("(1.000000) can0 20000080#").kind, FrameKind::error);  // python-can's bus error
}

TEST(LineParser, RawDlcAfterEightBytes) {
  const LoggedFrame f = parse_ok("(1.000000) can0 123#1122334455667788_9");
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(f.raw_dlc, 9);
}

TEST(LineParser, DirectionAndBlanks) {
  EXPECT_EQ(parse_ok("(1.000000) vcan0 123#11 R").direction, Direction::rx);
  EXPECT_EQ(parse_ok("(1.000000) vcan0 123#11 T").direction, Direction::tx);
  EXPECT_EQ(parse_ok("(1.000000) vcan0 123#11 t").direction, Direction::tx);
  // candump pads interface names when it dumps several; tabs, CR and trailing blanks pass.
  const LoggedFrame f = parse_ok("(1.000000)   can0\t123#11  \r");
  EXPECT_EQ(f.iface.view(), "can0");
  EXPECT_EQ(f.len, 1);
  EXPECT_EQ(parse_ok("(1.000000) abcdefghijklmno 123#").iface.view(), "abcdefghijklmno");
}

TEST(LineParser, NonFrameLinesAreIgnored) {
  for (std::string_view line :
       {"", "   ", "\r", "# comment", " (1.000000) can0 123#11", "can0 123#11", "**** log started ****"}) {
    const LineParse r = parse_line(line);
    EXPECT_EQ(r.kind, LineKind::ignored) << line;
    EXPECT_EQ(r.error, LineError::none);
  }
}

}  // namespace
}  // namespace derail::candump
