// CRC-8H2F: the catalogue check value and the AUTOSAR SWS CRC Library example vectors
// (the same values python3-crccheck's Crc8Autosar gives).
#include "derail/can/crc8_h2f.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "derail/can/can_frame.hpp"
#include "derail/can/frame_codec.hpp"

namespace derail::can {
namespace {

std::uint8_t crc_of(std::string_view text) {
  std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return crc8_h2f(bytes);
}

TEST(Crc8H2f, CheckValueOf123456789IsDF) {
  EXPECT_EQ(crc_of("123456789"), 0xDF);
  static_assert(crc8_h2f(std::array<std::uint8_t, 9>{'1', '2', '3', '4', '5', '6', '7', '8', '9'}) == 0xDF);
}

struct Vector {
  std::vector<std::uint8_t> data;
  std::uint8_t crc;
};

TEST(Crc8H2f, AutosarExampleVectors) {
  const std::vector<Vector> vectors = {
      {{0x00, 0x00, 0x00, 0x00}, 0x12},
      {{0xF2, 0x01, 0x83}, 0xC2},
      {{0x0F, 0xAA, 0x00, 0x55}, 0xC6},
      {{0x00, 0xFF, 0x55, 0x11}, 0x77},
      {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 0x11},
      {{0x92, 0x6B, 0x55}, 0x33},
      {{0xFF, 0xFF, 0xFF, 0xFF}, 0x6C},
  };
  for (const Vector& v : vectors) {
    EXPECT_EQ(crc8_h2f(v.data), v.crc);
  }
}

TEST(Crc8H2f, WrongValueIsDetected) {
  // Guards against a test that cannot fail: a J1850 CRC (Profile 1) would give 0x4B.
  EXPECT_NE(crc_of("123456789"), 0x4B);
  EXPECT_NE(crc_of("123456780"), 0xDF);
}

TEST(Crc8H2f, PiecewiseEqualsWhole) {
  const std::array<std::uint8_t, 4> a{0x0F, 0xAA, 0x00, 0x55};
  std::uint8_t reg = crc8_h2f_update(kCrc8H2fInit, std::span(a).first(2));
  reg = crc8_h2f_update(reg, std::span(a).subspan(2));
  EXPECT_EQ(static_cast<std::uint8_t>(reg ^ kCrc8H2fXorOut), 0xC6);
}

TEST(E2eCrc, CoversBytesOneToSevenThenDataId) {
  CanFrame frame{.id = 0x110, .dlc = 8, .data = {0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07}};
  const std::array<std::uint8_t, 8> expected_input{0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x10};
  EXPECT_EQ(e2e_crc(frame, 0x10), crc8_h2f(expected_input));
  // Byte 0 does not take part; the Data ID does.
  const std::uint8_t crc = e2e_crc(frame, 0x10);
  frame.data[0] = 0xAB;
  EXPECT_EQ(e2e_crc(frame, 0x10), crc);
  EXPECT_NE(e2e_crc(frame, 0x11), crc);
}

}  // namespace
}  // namespace derail::can
