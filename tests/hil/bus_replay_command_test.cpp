// `derail-hil replay` (run_bus_replay_command) before it touches a bus: a bad input log is refused
// with exit status 2 and a message naming the file and the line. No bus needed.
#include "derail/hil/replay_command.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "hil/replay_command_support.hpp"

namespace derail::hil {
namespace {

TEST(ReplayCommand, MissingInputLogIsRefusedWithStatus2NamingTheFile) {
  ReplayCommandOptions o;
  o.input_log = "/nonexistent/derail-hil-input.log";
  int status = 0;
  const std::string err = run_and_capture_err(o, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("/nonexistent/derail-hil-input.log"), std::string::npos) << err;
}

TEST(ReplayCommand, MalformedLineIsRefusedWithStatus2NamingTheLine) {
  const std::string path = testing::TempDir() + "/derail_hil_malformed.log";
  std::ofstream(path) << "(1700000000.000000) can0 110#0011\n(1700000000.010000) can0 110#001\n";
  ReplayCommandOptions o;
  o.input_log = path;
  int status = 0;
  const std::string err = run_and_capture_err(o, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("line 2"), std::string::npos) << err;
}

TEST(ReplayCommand, ZeroLoopsIsRefusedWithStatus2) {
  const std::string path = testing::TempDir() + "/derail_hil_one.log";
  std::ofstream(path) << "(1700000000.000000) can0 110#0011\n";
  ReplayCommandOptions o;
  o.input_log = path;
  o.loops = 0;
  int status = 0;
  const std::string err = run_and_capture_err(o, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("--loop"), std::string::npos) << err;
}

}  // namespace
}  // namespace derail::hil
