// The streaming reader: large files line by line, last line without '\n', CRLF, over-long
// lines and comments, errors that do not stop the stream, missing files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <string>

#include "derail/candump/log_reader.hpp"
#include "derail/candump/log_writer.hpp"
#include "test_frames.hpp"

namespace derail::candump {
namespace {

std::string temp_path(const char* name) { return ::testing::TempDir() + name; }

void write_text(const std::string& path, std::string_view text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

TEST(LogReader, StreamsALargeFile) {
  constexpr std::size_t kFrames = 200'000;
  const std::string path = temp_path("candump_large.log");
  {
    StreamingWriteOptions options;
    options.flush_every_frames = 4096;
    auto opened = StreamingLogWriter::open(path, options);
    ASSERT_TRUE(opened.ok()) << opened.error;
    for (std::size_t i = 0; i < kFrames; ++i) {
      const auto b = static_cast<std::uint8_t>(i);
      const LoggedFrame f = test::data_frame(1'600'000'000'000'000'000 + static_cast<std::int64_t>(i) * 5'000'000,
                                             "can0", static_cast<std::uint32_t>(0x110 + i % 3),
                                             {b, static_cast<std::uint8_t>(i >> 8), 0, 0, 0, 0, 0, b});
      ASSERT_TRUE(opened.writer->write(f).ok());
    }
    ASSERT_TRUE(opened.writer->close().ok());
  }
  auto opened = LogReader::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error;
  std::size_t n = 0;
  std::int64_t last = 0;
  for (ReadStep step = opened.reader->next(); step.status != ReadStatus::end; step = opened.reader->next()) {
    ASSERT_EQ(step.status, ReadStatus::frame) << step.line_error.message();
    if (n > 0) {
      ASSERT_EQ(step.frame.time_ns - last, 5'000'000);
    }
    ASSERT_EQ(step.frame.id, 0x110 + (n % 3));
    ASSERT_EQ(step.frame.data[0], static_cast<std::uint8_t>(n));
    last = step.frame.time_ns;
    ++n;
  }
  EXPECT_EQ(n, kFrames);
  EXPECT_EQ(opened.reader->lines_read(), kFrames);
  std::remove(path.c_str());
}

TEST(LogReader, LastLineWithoutNewlineAndCrLf) {
  const std::string path = temp_path("candump_crlf.log");
  write_text(path, "(1.000000) can0 123#11\r\n(2.000000) can0 124#22");
  const LoadedLog log = load_log(path);
  ASSERT_TRUE(log.ok()) << log.first_error();
  ASSERT_EQ(log.frames.size(), 2u);
  EXPECT_EQ(log.frames[1].id, 0x124u);
  EXPECT_EQ(log.frames[1].time_ns, 2'000'000'000);
  std::remove(path.c_str());
}

TEST(LogReader, ErrorsDoNotStopTheStream) {
  const std::string path = temp_path("candump_errors.log");
  std::string text = "# " + std::string(100'000, 'c') + "\n";  // a huge comment: skipped (the option)
  text += "(1.000000) can0 123#11\n";
  text += "(1.000000) can0 123#" + std::string(100'000, 'A') + "\n";  // a huge frame line
  text += "(2.000000) can0 123#1\n";
  text += "(3.000000) can0 123#33\n";
  write_text(path, text);
  ReadOptions skip;
  skip.skip_non_frame_lines = true;
  auto opened = LogReader::open(path, skip);
  ASSERT_TRUE(opened.ok());
  LogReader& r = *opened.reader;
  ReadStep s = r.next();
  ASSERT_EQ(s.status, ReadStatus::frame);
  EXPECT_EQ(s.frame.data[0], 0x11);
  s = r.next();
  ASSERT_EQ(s.status, ReadStatus::line_error);
  EXPECT_EQ(s.line_error.message(), "line 3: line longer than 512 characters");
  s = r.next();
  ASSERT_EQ(s.status, ReadStatus::line_error);
  EXPECT_EQ(s.line_error.message(), "line 4: data has odd number of hex digits");
  s = r.next();
  ASSERT_EQ(s.status, ReadStatus::frame);
  EXPECT_EQ(s.frame.data[0], 0x33);
  EXPECT_EQ(r.next().status, ReadStatus::end);
  EXPECT_EQ(r.next().status, ReadStatus::end);
  EXPECT_EQ(r.lines_read(), 5u);
  EXPECT_EQ(r.lines_ignored(), 1u);
  EXPECT_EQ(r.lines_skipped(), 1u);
  // load_log and parse_log agree, with the option and without (then the comment is line 1's error).
  for (const ReadOptions& options : {skip, ReadOptions{}}) {
    const LoadedLog a = load_log(path, options);
    const LoadedLog b = parse_log(text, options);
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.line_errors, b.line_errors);
    EXPECT_EQ(a.lines, b.lines);
    EXPECT_EQ(a.skipped_lines, b.skipped_lines);
  }
  const LoadedLog strict = load_log(path);
  ASSERT_FALSE(strict.line_errors.empty());
  EXPECT_EQ(strict.line_errors.front().line, 1u);
  EXPECT_EQ(strict.line_errors.front().error, LineError::not_a_frame);
  std::remove(path.c_str());
}

TEST(LogReader, EmptyFile) {
  const std::string path = temp_path("candump_empty.log");
  write_text(path, "");
  const LoadedLog log = load_log(path);
  EXPECT_TRUE(log.ok());
  EXPECT_TRUE(log.frames.empty());
  EXPECT_EQ(log.lines, 0u);
  std::remove(path.c_str());
}

TEST(LogReader, MissingFileIsAnError) {
  const auto opened = LogReader::open("/nonexistent/dir/x.log");
  EXPECT_FALSE(opened.ok());
  EXPECT_NE(opened.error.find("cannot open /nonexistent/dir/x.log"), std::string::npos) << opened.error;
  const LoadedLog log = load_log("/nonexistent/dir/x.log");
  EXPECT_FALSE(log.ok());
  EXPECT_EQ(log.first_error(), opened.error);
}

TEST(LogReader, DirectoryIsRefused) {
  const auto opened = LogReader::open("/");
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error, "refused /: is a directory, not a regular candump log file");
}

// The file checks (io/files) before reading: a FIFO is refused at once (never blocks), and so
// is a log others may write.
TEST(LogReader, FifoAndWritableLogAreRefused) {
  const std::string fifo = temp_path("candump_fifo.log");
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto opened = LogReader::open(fifo);
  EXPECT_FALSE(opened.ok());
  EXPECT_EQ(opened.error, "refused " + fifo + ": is a FIFO, not a regular candump log file");
  std::remove(fifo.c_str());

  const std::string path = temp_path("candump_writable.log");
  write_text(path, "(1.000000) can0 123#11\n");
  ASSERT_EQ(::chmod(path.c_str(), 0666), 0);
  const LoadedLog log = load_log(path);
  EXPECT_FALSE(log.ok());
  EXPECT_EQ(log.first_error(),
            "refused " + path + ": writable by group or others (mode 0666); remove that with chmod go-w");
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  EXPECT_TRUE(load_log(path).ok());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace derail::candump
