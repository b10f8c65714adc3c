// SocketCAN transport against a real vcan interface. Run through hil/vcan-run (ctest label
// "vcan"): natively where the kernel has vcan, else inside user-mode Linux.
// Never skips: without PF_CAN or without the interface, the binary fails.
// Interface: $DERAIL_VCAN_IFACE, default vcan0. Needs CAP_NET_ADMIN (ip link set down/up).
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "derail/socketcan/can_socket.hpp"

namespace sc = derail::socketcan;

// Allocation guard (as Drake's LimitMalloc): malloc & co. forward to glibc and count the
// calls made while g_guard is set. Not in ASan builds (this binary never is one: see
// tests/socketcan/CMakeLists.txt).
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
}
namespace {
thread_local bool g_guard = false;
thread_local std::uint64_t g_allocs = 0;
}  // namespace
extern "C" {
void* malloc(std::size_t n) {
  if (g_guard) ++g_allocs;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  if (g_guard) ++g_allocs;
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  if (g_guard) ++g_allocs;
  return __libc_realloc(p, n);
}
void free(void* p) {
  if (g_guard && p != nullptr) ++g_allocs;
  __libc_free(p);
}
}

namespace {

std::string g_iface = "vcan0";

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

sc::RawFrame data_frame(std::uint32_t id, std::uint8_t b0 = 0, std::uint8_t dlc = 8) {
  sc::RawFrame f;
  f.id = id;
  f.dlc = dlc;
  for (std::size_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(b0 + i);
  return f;
}

sc::RawFrame error_frame(std::uint32_t cls, std::uint8_t crtl = 0) {
  sc::RawFrame f;
  f.error_frame = true;
  f.id = cls;
  f.dlc = 8;
  f.data[1] = crtl;
  return f;
}

// Waits up to timeout_ms for one frame (or a non-would_block status).
sc::Status wait_frame(sc::CanSocket& s, sc::RawFrame& out, int timeout_ms = 1000) {
  const std::int64_t end = now_ns() + std::int64_t{timeout_ms} * 1'000'000;
  for (;;) {
    const sc::Status st = s.poll_one(out);
    if (st != sc::Status::would_block) return st;
    const std::int64_t left_ms = (end - now_ns()) / 1'000'000;
    if (left_ms <= 0) return st;
    pollfd p{s.fd(), POLLIN, 0};
    poll(&p, 1, static_cast<int>(left_ms));
  }
}

void settle() { usleep(50'000); }

struct SocketCanVcan : ::testing::Test {
  sc::CanSocket tx, rx;
  void open_pair(std::initializer_list<std::uint32_t> rx_ids, const sc::Options& rx_opt = {}) {
    const std::vector<std::uint32_t> ids(rx_ids);
    const sc::Error e1 = tx.open(g_iface, {});
    ASSERT_TRUE(e1.ok()) << e1.message();
    const sc::Error e2 = rx.open(g_iface, ids, rx_opt);
    ASSERT_TRUE(e2.ok()) << e2.message();
    EXPECT_TRUE(tx.link_up());
    EXPECT_TRUE(rx.link_up());
  }
};

TEST_F(SocketCanVcan, SendAndReceiveWithKernelTimestamps) {
  open_pair({0x110, 0x120});
  sc::RawFrame got;
  ASSERT_EQ(rx.poll_one(got), sc::Status::would_block);  // nothing waiting, no blocking
  std::int64_t prev = 0;
  for (std::uint8_t k = 0; k < 5; ++k) {
    const std::int64_t before = now_ns();
    ASSERT_EQ(tx.send(data_frame(0x110, k)), sc::Status::ok);
    ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
    const std::int64_t after = now_ns();
    EXPECT_FALSE(got.error_frame);
    EXPECT_EQ(got.id, 0x110U);
    EXPECT_EQ(got.dlc, 8);
    EXPECT_EQ(got.data[0], k);
    EXPECT_EQ(got.data[7], k + 7);
    EXPECT_GE(got.rx_time_ns, before - 1'000'000);  // kernel timestamp, CLOCK_REALTIME
    EXPECT_LE(got.rx_time_ns, after + 1'000'000);
    EXPECT_GT(got.rx_time_ns, prev);
    prev = got.rx_time_ns;
  }
  // Short DLC and an extended ID that is on the list.
  EXPECT_EQ(tx.send(data_frame(0x120, 9, 3)), sc::Status::ok);
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
  EXPECT_EQ(got.id, 0x120U);
  EXPECT_EQ(got.dlc, 3);
  EXPECT_EQ(rx.stats().rx_frames, 6U);
  EXPECT_EQ(rx.stats().rx_no_timestamp, 0U);
  EXPECT_EQ(tx.stats().tx_frames, 6U);
  EXPECT_EQ(rx.poll_one(got), sc::Status::would_block);
}

TEST_F(SocketCanVcan, IdFilterPassesOnlyListedIds) {
  open_pair({0x110, 0x120, 0x18FF0011U | sc::kExtendedIdFlag});
  for (const std::uint32_t id : {0x110U, 0x111U, 0x7FFU, 0x110U | sc::kExtendedIdFlag, 0x120U, 0x000U,
                                 0x18FF0011U | sc::kExtendedIdFlag, 0x121U}) {
    ASSERT_EQ(tx.send(data_frame(id)), sc::Status::ok);
  }
  ASSERT_EQ(tx.send(data_frame(0x120, 0xAA)), sc::Status::ok);  // sentinel
  std::vector<std::uint32_t> ids;
  sc::RawFrame got;
  while (wait_frame(rx, got) == sc::Status::ok) {
    ids.push_back(got.id);
    if (got.id == 0x120 && got.data[0] == 0xAA) break;
  }
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0x110, 0x120, 0x18FF0011U | sc::kExtendedIdFlag, 0x120}));
  // An empty list receives no data frames at all; accept_all_ids receives everything.
  sc::CanSocket none, all;
  ASSERT_TRUE(none.open(g_iface, {}).ok());
  sc::Options o;
  o.accept_all_ids = true;
  ASSERT_TRUE(all.open(g_iface, {}, o).ok());
  ASSERT_EQ(tx.send(data_frame(0x555)), sc::Status::ok);
  ASSERT_EQ(wait_frame(all, got), sc::Status::ok);
  EXPECT_EQ(got.id, 0x555U);
  EXPECT_EQ(wait_frame(none, got, 100), sc::Status::would_block);
}

TEST_F(SocketCanVcan, DrainReadsUpToNFramesPerCallInOrder) {
  open_pair({0x200});
  for (std::uint8_t i = 0; i < 20; ++i) ASSERT_EQ(tx.send(data_frame(0x200, i)), sc::Status::ok);
  settle();
  std::array<sc::RawFrame, 8> buf;
  std::vector<int> seen;
  sc::DrainResult r = rx.drain(buf);
  EXPECT_EQ(r.count, 8U);
  EXPECT_EQ(r.status, sc::Status::ok);  // buffer full: more may be waiting
  for (std::size_t i = 0; i < r.count; ++i) seen.push_back(buf[i].data[0]);
  r = rx.drain(buf);
  EXPECT_EQ(r.count, 8U);
  for (std::size_t i = 0; i < r.count; ++i) seen.push_back(buf[i].data[0]);
  r = rx.drain(buf);
  EXPECT_EQ(r.count, 4U);
  EXPECT_EQ(r.status, sc::Status::would_block);
  for (std::size_t i = 0; i < r.count; ++i) seen.push_back(buf[i].data[0]);
  ASSERT_EQ(seen.size(), 20U);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i);
  r = rx.drain(buf);
  EXPECT_EQ(r.count, 0U);
  EXPECT_EQ(r.status, sc::Status::would_block);
}

// drain() reads kRxBatch frames per recvmmsg call: 100 waiting frames into a 128-frame buffer
// take ceil(100 / 32) = 4 calls, in order, each with its own kernel timestamp.
TEST_F(SocketCanVcan, DrainBatchesFramesPerSystemCallInOrderWithTimestamps) {
  open_pair({0x200});
  for (int i = 0; i < 100; ++i) ASSERT_EQ(tx.send(data_frame(0x200, static_cast<std::uint8_t>(i))), sc::Status::ok);
  settle();
  std::array<sc::RawFrame, 128> buf;
  const std::uint64_t batches_before = rx.stats().rx_batches;
  const sc::DrainResult r = rx.drain(buf);
  EXPECT_EQ(r.count, 100U);
  EXPECT_EQ(r.status, sc::Status::would_block);
  EXPECT_EQ(rx.stats().rx_batches - batches_before, 4U);
  EXPECT_EQ(rx.stats().rx_frames, 100U);
  EXPECT_EQ(rx.stats().rx_no_timestamp, 0U);
  for (std::size_t i = 0; i < r.count; ++i) {
    EXPECT_EQ(buf[i].data[0], static_cast<std::uint8_t>(i));
    if (i > 0) {
      EXPECT_GE(buf[i].rx_time_ns, buf[i - 1].rx_time_ns);
    }
    EXPECT_GT(buf[i].rx_time_ns, 0);
  }
}

TEST_F(SocketCanVcan, InjectedErrorFramesDriveTheControllerState) {
  open_pair({0x110});
  sc::RawFrame got;
  struct Step {
    sc::RawFrame frame;
    derail::can::ControllerState expect;
  };
  const Step steps[] = {
      {error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING), derail::can::ControllerState::warning},
      {error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE), derail::can::ControllerState::passive},
      {error_frame(CAN_ERR_BUSOFF), derail::can::ControllerState::bus_off},
      {error_frame(CAN_ERR_RESTARTED), derail::can::ControllerState::active},
      {error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE), derail::can::ControllerState::passive},
      {error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), derail::can::ControllerState::active},
  };
  for (const Step& st : steps) {
    ASSERT_EQ(tx.send(st.frame), sc::Status::ok);
    ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);  // arrives despite the ID filter
    EXPECT_TRUE(got.error_frame);
    EXPECT_EQ(got.id, st.frame.id);
    EXPECT_EQ(rx.controller().state(), st.expect) << derail::can::to_string(rx.controller().state());
  }
  // Error classes outside CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED are filtered out.
  ASSERT_EQ(tx.send(error_frame(CAN_ERR_PROT)), sc::Status::ok);
  ASSERT_EQ(tx.send(error_frame(CAN_ERR_ACK)), sc::Status::ok);
  ASSERT_EQ(tx.send(data_frame(0x110, 0x55)), sc::Status::ok);
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
  EXPECT_FALSE(got.error_frame);
  EXPECT_EQ(got.data[0], 0x55);
  const auto& c = rx.controller().counters();
  EXPECT_EQ(c.error_frames, 6U);
  EXPECT_EQ(c.bus_off_events, 1U);
  EXPECT_EQ(c.passive_events, 2U);
  EXPECT_EQ(c.warning_events, 1U);
  EXPECT_EQ(c.restarts, 1U);
  EXPECT_EQ(rx.stats().rx_error_frames, 6U);
  EXPECT_EQ(rx.stats().rx_frames, 1U);
  EXPECT_FALSE(rx.controller().degraded());
}

TEST_F(SocketCanVcan, SocketQueueOverflowIsCounted) {
  sc::Options small;
  small.receive_buffer_bytes = 1;  // the kernel rounds up to its minimum: a few frames
  open_pair({0x300}, small);
  constexpr int kSent = 300;
  for (int i = 0; i < kSent; ++i) {
    sc::Status st;
    while ((st = tx.send(data_frame(0x300, static_cast<std::uint8_t>(i)))) == sc::Status::tx_queue_full) {
      usleep(1000);
    }
    ASSERT_EQ(st, sc::Status::ok);
  }
  settle();
  std::array<sc::RawFrame, 16> buf;
  std::uint64_t received = 0;
  for (sc::DrainResult r = rx.drain(buf);; r = rx.drain(buf)) {
    received += r.count;
    if (r.status != sc::Status::ok) break;
  }
  // The drop count travels with the next queued frame: send one more into the empty queue.
  ASSERT_EQ(tx.send(data_frame(0x300, 0xEE)), sc::Status::ok);
  sc::RawFrame got;
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
  ++received;
  EXPECT_LT(received, static_cast<std::uint64_t>(kSent));
  EXPECT_GT(rx.stats().rx_queue_drops, 0U);
  EXPECT_EQ(received + rx.stats().rx_queue_drops, static_cast<std::uint64_t>(kSent + 1));
  std::printf("queue overflow: %llu received, %llu dropped\n", static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(rx.stats().rx_queue_drops));
}

TEST_F(SocketCanVcan, InteroperatesWithCanUtils) {
  open_pair({0x123});
  ASSERT_EQ(sh("cansend " + g_iface + " 123#DEADBEEF"), 0) << "cansend (Debian can-utils)";
  sc::RawFrame got;
  ASSERT_EQ(wait_frame(rx, got, 3000), sc::Status::ok);
  EXPECT_EQ(got.id, 0x123U);
  ASSERT_EQ(got.dlc, 4);
  EXPECT_EQ(got.data[0], 0xDE);
  EXPECT_EQ(got.data[3], 0xEF);

  // candump sees our frame; resend until it is listening (it starts slowly in UML).
  const std::string cmd = "timeout 10 candump -L -n 1 " + g_iface + ",321:7FF";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string line;
  const std::int64_t end = now_ns() + 8'000'000'000;
  while (line.find('\n') == std::string::npos && now_ns() < end) {
    ASSERT_EQ(tx.send(data_frame(0x321, 1)), sc::Status::ok);
    pollfd pf{fileno(p), POLLIN, 0};
    if (poll(&pf, 1, 200) > 0) {
      char buf[256];
      const ssize_t n = read(fileno(p), buf, sizeof buf);
      if (n <= 0) break;
      line.append(buf, static_cast<std::size_t>(n));
    }
  }
  EXPECT_EQ(pclose(p), 0) << "candump (Debian can-utils)";
  EXPECT_NE(line.find(g_iface + " 321#0102030405060708"), std::string::npos) << line;
}

TEST_F(SocketCanVcan, SendAndReceivePathsDoNotAllocate) {
  open_pair({0x600});
  std::array<sc::RawFrame, 8> buf;
  sc::RawFrame got;
  const sc::RawFrame f = data_frame(0x600, 1);
  const sc::RawFrame e = error_frame(CAN_ERR_BUSOFF);
  std::uint64_t received = 0;
  g_allocs = 0;
  g_guard = true;
  void* volatile probe = std::malloc(16);  // the guard itself works
  std::free(probe);
  g_guard = false;
  ASSERT_EQ(g_allocs, 2U);
  g_allocs = 0;
  g_guard = true;
  for (int i = 0; i < 100; ++i) {
    (void)tx.send(f);
    (void)tx.send(e);
    (void)tx.check_link();
    if (rx.poll_one(got) == sc::Status::ok) ++received;
    received += rx.drain(buf).count;
  }
  g_guard = false;
  EXPECT_EQ(g_allocs, 0U);
  EXPECT_EQ(received, 200U);
  EXPECT_EQ(rx.controller().state(), derail::can::ControllerState::bus_off);
}

TEST_F(SocketCanVcan, InterfaceDownAndUpWithoutReopen) {
  open_pair({0x400});
  sc::RawFrame got;
  ASSERT_EQ(tx.send(data_frame(0x400, 1)), sc::Status::ok);
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);

  ASSERT_EQ(sh("ip link set dev " + g_iface + " down"), 0);
  EXPECT_EQ(tx.send(data_frame(0x400, 2)), sc::Status::interface_down);
  EXPECT_FALSE(tx.link_up());
  EXPECT_EQ(rx.poll_one(got), sc::Status::interface_down);  // ENETDOWN from the kernel
  EXPECT_FALSE(rx.link_up());
  EXPECT_EQ(rx.poll_one(got), sc::Status::interface_down);  // still down (SIOCGIFFLAGS)
  std::array<sc::RawFrame, 4> buf;
  EXPECT_EQ(rx.drain(buf).status, sc::Status::interface_down);
  EXPECT_EQ(rx.stats().link_down_events, 1U);

  ASSERT_EQ(sh("ip link set dev " + g_iface + " up"), 0);
  EXPECT_EQ(rx.poll_one(got), sc::Status::would_block);
  EXPECT_TRUE(rx.link_up());
  EXPECT_EQ(rx.stats().link_up_events, 1U);
  ASSERT_EQ(tx.send(data_frame(0x400, 3)), sc::Status::ok);
  EXPECT_TRUE(tx.link_up());
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
  EXPECT_EQ(got.data[0], 3);
  // The stale ENETDOWN of the sending socket does not show as a new outage.
  EXPECT_EQ(tx.poll_one(got), sc::Status::would_block);
  EXPECT_TRUE(tx.link_up());
  EXPECT_EQ(rx.stats().reopens, 0U);
}

TEST_F(SocketCanVcan, InterfaceDeletedAndRecreatedNeedsReopen) {
  open_pair({0x500});
  sc::RawFrame got;
  ASSERT_EQ(sh("ip link del dev " + g_iface), 0);
  EXPECT_EQ(rx.poll_one(got), sc::Status::no_such_interface);
  EXPECT_TRUE(rx.needs_reopen());
  EXPECT_EQ(tx.send(data_frame(0x500)), sc::Status::no_such_interface);
  EXPECT_EQ(rx.reopen().status, sc::Status::no_such_interface);  // not back yet

  ASSERT_EQ(sh("ip link add dev " + g_iface + " type vcan && ip link set up dev " + g_iface), 0);
  const sc::Error e1 = rx.reopen();
  ASSERT_TRUE(e1.ok()) << e1.message();
  const sc::Error e2 = tx.reopen();
  ASSERT_TRUE(e2.ok()) << e2.message();
  EXPECT_FALSE(rx.needs_reopen());
  ASSERT_EQ(tx.send(data_frame(0x500, 7)), sc::Status::ok);
  ASSERT_EQ(wait_frame(rx, got), sc::Status::ok);
  EXPECT_EQ(got.data[0], 7);
  EXPECT_EQ(rx.stats().reopens, 2U);
  EXPECT_TRUE(rx.link_up());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (const char* env = std::getenv("DERAIL_VCAN_IFACE"); env != nullptr && *env != '\0') {
    g_iface = env;
  }
  // Hard preconditions: fail, never skip.
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    std::fprintf(stderr,
                 "socketcan_vcan_test: FAIL: socket(PF_CAN, SOCK_RAW, CAN_RAW): %s\n"
                 "  This kernel has no SocketCAN; run me through hil/vcan-run.\n",
                 std::strerror(errno));
    return 1;
  }
  close(fd);
  if (if_nametoindex(g_iface.c_str()) == 0) {
    std::fprintf(stderr, "socketcan_vcan_test: FAIL: no interface %s: %s\n", g_iface.c_str(), std::strerror(errno));
    return 1;
  }
  return RUN_ALL_TESTS();
}
