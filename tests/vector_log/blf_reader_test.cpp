// BLF files built here byte by byte, for what python-can's writer never writes (the oracle
// covers its files): CAN_MESSAGE2, 10 us stamps, version 2 object headers, a stored container,
// an object split across two containers, objects passed over, an object outside any container;
// and each fault with its byte offset.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "derail/vector_log/blf_reader.hpp"

namespace derail::vector_log {
namespace {

using Bytes = std::vector<unsigned char>;

void put(Bytes& b, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

// An object: base header, v1 (16 bytes) or v2 (24 bytes) header, body, size % 4 padding.
Bytes object(std::uint32_t type, int version, std::uint32_t flags, std::uint64_t stamp, const Bytes& body) {
  const std::uint32_t header = version == 1 ? 32 : 40;
  Bytes b = {'L', 'O', 'B', 'J'};
  put(b, header, 2);
  put(b, static_cast<std::uint64_t>(version), 2);
  put(b, header + body.size(), 4);
  put(b, type, 4);
  put(b, flags, 4);
  put(b, 0, 4);  // client index, object version (v1); timestamp status, reserved, version (v2)
  put(b, stamp, 8);
  if (version == 2) put(b, 0, 8);  // original timestamp
  b.insert(b.end(), body.begin(), body.end());
  b.resize(b.size() + (header + body.size()) % 4, 0);
  return b;
}

Bytes can_body(std::uint16_t channel, std::uint8_t flags, std::uint8_t dlc, std::uint32_t id, Bytes data) {
  Bytes b;
  put(b, channel, 2);
  b.push_back(flags);
  b.push_back(dlc);
  put(b, id, 4);
  data.resize(8, 0);
  b.insert(b.end(), data.begin(), data.end());
  return b;
}

Bytes container(const Bytes& inner, bool compress) {
  Bytes data = inner;
  if (compress) {
    uLongf n = compressBound(static_cast<uLong>(inner.size()));
    data.resize(n);
    EXPECT_EQ(::compress(data.data(), &n, inner.data(), static_cast<uLong>(inner.size())), Z_OK);
    data.resize(n);
  }
  const std::uint64_t size = 32 + data.size();
  Bytes b = {'L', 'O', 'B', 'J'};
  put(b, 16, 2);
  put(b, 1, 2);
  put(b, size, 4);
  put(b, 10, 4);
  put(b, compress ? 2 : 0, 2);
  put(b, 0, 6);
  put(b, inner.size(), 4);
  put(b, 0, 4);
  b.insert(b.end(), data.begin(), data.end());
  b.resize(b.size() + size % 4, 0);
  return b;
}

// 144-byte file header; the start 2023-11-14 22:13:20.500 (local time).
Bytes file_header() {
  Bytes b = {'L', 'O', 'G', 'G'};
  put(b, 144, 4);
  b.resize(40, 0);
  for (const std::uint64_t v : {2023, 11, 2, 14, 22, 13, 20, 500}) put(b, v, 2);
  b.resize(144, 0);
  return b;
}

class BlfReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(::setenv("TZ", "UTC", 1), 0);
    ::tzset();
  }
  void TearDown() override {
    ::unsetenv("TZ");
    ::tzset();
  }
  std::string write(const Bytes& b) {
    const std::string path = ::testing::TempDir() + "blf_reader_" + std::to_string(::getpid()) + ".blf";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<long>(b.size()));
    return path;
  }
  // Every frame, or the error that ended the read.
  std::vector<candump::LoggedFrame> read_all(const Bytes& b, std::string& error) {
    BlfReader::OpenResult opened = BlfReader::open(write(b));
    std::vector<candump::LoggedFrame> frames;
    if (!opened.ok()) {
      error = opened.error;
      return frames;
    }
    for (FrameStep s = opened.reader->next(); s.status != FrameStep::Status::end; s = opened.reader->next()) {
      if (s.status == FrameStep::Status::error) {
        error = s.error;
        break;
      }
      frames.push_back(s.frame);
    }
    return frames;
  }
};

constexpr std::int64_t kStart = 1'700'000'000'500'000'000;

Bytes sample_objects() {
  Bytes all = object(86, 1, 1, 12'345, can_body(2, 0x01, 3, 0x123, {1, 2, 3}));  // 123.45 ms, tx, can1
  const Bytes ext = object(1, 2, 2, 200'000'400, can_body(1, 0x80, 8, 0x80000000U | 0x1ABCDEF, {}));
  all.insert(all.end(), ext.begin(), ext.end());
  const Bytes fd = object(100, 1, 2, 300'000'000, Bytes(84, 0));  // CAN FD: passed over
  all.insert(all.end(), fd.begin(), fd.end());
  Bytes err_body;
  put(err_body, 1, 2);  // channel
  err_body.resize(10, 0);
  err_body.push_back(8);  // dlc
  err_body.resize(16, 0);
  put(err_body, 0x4, 4);  // id: the error class
  err_body.resize(24, 0);
  for (int i = 0; i < 8; ++i) err_body.push_back(static_cast<unsigned char>(i));
  const Bytes err = object(73, 1, 2, 400'000'000, err_body);
  all.insert(all.end(), err.begin(), err.end());
  return all;
}

TEST_F(BlfReaderTest, ObjectsOfEveryKindAcrossAZlibAndAStoredContainerAreReadWithTheirTimesAndChannels) {
  const Bytes objects = sample_objects();
  const std::size_t split = 60;  // inside the second object: it goes on in the second container
  Bytes file = file_header();
  const Bytes a = container(Bytes(objects.begin(), objects.begin() + split), true);
  const Bytes b = container(Bytes(objects.begin() + split, objects.end()), false);
  file.insert(file.end(), a.begin(), a.end());
  file.insert(file.end(), b.begin(), b.end());
  std::string error;
  const std::vector<candump::LoggedFrame> f = read_all(file, error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(f.size(), 3U);
  EXPECT_EQ(f[0].time_ns, kStart + 123'450'000);
  EXPECT_EQ(f[0].iface.view(), "can1");
  EXPECT_EQ(f[0].id, 0x123U);
  EXPECT_EQ(f[0].len, 3);
  EXPECT_EQ(f[0].data[2], 3);
  EXPECT_EQ(f[0].direction, candump::Direction::tx);
  EXPECT_EQ(f[1].time_ns, kStart + 200'000'000);  // 200 000 400 ns, to the microsecond
  EXPECT_EQ(f[1].kind, candump::FrameKind::remote);
  EXPECT_TRUE(f[1].extended);
  EXPECT_EQ(f[1].id, 0x1ABCDEFU);
  EXPECT_EQ(f[1].len, 8);
  EXPECT_EQ(f[2].kind, candump::FrameKind::error);
  EXPECT_EQ(f[2].id, 0x4U);
  EXPECT_EQ(f[2].data[7], 7);
  EXPECT_EQ(f[2].time_ns, kStart + 400'000'000);
}

TEST_F(BlfReaderTest, AnObjectOutsideAnyContainerIsRead) {
  Bytes file = file_header();
  const Bytes o = object(1, 1, 2, 5'000, can_body(1, 0, 1, 0x7FF, {0xAA}));
  file.insert(file.end(), o.begin(), o.end());
  std::string error;
  const std::vector<candump::LoggedFrame> f = read_all(file, error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].id, 0x7FFU);
  EXPECT_EQ(f[0].time_ns, kStart + 5'000);
}

TEST_F(BlfReaderTest, EachFaultNamesItsByteOffset) {
  const Bytes objects = sample_objects();
  const Bytes a = container(Bytes(objects.begin(), objects.begin() + 60), true);
  Bytes cut = file_header();
  cut.insert(cut.end(), a.begin(), a.end());  // the second object never ends
  std::string error;
  (void)read_all(cut, error);
  EXPECT_EQ(error, "byte " + std::to_string(cut.size()) + ": file ends inside an object");

  Bytes method = file_header();
  Bytes c = container(objects, false);
  c[16] = 7;  // compression method
  method.insert(method.end(), c.begin(), c.end());
  (void)read_all(method, error);
  EXPECT_EQ(error, "byte 144: unknown container compression method 7");

  Bytes garbage = file_header();
  garbage.insert(garbage.end(), {'J', 'U', 'N', 'K', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  (void)read_all(garbage, error);
  EXPECT_EQ(error, "byte 144: no object signature \"LOBJ\"");

  Bytes short_header = file_header();
  short_header.resize(100);
  (void)read_all(short_header, error);
  EXPECT_EQ(error, "byte 100: file header truncated");

  Bytes inner = object(1, 1, 3, 0, can_body(1, 0, 1, 0x100, {1}));  // unit flags 3
  Bytes flags = file_header();
  const Bytes fc = container(inner, false);
  flags.insert(flags.end(), fc.begin(), fc.end());
  (void)read_all(flags, error);
  EXPECT_EQ(error, "byte 144: object at byte 0 of the container's data: timestamp unit flags 3 (1: 10 us, 2: 1 ns)");
}

}  // namespace
}  // namespace derail::vector_log
