// Publish/subscribe of derail_track_input between two processes over the loopback interface
// (io/idl/derail.idl): samples arrive, and the publisher's end (clean exit or SIGKILL) is detected as
// input lost.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <string>

#include "dds_test_support.hpp"
#include "derail/dds/domain.hpp"
#include "derail/dds/participant.hpp"
#include "derail/dds/reader.hpp"

extern char** environ;

namespace derail::dds {
namespace {

using std::chrono::milliseconds;

class Publisher {
 public:
  Publisher(std::uint32_t domain_id, const std::string& tag, int period_ms, int count) {
    const std::string id = std::to_string(domain_id);
    const std::string period = std::to_string(period_ms);
    const std::string n = std::to_string(count);
    char* argv[] = {const_cast<char*>(DERAIL_DDS_TEST_PUBLISHER),
                    const_cast<char*>(id.c_str()),
                    const_cast<char*>(tag.c_str()),
                    const_cast<char*>(period.c_str()),
                    const_cast<char*>(n.c_str()),
                    nullptr};
    if (posix_spawn(&pid_, DERAIL_DDS_TEST_PUBLISHER, nullptr, nullptr, argv, environ) != 0) pid_ = 0;
  }
  ~Publisher() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      wait_exit();
    }
  }
  bool started() const { return pid_ > 0; }
  void kill_hard() { kill(pid_, SIGKILL); }
  // Non-blocking: true once the process has ended; `code` as for wait_exit.
  bool exited(int& code) {
    if (pid_ <= 0) return true;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
    pid_ = 0;
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return true;
  }
  // Exit status, or -1 when killed / not started.
  int wait_exit() {
    if (pid_ <= 0) return -1;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = 0;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = 0;
};

class TwoProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = test::test_discovery_tag(::testing::UnitTest::GetInstance()->current_test_info()->name());
    ASSERT_EQ(domain_.open(id_, loopback_domain_config_xml(id_, tag_)), DdsStatus::ok);
    ASSERT_EQ(participant_.open(domain_), DdsStatus::ok);
    ASSERT_EQ(reader_.open(participant_), DdsStatus::ok);
  }

  // Drains the reader; checks the samples count up from the first one seen.
  std::size_t drain() {
    std::array<TrackInput, 16> got{};
    const TakeResult r = reader_.take(got);
    for (std::size_t i = 0; i < r.count; ++i) {
      // In order always; without gaps once matched (seen once in CI: the second sample lost while
      // discovery completed, a late-joiner effect of volatile durability, not a transport fault).
      if (received_ > 0) {
        EXPECT_GT(got[i].sequence_number, last_sequence_);
      }
      if (received_ > 4) {
        EXPECT_EQ(got[i].sequence_number, last_sequence_ + 1);
      }
      EXPECT_EQ(got[i].speed_kmh, 0.5 * got[i].sequence_number);
      EXPECT_EQ(got[i].accel_mps2, 0.25);
      EXPECT_TRUE(got[i].speed_valid);
      EXPECT_EQ(got[i].curvature_per_m, 1.0 / 600.0);
      EXPECT_TRUE(got[i].geometry_valid);
      EXPECT_EQ(got[i].preview_distance_m, 800.0);
      EXPECT_TRUE(got[i].preview_valid);
      last_sequence_ = got[i].sequence_number;
      ++received_;
    }
    return r.count;
  }

  const std::uint32_t id_ = test::test_domain_id();
  std::string tag_;
  Domain domain_;
  Participant participant_;
  Reader<TrackInput> reader_;
  std::size_t received_ = 0;
  std::uint32_t last_sequence_ = 0;
};

TEST_F(TwoProcess, SamplesArriveAndACleanExitIsWriterLost) {
  Publisher publisher(id_, tag_, 10, 100);  // 1 s of 100 Hz
  ASSERT_TRUE(publisher.started());
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return received_ >= 20;
      },
      milliseconds(8000)));
  EXPECT_EQ(reader_.input_state(), InputState::ok);
  // Keep draining while it finishes: KEEP_LAST 8 overwrites what is not taken in time.
  int exit_code = -1;
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return publisher.exited(exit_code);
      },
      milliseconds(5000)));
  EXPECT_EQ(exit_code, 0);
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return reader_.counters().writers_lost == 1;
      },
      milliseconds(3000)));
  EXPECT_EQ(last_sequence_, 99U);  // reliable: the last sample made it before the writer left
  EXPECT_EQ(reader_.input_state(), InputState::no_writer);
}

TEST_F(TwoProcess, KilledPublisherIsDeadlineMissedThenLivelinessLost) {
  Publisher publisher(id_, tag_, 10, 0);
  ASSERT_TRUE(publisher.started());
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return received_ >= 20;
      },
      milliseconds(8000)));
  EXPECT_EQ(reader_.input_state(), InputState::ok);
  const std::uint32_t missed_before = reader_.counters().deadline_missed;

  const auto killed = std::chrono::steady_clock::now();
  publisher.kill_hard();
  EXPECT_EQ(publisher.wait_exit(), -1);
  ASSERT_TRUE(test::wait_until(
      [&] {
        drain();
        return reader_.counters().deadline_missed > missed_before;
      },
      milliseconds(2000)));
  EXPECT_LT(std::chrono::steady_clock::now() - killed, milliseconds(600));  // deadline 100 ms
  EXPECT_TRUE(is_input_lost(reader_.input_state()));

  // No goodbye from a killed process: the writer's 1 s liveliness lease has to expire.
  ASSERT_TRUE(test::wait_until([&] { return reader_.counters().writers_lost == 1; }, milliseconds(12000)));
  const auto lost_after = std::chrono::steady_clock::now() - killed;
  RecordProperty("liveliness_lost_after_ms",
                 static_cast<int>(std::chrono::duration_cast<milliseconds>(lost_after).count()));
  EXPECT_EQ(reader_.input_state(), InputState::no_writer);
}

}  // namespace
}  // namespace derail::dds
