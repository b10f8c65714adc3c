// run_live's error paths that need no bus: a monitor that dies at start-up, one that never
// gets ready, an empty input. Each error names what went wrong, and no child is left behind.
#include "derail/hil/live_run.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>

namespace derail::hil {
namespace {

std::vector<candump::LoggedFrame> one_frame() {
  candump::LoggedFrame f;
  f.iface.assign("can0");
  f.id = 0x110;
  f.len = 8;
  return {f};
}

std::string script(const std::string& name, const std::string& body) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

bool no_child_left() {
  int status = 0;
  return ::waitpid(-1, &status, WNOHANG) < 0 && errno == ECHILD;
}

TEST(LiveRunErrors, MonitorDyingAtStartUpIsReportedWithItsStatusAndOutput) {
  LiveRunOptions o;
  o.derail_exe = script("fake_monitor_dies.sh", "echo \"derail monitor: --can $3: no_such_interface\" >&2; exit 2");
  const LiveRunResult r = run_live(one_frame(), {}, o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("exited with status 2 before printing its ready line"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("--can vcan0: no_such_interface"), std::string::npos) << r.error;  // its output, quoted
  EXPECT_EQ(r.monitor_exit_status, 2);
  EXPECT_TRUE(no_child_left());
}

TEST(LiveRunErrors, MonitorNeverReadyTimesOutNamingTheReadyLineAndIsKilledWithin1s) {
  LiveRunOptions o;
  o.derail_exe = script("fake_monitor_hangs.sh", "echo starting; exec sleep 60");
  o.ready_timeout_s = 0.5;
  const auto t = std::chrono::steady_clock::now();
  const LiveRunResult r = run_live(one_frame(), {}, o);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("did not print its ready line \"derail monitor: on ...\" within 0.5 s"), std::string::npos)
      << r.error;
  EXPECT_NE(r.monitor_log.find("starting"), std::string::npos);
  EXPECT_EQ(r.monitor_exit_status, 128 + 9);  // SIGKILL
  EXPECT_LT(took_s, 1.5);
  EXPECT_TRUE(no_child_left());
}

TEST(LiveRunErrors, MonitorArgumentsAreTheDocumentedOnes) {
  // The fake monitor prints its arguments and dies: the command line run_live builds.
  LiveRunOptions o;
  o.derail_exe = script("fake_monitor_args.sh", "echo \"args: $*\"; exit 3");
  o.iface = "vcan3";
  o.monitor_config = "/etc/derail/monitor.toml";
  o.dds_inputs = true;
  o.monitor_seconds = 12.5;
  const LiveRunResult r = run_live(one_frame(), {}, o);
  EXPECT_NE(r.monitor_log.find("args: monitor --can vcan3 --dds --config /etc/derail/monitor.toml --seconds 12.500"),
            std::string::npos)
      << r.monitor_log;
  EXPECT_TRUE(no_child_left());
}

TEST(LiveRunErrors, EmptyInputOrNoExecutableIsRefusedBeforeStartingAnything) {
  LiveRunOptions o;
  o.derail_exe = "/bin/true";
  LiveRunResult r = run_live({}, {}, o);
  EXPECT_NE(r.error.find("no frames"), std::string::npos) << r.error;
  o.derail_exe.clear();
  r = run_live(one_frame(), {}, o);
  EXPECT_NE(r.error.find("no derail executable"), std::string::npos) << r.error;
  EXPECT_TRUE(no_child_left());
}

}  // namespace
}  // namespace derail::hil
