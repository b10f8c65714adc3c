// The progress line of the long commands (tools/progress.hpp): its text for given done/total/
// elapsed, at most four in-place updates a second however fast the work reports from however many
// threads, a line per update in the lines style, and nothing at all when disabled.
#include "derail/tools/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>
#include <vector>

using namespace derail::tools;

namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

std::size_t count_of(const std::string& s, char c) {
  std::size_t n = 0;
  for (const char x : s) n += x == c ? 1 : 0;
  return n;
}

}  // namespace

TEST(Progress, TextSaysDoneTotalPercentElapsedAndTheTimeLeftAtTheMeanRate) {
  // 14 s for 12 cases: 28 more at 1.167 s each is 32.7 s, shown rounded to the second.
  EXPECT_EQ(progress_text("derail sweep", 12, 40, 14.0), "derail sweep: 12/40 (30 %), 0:14 elapsed, about 0:33 left");
  EXPECT_EQ(progress_text("derail sweep", 0, 40, 0.4),
            "derail sweep: 0/40 (0 %), 0:00 elapsed, estimating the time left");
  EXPECT_EQ(progress_text("x", 40, 40, 61.0), "x: 40/40 (100 %), 1:01 elapsed, done");
  EXPECT_EQ(progress_text("x", 1, 3, 1862.5), "x: 1/3 (33 %), 31:03 elapsed, about 1:02:05 left");
  EXPECT_EQ(progress_text("x", 7, 5, 1.0), "x: 5/5 (100 %), 0:01 elapsed, done");  // never past the total
}

TEST(Progress, ClockTextMinutesThenHoursAndNothingNegative) {
  EXPECT_EQ(clock_text(0.0), "0:00");
  EXPECT_EQ(clock_text(59.4), "0:59");
  EXPECT_EQ(clock_text(3599.4), "59:59");
  EXPECT_EQ(clock_text(3600.0), "1:00:00");
  EXPECT_EQ(clock_text(-5.0), "0:00");
  EXPECT_EQ(clock_text(std::numeric_limits<double>::infinity()), "0:00");
}

TEST(Progress, InPlaceAtMostFourUpdatesASecondFromTwoThreads) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  constexpr long kSteps = 20000;
  const auto t0 = std::chrono::steady_clock::now();
  {
    ProgressReporter p(f, "work", kSteps, true);
    std::vector<std::thread> workers;
    for (int t = 0; t < 2; ++t)
      workers.emplace_back([&] {
        for (long i = 0; i < kSteps / 2; ++i) {
          p.step();
          if (i % 1000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      });
    for (auto& w : workers) w.join();
    EXPECT_EQ(p.done(), kSteps);
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string out = contents(f);
  std::fclose(f);
  // The first line, one per 0.25 s at most, the final count and finish()'s repeat of it.
  const auto bound = static_cast<std::size_t>(elapsed_s / ProgressReporter::kMinInterval_s) + 3;
  EXPECT_LE(count_of(out, '\r'), bound) << elapsed_s << " s";
  EXPECT_GE(count_of(out, '\r'), 2U);
  EXPECT_NE(out.find("work: 20000/20000 (100 %)"), std::string::npos) << out;
  EXPECT_EQ(count_of(out, '\n'), 1U);
  EXPECT_EQ(out.back(), '\n');
}

TEST(Progress, LinesStyleOneLinePerUpdateAndDisabledPrintsNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressReporter p(f, "derail-hil run", 3, true, ProgressReporter::Style::lines);
    p.step();
    p.step();
    p.step();
  }
  const std::string out = contents(f);
  std::fclose(f);
  EXPECT_EQ(count_of(out, '\n'), 3U) << out;
  EXPECT_EQ(count_of(out, '\r'), 0U) << out;
  EXPECT_EQ(out.rfind("derail-hil run: 1/3 (33 %)", 0), 0U) << out;

  std::FILE* g = std::tmpfile();
  ASSERT_NE(g, nullptr);
  {
    ProgressReporter p(g, "quiet", 2, false);
    p.step();
    p.update(2);
  }
  EXPECT_EQ(contents(g), "");
  std::fclose(g);
}

TEST(Progress, NotWantedOnAFileOrWhenQuiet) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(progress_wanted(f, false));
  EXPECT_FALSE(progress_wanted(f, true));
  std::fclose(f);
}
