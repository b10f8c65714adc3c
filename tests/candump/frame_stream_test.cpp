// FrameStream: the one line splitter and parser of every reader (the host's LogReader, the
// Cortex-M7 image's semihosting source). Whatever the chunks its source delivers, it gives the same
// frames, errors, line numbers and ignored-line count as reading the text whole.
#include "derail/candump/frame_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"

namespace derail::candump {
namespace {

// Hands out the text at most `chunk` bytes a call (fewer than the stream asks for, as a slow file
// or a semihosting read may), optionally failing after `fail_after` bytes.
class ChunkSource final : public ByteSource {
 public:
  ChunkSource(std::string text, std::size_t chunk, std::size_t fail_after = std::string::npos)
      : text_(std::move(text)), chunk_(chunk), fail_after_(fail_after) {}
  std::ptrdiff_t read(char* out, std::size_t capacity) override {
    if (pos_ >= fail_after_) return -1;
    const std::size_t n = std::min({capacity, chunk_, text_.size() - pos_});
    std::memcpy(out, text_.data() + pos_, n);
    pos_ += n;
    return static_cast<std::ptrdiff_t>(n);
  }

 private:
  std::string text_;
  std::size_t chunk_, fail_after_, pos_ = 0;
};

struct Seen {
  std::vector<LoggedFrame> frames;
  std::vector<std::pair<std::size_t, LineError>> errors;
  std::size_t ignored = 0;
  StreamStatus last = StreamStatus::end;
};

Seen read_all(ByteSource& source, std::size_t buffer_size, bool skip_non_frame_lines = false) {
  std::vector<char> buffer(buffer_size);
  FrameStream s(source, buffer.data(), buffer.size(), ReadOptions{skip_non_frame_lines});
  Seen seen;
  for (;;) {
    const StreamStep step = s.next();
    if (step.status == StreamStatus::frame)
      seen.frames.push_back(step.frame);
    else if (step.status == StreamStatus::line_error)
      seen.errors.emplace_back(step.line, step.error);
    else {
      seen.last = step.status;
      break;
    }
  }
  seen.ignored = s.lines_ignored();
  return seen;
}

// Two non-frame lines (errors, or skipped with the option), a blank line (always passed over).
std::string sample_log() {
  std::string t = "# a line that is not a frame\n\n(1700000000.000100) can0 110#0102030405060708\n";
  t += "(1700000000.000200) can0 120#DEADBEEF\r\n";
  t += "(1700000000.000300) can0 12#00\n";                       // id length: an error, the stream goes on
  t += "(1700000000.000400) vcan1 20000040#0000000000000000\n";  // error frame
  t += "(" + std::string(600, '1') + ") can0 110#00\n";          // longer than 512: too long
  t += "#" + std::string(2000, 'x') + "\n";                      // a long non-frame line
  t += "(1700000000.000500) can0 121##1AABB\n";                  // CAN FD
  t += "(1700000000.000600) can0 110#11";                        // last line without '\n'
  return t;
}

TEST(FrameStream, AnyChunkingGivesWhatTheWholeTextGives) {
  const std::string text = sample_log();
  for (const bool skip : {false, true}) {
    const LoadedLog whole = parse_log(text, ReadOptions{skip});
    ASSERT_EQ(whole.frames.size(), 5U);
    ASSERT_EQ(whole.line_errors.size(), skip ? 2U : 4U);
    EXPECT_EQ(whole.skipped_lines, skip ? 2U : 0U);
    for (const std::size_t chunk : {1U, 2U, 3U, 7U, 64U, 511U, 512U, 513U, 4096U}) {
      for (const std::size_t buffer : {1U, 5U, 64U, 4096U}) {
        ChunkSource source(text, chunk);
        const Seen seen = read_all(source, buffer, skip);
        EXPECT_EQ(seen.last, StreamStatus::end);
        EXPECT_EQ(seen.frames, whole.frames) << "chunk " << chunk << " buffer " << buffer;
        ASSERT_EQ(seen.errors.size(), whole.line_errors.size());
        for (std::size_t i = 0; i < seen.errors.size(); ++i) {
          EXPECT_EQ(seen.errors[i].first, whole.line_errors[i].line);
          EXPECT_EQ(seen.errors[i].second, whole.line_errors[i].error);
        }
        EXPECT_EQ(seen.errors[skip ? 1 : 2].second, LineError::line_too_long);
        EXPECT_EQ(seen.ignored, whole.ignored_lines);
      }
    }
  }
}

TEST(FrameStream, AReadErrorEndsTheStreamAsAnIoError) {
  // The non-frame line (29 bytes), a blank line and the first frame's line (46) are read; the second frame's line is
  // cut by the failure at byte 80.
  ChunkSource source(sample_log(), 16, 80);
  const Seen seen = read_all(source, 64);
  EXPECT_EQ(seen.last, StreamStatus::io_error);
  EXPECT_EQ(seen.frames.size(), 1U);
}

TEST(FrameStream, EmptySource) {
  ChunkSource source("", 16);
  const Seen seen = read_all(source, 64);
  EXPECT_EQ(seen.last, StreamStatus::end);
  EXPECT_TRUE(seen.frames.empty());
}

}  // namespace
}  // namespace derail::candump
