// The ASC lines CANalyzer writes beside python-can's (which the oracle covers): decimal base,
// relative times, trailing bit-timing fields, remote frames with and without a length, error
// frames with details, German dates, events passed over; each bad line with its reason.
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>
#include <string>

#include "derail/vector_log/asc_parser.hpp"
#include "derail/vector_log/vector_time.hpp"

namespace derail::vector_log {
namespace {

using candump::FrameKind;

constexpr std::int64_t kMs = 1'000'000;

class AscParserTest : public ::testing::Test {
 protected:
  // The dates are local time: a zone with an offset (Berlin's rule, spelt out: no tz database
  // needed), so that a date read as UTC would show.
  void SetUp() override {
    ASSERT_EQ(::setenv("TZ", "CET-1CEST,M3.5.0,M10.5.0/3", 1), 0);
    ::tzset();
  }
  void TearDown() override {
    ::unsetenv("TZ");
    ::tzset();
  }
  AscParser p;
};

std::int64_t date_ns(const char* text) {
  std::int64_t ns = 0;
  EXPECT_TRUE(parse_vector_date(text, ns)) << text;
  return ns;
}

TEST_F(AscParserTest, CanalyzerHexFileWithTrailingFieldsIsReadFrameForFrameToTheNanosecond) {
  EXPECT_EQ(p.parse("date Wed Jan 22 10:21:53.117 am 2020").kind, AscLineKind::header);
  EXPECT_EQ(p.parse("base hex  timestamps absolute").kind, AscLineKind::header);
  EXPECT_EQ(p.parse("no internal events logged").kind, AscLineKind::header);
  EXPECT_EQ(p.parse("// version 9.0.0").kind, AscLineKind::header);
  EXPECT_EQ(p.parse("Begin Triggerblock Wed Jan 22 10:21:53.117 am 2020").kind, AscLineKind::header);
  EXPECT_EQ(p.parse("   0.000000 Start of measurement").kind, AscLineKind::event);
  EXPECT_EQ(p.parse("   0.001 1  Statistic: D 0 R 0 XD 0 XR 0 E 0 O 0 B 0.00%").kind, AscLineKind::event);
  EXPECT_EQ(p.parse("   0.002 CAN 1 Status:chip status error active").kind, AscLineKind::event);
  const std::int64_t start = date_ns("Wed Jan 22 10:21:53.117 am 2020");
  const AscLine d = p.parse(
      "   1.015991 1  123             Rx   d 8 00 11 22 33 44 55 66 77  Length = 224016 "
      "BitCount = 115 ID = 291\r");
  ASSERT_EQ(d.kind, AscLineKind::frame) << to_string(d.error);
  EXPECT_EQ(d.frame.time_ns, start + 1'015'991'000);
  EXPECT_EQ(d.frame.iface.view(), "can0");
  EXPECT_EQ(d.frame.id, 0x123U);
  EXPECT_EQ(d.frame.len, 8);
  EXPECT_EQ(d.frame.data[7], 0x77);
  const AscLine x = p.parse("   2.000000001 2  1ABCDEFx        Tx   d 2 DE AD");
  ASSERT_EQ(x.kind, AscLineKind::frame);
  EXPECT_TRUE(x.frame.extended);
  EXPECT_EQ(x.frame.id, 0x1ABCDEFU);
  EXPECT_EQ(x.frame.iface.view(), "can1");
  EXPECT_EQ(x.frame.time_ns, start + 2'000'000'001);
  EXPECT_EQ(x.frame.direction, candump::Direction::tx);
  const AscLine r0 = p.parse("   3.0 1  200             Rx   r");
  const AscLine r8 = p.parse("   3.1 1  200             Rx   r 8  Length = 1000 BitCount = 47 ID = 512");
  ASSERT_EQ(r0.kind, AscLineKind::frame);
  ASSERT_EQ(r8.kind, AscLineKind::frame);
  EXPECT_EQ(r0.frame.kind, FrameKind::remote);
  EXPECT_EQ(r0.frame.len, 0);
  EXPECT_EQ(r8.frame.len, 8);
  const AscLine e = p.parse("   4.0 1  ErrorFrame ECC: 10100010");
  ASSERT_EQ(e.kind, AscLineKind::frame);
  EXPECT_EQ(e.frame.kind, FrameKind::error);
  EXPECT_EQ(p.parse("   5.0 CANFD   1 Rx        123  0 0 8  8 11 22 33 44 55 66 77 88  0 0 1000 0 0 0 0 0").kind,
            AscLineKind::event);
  EXPECT_EQ(p.parse("End TriggerBlock").kind, AscLineKind::header);
}

TEST_F(AscParserTest, DecimalBaseAndRelativeTimesAddUpLineAfterLine) {
  ASSERT_EQ(p.parse("date Mi Okt 14 22:13:20 2023").kind, AscLineKind::header);
  ASSERT_EQ(p.parse("base dec  timestamps relative").kind, AscLineKind::header);
  const std::int64_t start = date_ns("Mi Okt 14 22:13:20 2023");
  const AscLine a = p.parse("   0.500 1  291             Rx   d 3 0 17 255");
  EXPECT_EQ(p.parse("   0.250 1  Statistic: D 0").kind, AscLineKind::event);
  const AscLine b = p.parse("   0.250 1  1024x           Rx   d 12 1 2 3 4 5 6 7 8");
  ASSERT_EQ(a.kind, AscLineKind::frame);
  ASSERT_EQ(b.kind, AscLineKind::frame) << to_string(b.error);
  EXPECT_EQ(a.frame.id, 291U);
  EXPECT_EQ(a.frame.data[2], 255);
  EXPECT_EQ(a.frame.time_ns, start + 500 * kMs);
  EXPECT_EQ(b.frame.time_ns, start + 1000 * kMs);  // 0.5 + 0.25 (the event) + 0.25
  EXPECT_EQ(b.frame.id, 1024U);
  EXPECT_EQ(b.frame.len, 8);
  EXPECT_EQ(b.frame.raw_dlc, 12);
}

TEST_F(AscParserTest, GermanAnd24HourDatesAreLocalTimeAsEnglishOnes) {
  EXPECT_EQ(date_ns("Di Mär 05 14:00:00.250 2024"), date_ns("Tue Mar 05 02:00:00.250 pm 2024"));
  EXPECT_EQ(date_ns("Tue Dez 31 12:00:00 am 2024"), date_ns("Tue Dec 31 00:00:00 2024"));
  std::int64_t ns = 0;
  // Berlin is UTC+1 in winter: local midnight of 2024-01-01 is 23:00 UTC the day before.
  ASSERT_TRUE(parse_vector_date("Mon Jan 01 12:00:00.000 am 2024", ns));
  EXPECT_EQ(ns, 1'704'063'600LL * 1'000'000'000);
  EXPECT_EQ(format_vector_date(ns), "Mon Jan 01 12:00:00.000 am 2024");
}

TEST_F(AscParserTest, EachBadLineHasItsReason) {
  const struct {
    const char* line;
    AscError error;
  } cases[] = {
      {"Hello world", AscError::not_asc_line},
      {"date Tue Nov 14 25:13:20.000 2023", AscError::bad_date},
      {"base oct", AscError::bad_base},
      {"   0.00x 1  110  Rx   d 1 00", AscError::bad_time},
      {"   0.5 0  110  Rx   d 1 00", AscError::bad_channel},
      {"   0.5 1  11G  Rx   d 1 00", AscError::bad_id},
      {"   0.5 1  800  Rx   d 1 00", AscError::id_out_of_range},
      {"   0.5 1  20000000x  Rx   d 1 00", AscError::id_out_of_range},
      {"   0.5 1  110  Rx   q 1 00", AscError::bad_frame_type},
      {"   0.5 1  110  Rx   d 16 00", AscError::bad_length},
      {"   0.5 1  110  Rx   r 9", AscError::bad_length},
      {"   0.5 1  110  Rx   d 2 00 100", AscError::bad_data},
      {"   0.5 1  110  Rx   d 3 00 11", AscError::data_missing},
  };
  for (const auto& c : cases) {
    AscParser fresh;
    const AscLine r = fresh.parse(c.line);
    EXPECT_EQ(r.kind, AscLineKind::error) << c.line;
    EXPECT_EQ(r.error, c.error) << c.line << ": " << to_string(r.error);
  }
  EXPECT_EQ(p.parse(std::string(kMaxAscLineLength + 1, ' ')).error, AscError::line_too_long);
}

}  // namespace
}  // namespace derail::vector_log
