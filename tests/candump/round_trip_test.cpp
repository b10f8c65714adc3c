// Reading a log as candump -l writes it and writing it back gives the same bytes; formatting
// follows candump's spelling (zero-padded seconds, upper-case hex, R<len> only when not 0).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "derail/candump/line_format.hpp"
#include "derail/candump/line_parser.hpp"
#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "test_frames.hpp"

namespace derail::candump {
namespace {

// Every form the writer produces, as candump -l would log it; the zero-padded seconds first, so
// that the times never go backwards (the readers' clock rule).
constexpr std::string_view kCanonicalLog =
    "(0000000001.000000) can0 001#00\n"
    "(1579857014.345944) can0 123#DEADBEEF\n"
    "(1579857014.345990) can0 7FF#\n"
    "(1579857014.346000) can0 110#00112233445566FF\n"
    "(1579857014.346001) can0 1FFFFFFF#0102\n"
    "(1579857014.346002) can0 00000001#\n"
    "(1579857014.346003) can0 123#R\n"
    "(1579857014.346004) can0 123#R5\n"
    "(1579857014.346005) can0 12345678#R8_C\n"
    "(1579857014.346006) can0 123##1112233\n"
    "(1579857014.346007) can0 12345678##3\n"
    "(1579857014.346008) can0 20000004#0004000000000000\n"
    "(1579857014.346009) can0 20000080#\n"
    "(1579857014.346010) can0 123#1122334455667788_9\n"
    "(1579857014.346011) vcan10 210#0102030405060708\n"
    "(1579857014.346012) vcan0 123#11 R\n"
    "(1579857014.346013) vcan0 123#R T\n";

// The gap of 50 years after the first line kept as logged: a byte-for-byte copy shortens nothing.
constexpr ReadOptions kAsLogged{.max_gap_ns = INT64_MAX};

TEST(RoundTrip, CanonicalLogIsReproducedByteForByte) {
  const LoadedLog log = parse_log(kCanonicalLog, kAsLogged);
  ASSERT_TRUE(log.ok()) << log.first_error();
  ASSERT_EQ(log.frames.size(), 17u);
  const FormattedLog out = format_log(log.frames);
  ASSERT_TRUE(out.ok()) << out.error;
  EXPECT_EQ(out.text, kCanonicalLog);
}

TEST(RoundTrip, NanosecondLogIsReproducedByteForByte) {
  constexpr std::string_view text =
      "(1700000000.123456789) can0 110#0102\n"
      "(1700000000.123456790) can0 120#\n"
      "(1700000001.000000001) can0 12345678##0AA\n";
  const LoadedLog log = parse_log(text);
  ASSERT_TRUE(log.ok()) << log.first_error();
  EXPECT_EQ(log.frames[0].time_ns, 1700000000123456789);
  const FormattedLog out = format_log(log.frames, {TimestampPrecision::nanoseconds});
  EXPECT_EQ(out.text, text);
  // Written with 6 digits the fraction is truncated like a timeval, not rounded.
  const FormattedLog us = format_log(log.frames);
  EXPECT_EQ(us.text.substr(0, 20), "(1700000000.123456) ");
}

TEST(RoundTrip, ThroughFilesToo) {
  const std::string path = ::testing::TempDir() + "candump_round_trip.log";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(kCanonicalLog.data(), 1, kCanonicalLog.size(), f);
    std::fclose(f);
  }
  const LoadedLog log = load_log(path, kAsLogged);
  ASSERT_TRUE(log.ok()) << log.first_error();
  const std::string copy = path + ".copy";
  ASSERT_TRUE(write_log_atomically(copy, log.frames).ok());
  const LoadedLog again = load_log(copy, kAsLogged);
  EXPECT_EQ(again.frames, log.frames);
  const FormattedLog text = format_log(again.frames);
  EXPECT_EQ(text.text, kCanonicalLog);
  std::remove(path.c_str());
  std::remove(copy.c_str());
}

TEST(RoundTrip, NonCanonicalSpellingsNormalise) {
  // Lower case, dots, padding, R0, CRLF: read the same, written the candump -l way.
  const LoadedLog log = parse_log(
      "(1.000000)   can0 1ab#de.ad.be.ef\r\n"
      "(1.000001) can0 123#R0\n");
  ASSERT_TRUE(log.ok()) << log.first_error();
  EXPECT_EQ(format_log(log.frames).text,
            "(0000000001.000000) can0 1AB#DEADBEEF\n"
            "(0000000001.000001) can0 123#R\n");
}

TEST(RoundTrip, InvalidFramesAreNotWritten) {
  LoggedFrame f = test::data_frame(1, "can0", 0x800, {});
  char buffer[kMaxFormattedLineLength];
  EXPECT_EQ(format_line(f, TimestampPrecision::microseconds, buffer).error, FrameError::id_out_of_range);
  f.id = 0x100;
  f.time_ns = -1;
  EXPECT_EQ(check_frame(f), FrameError::negative_time);
  f.time_ns = 0;
  f.len = 9;
  EXPECT_EQ(check_frame(f), FrameError::length_out_of_range);
  f.len = 2;
  f.data[5] = 1;
  EXPECT_EQ(check_frame(f), FrameError::data_past_length);
  f.data[5] = 0;
  f.fd_flags = 1;
  EXPECT_EQ(check_frame(f), FrameError::bad_fd_flags);
  f.fd_flags = 0;
  f.raw_dlc = 9;
  EXPECT_EQ(check_frame(f), FrameError::bad_raw_dlc);
  f.raw_dlc = 0;
  f.kind = FrameKind::remote;
  f.fd = true;
  EXPECT_EQ(check_frame(f), FrameError::remote_fd);
  f.kind = FrameKind::error;
  EXPECT_EQ(check_frame(f), FrameError::error_fd);
  f.fd = false;
  f.extended = true;
  EXPECT_EQ(check_frame(f), FrameError::error_extended);
  LoggedFrame no_iface;
  EXPECT_EQ(check_frame(no_iface), FrameError::empty_interface);
  const LoggedFrame frames[] = {test::data_frame(1, "can0", 0x100, {1}), test::data_frame(2, "can0", 0x900, {})};
  EXPECT_EQ(format_log(frames).error, "frame 2: id out of range for its format");
}

TEST(RoundTrip, LongestLineFitsTheBuffer) {
  LoggedFrame f;
  f.time_ns = INT64_MAX;
  f.iface.assign("abcdefghijklmno");
  f.id = kMaxExtendedId;
  f.extended = true;
  f.fd = true;
  f.fd_flags = 0xF;
  f.len = kMaxFdDataLength;
  f.data.fill(0xFF);
  f.direction = Direction::tx;
  std::string out;
  ASSERT_EQ(append_line(f, TimestampPrecision::nanoseconds, out), FrameError::none);
  EXPECT_LE(out.size(), kMaxFormattedLineLength);
  EXPECT_EQ(out.substr(0, 32), "(9223372036.854775807) abcdefghi");
  // ...and parses back to the same frame: the parser takes the whole int64 range.
  const LineParse back = parse_line(std::string_view(out).substr(0, out.size() - 1));
  ASSERT_EQ(back.kind, LineKind::frame) << to_string(back.error);
  EXPECT_EQ(back.frame, f);
}

}  // namespace
}  // namespace derail::candump
