// The harness's logs in Vector's formats, without a bus: a recording written to .asc holds the
// frames the candump recording holds; a scenario's input read as .asc or .blf (load_whole_log,
// LogBlockSource) is its candump log frame for frame; a bad line fails naming the file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "derail/candump/log_reader.hpp"
#include "derail/hil/bus_recorder.hpp"
#include "derail/hil/bus_replayer.hpp"
#include "derail/hil/whole_log.hpp"
#include "derail/vector_log/asc_writer.hpp"

namespace derail::hil {
namespace {

constexpr std::int64_t kLogT0 = 1'700'000'000'000'137'000;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "vector_log_files_" + std::to_string(::getpid()) + "_" + name;
}

// Direction aside: a candump log has none, an ASC line always says Rx or Tx.
std::vector<candump::LoggedFrame> without_direction(std::vector<candump::LoggedFrame> frames) {
  for (candump::LoggedFrame& f : frames) f.direction = candump::Direction::unspecified;
  return frames;
}

TEST(VectorLogFiles, RecordingToAscHoldsTheFramesOfTheCandumpRecording) {
  const ReplayTimeBase base{0, 5'000'000'000, kLogT0};
  std::vector<socketcan::RawFrame> raw(4);
  raw[0] = {0x210, 8, {1, 2, 3, 4, 5, 6, 7, 8}, 5'000'000'000 + 137'000, false};
  raw[1] = {0x1ABCDEF0 | socketcan::kExtendedIdFlag, 2, {0xDE, 0xAD}, 5'001'000'000, false};
  raw[2] = {0x7FF | socketcan::kRemoteFlag, 4, {}, 5'002'000'001, false};
  raw[3] = {0x121, 0, {}, 5'003'000'999, false};
  candump::InterfaceName iface;
  ASSERT_TRUE(iface.assign("can0"));
  std::vector<std::vector<candump::LoggedFrame>> read;
  for (const std::string ext : {".log", ".asc"}) {
    RecordWriter::OpenResult w = RecordWriter::create(temp("rec" + ext), base, iface);
    ASSERT_TRUE(w.ok()) << w.error;
    w.writer->take(raw);
    ASSERT_EQ(w.writer->commit(), "");
    EXPECT_EQ(w.writer->frames_written(), 4U);
    const WholeLog log = load_whole_log(temp("rec" + ext), 100, "recording");
    ASSERT_TRUE(log.ok()) << log.error;
    read.push_back(without_direction(log.frames));
  }
  ASSERT_EQ(read[0].size(), 4U);
  EXPECT_EQ(read[1], read[0]);  // times to the microsecond, as the candump recording truncates them
}

TEST(VectorLogFiles, ScenarioInputAsAscStreamsAsItsCandumpLog) {
  const std::string in = std::string(DERAIL_SOURCE_DIR) + "/hil/scenarios/curve_6000_150.in.log";
  const candump::LoadedLog log = candump::load_log(in);
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(vector_log::write_asc_atomically(temp("in.asc"), log.frames), "");
  std::vector<std::vector<candump::LoggedFrame>> streamed;
  std::vector<LogSpan> spans;
  for (const std::string& path : {in, temp("in.asc")}) {
    LogBlockSource::OpenResult opened = LogBlockSource::open(path);
    ASSERT_TRUE(opened.ok()) << opened.error;
    LogSpan span;
    ASSERT_TRUE(opened.source->scan(span)) << opened.source->error();
    spans.push_back(span);
    std::vector<candump::LoggedFrame> frames, block(1000);
    for (std::size_t n = 0; (n = opened.source->read_block(block)) > 0;)
      frames.insert(frames.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(n));
    streamed.push_back(without_direction(frames));
  }
  EXPECT_EQ(spans[1].frames, spans[0].frames);
  EXPECT_EQ(spans[1].first_ns, spans[0].first_ns);
  EXPECT_EQ(spans[1].last_ns, spans[0].last_ns);
  EXPECT_EQ(spans[1].iface, spans[0].iface);
  EXPECT_EQ(streamed[1], streamed[0]);
  EXPECT_EQ(streamed[0].size(), log.frames.size());
}

TEST(VectorLogFiles, BadAscLineFailsNamingTheFileAndLine) {
  const std::string path = temp("bad.asc");
  std::ofstream(path) << "date Tue Nov 14 10:13:20.000 pm 2023\nbase hex  timestamps absolute\n"
                         "Begin Triggerblock Tue Nov 14 10:13:20.000 pm 2023\n"
                         "   0.000137 1  110             Rx   d 8 00 11 22 33 44 55 66 77\n"
                         "   0.001137 1  110             Rx   d 8 00 11 2G 33 44 55 66 77\n";
  const WholeLog log = load_whole_log(path, 100, "scenario input");
  EXPECT_EQ(log.error, path + ": line 5: data byte is not a number 0..255 in the file's base");
  EXPECT_TRUE(log.frames.empty());
  LogBlockSource::OpenResult opened = LogBlockSource::open(path);
  ASSERT_TRUE(opened.ok());
  LogSpan span;
  EXPECT_FALSE(opened.source->scan(span));
  EXPECT_EQ(opened.source->error(), "line 5: data byte is not a number 0..255 in the file's base");
}

}  // namespace
}  // namespace derail::hil
