// SocketCAN transport tests that need no bus: error-frame decoding, frame conversion, and
// open() failures (missing interface, bad arguments, no SocketCAN in this kernel).
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <string>

#include "derail/can/controller_state.hpp"
#include "derail/socketcan/can_socket.hpp"
#include "derail/socketcan/linux_frame.hpp"

namespace sc = derail::socketcan;
namespace can = derail::can;

namespace {

sc::RawFrame err_frame(std::uint32_t cls, std::uint8_t crtl = 0, std::uint8_t txc = 0, std::uint8_t rxc = 0) {
  sc::RawFrame f;
  f.error_frame = true;
  f.id = cls;
  f.dlc = 8;
  f.data[1] = crtl;
  f.data[6] = txc;
  f.data[7] = rxc;
  return f;
}

// The socket hands its error frames to the controller monitor like this (can_socket.cpp).
bool feed(can::ControllerMonitor& m, const sc::RawFrame& f) { return m.on_error_frame(f.id, f.data, f.dlc); }

}  // namespace

// The controller monitor decodes the kernel's own error-frame constants (linux/can/error.h): the
// project's copy of them (derail/can/error_frame.hpp) is checked against the kernel here too.
TEST(SocketCanControllerMonitor, StartsActive) {
  can::ControllerMonitor m;
  EXPECT_EQ(m.state(), can::ControllerState::active);
  EXPECT_EQ(m.counters().error_frames, 0U);
}

TEST(SocketCanControllerMonitor, WarningPassiveBusOffRestart) {
  can::ControllerMonitor m;
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING, 10, 97)));
  EXPECT_EQ(m.state(), can::ControllerState::warning);
  EXPECT_FALSE(m.degraded());
  EXPECT_EQ(m.counters().rx_error_counter, 97);
  EXPECT_EQ(m.counters().tx_error_counter, 10);
  EXPECT_FALSE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING)));  // no change
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE, 130, 0)));
  EXPECT_EQ(m.state(), can::ControllerState::passive);
  EXPECT_TRUE(m.degraded());
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_BUSOFF)));
  EXPECT_EQ(m.state(), can::ControllerState::bus_off);
  EXPECT_TRUE(m.degraded());
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_RESTARTED)));
  EXPECT_EQ(m.state(), can::ControllerState::active);
  const auto& c = m.counters();
  EXPECT_EQ(c.error_frames, 5U);
  EXPECT_EQ(c.warning_events, 1U);
  EXPECT_EQ(c.passive_events, 1U);
  EXPECT_EQ(c.bus_off_events, 1U);
  EXPECT_EQ(c.restarts, 1U);
}

TEST(SocketCanControllerMonitor, BackToActiveAndDownToWarning) {
  can::ControllerMonitor m;
  feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE));
  EXPECT_EQ(m.state(), can::ControllerState::passive);
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING)));  // counters fell
  EXPECT_EQ(m.state(), can::ControllerState::warning);
  EXPECT_TRUE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE)));
  EXPECT_EQ(m.state(), can::ControllerState::active);
}

TEST(SocketCanControllerMonitor, MostSevereBitWinsAndOverflowsAreCounted) {
  can::ControllerMonitor m;
  feed(m, err_frame(CAN_ERR_CRTL | CAN_ERR_BUSOFF, CAN_ERR_CRTL_TX_WARNING));
  EXPECT_EQ(m.state(), can::ControllerState::bus_off);
  m.reset();
  EXPECT_FALSE(feed(m, err_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW)));
  EXPECT_EQ(m.state(), can::ControllerState::active);
  EXPECT_EQ(m.counters().controller_overflows, 1U);
  EXPECT_FALSE(feed(m, err_frame(CAN_ERR_PROT)));  // no state information
  EXPECT_EQ(m.counters().error_frames, 2U);
  EXPECT_STREQ(can::to_string(can::ControllerState::bus_off), "bus_off");
}

TEST(SocketCanLinuxFrame, RoundTripsStandardExtendedAndErrorFrames) {
  sc::RawFrame f;
  f.id = 0x110;
  f.dlc = 8;
  f.data = {1, 2, 3, 4, 5, 6, 7, 8};
  can_frame cf = sc::to_linux(f);
  EXPECT_EQ(cf.can_id, 0x110U);
  EXPECT_EQ(cf.len, 8);
  EXPECT_EQ(cf.data[7], 8);
  sc::RawFrame back = sc::from_linux(cf, 42);
  EXPECT_EQ(back.id, 0x110U);
  EXPECT_EQ(back.data, f.data);
  EXPECT_EQ(back.rx_time_ns, 42);
  EXPECT_FALSE(back.error_frame);

  f.id = 0x1234567U | sc::kExtendedIdFlag;
  cf = sc::to_linux(f);
  EXPECT_EQ(cf.can_id, 0x1234567U | CAN_EFF_FLAG);
  EXPECT_EQ(sc::from_linux(cf).id, 0x1234567U | sc::kExtendedIdFlag);

  f = err_frame(CAN_ERR_BUSOFF);
  cf = sc::to_linux(f);
  EXPECT_EQ(cf.can_id, CAN_ERR_BUSOFF | CAN_ERR_FLAG);
  back = sc::from_linux(cf);
  EXPECT_TRUE(back.error_frame);
  EXPECT_EQ(back.id, CAN_ERR_BUSOFF);

  f = sc::RawFrame{};
  f.id = 0x7FF;
  f.dlc = 200;  // clamped, never overflows
  EXPECT_EQ(sc::to_linux(f).len, 8);
}

TEST(SocketCanOpen, OpenMissingInterfaceReportsErrnoText) {
  sc::CanSocket s;
  const std::array<std::uint32_t, 2> ids{0x110, 0x120};
  const sc::Error e = s.open("derailnope0", ids);
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.status, sc::Status::no_such_interface);
  EXPECT_EQ(e.sys_errno, ENODEV);
  EXPECT_NE(e.message().find("No such device"), std::string::npos) << e.message();
  EXPECT_FALSE(s.is_open());
  sc::RawFrame f;
  EXPECT_EQ(s.poll_one(f), sc::Status::not_open);
  EXPECT_EQ(s.send(f), sc::Status::not_open);
  std::array<sc::RawFrame, 4> buf;
  EXPECT_EQ(s.drain(buf).status, sc::Status::not_open);
  EXPECT_EQ(s.reopen().status, sc::Status::no_such_interface);  // remembers the name
}

TEST(SocketCanOpen, OpenRejectsBadArguments) {
  sc::CanSocket s;
  EXPECT_EQ(s.open("", {}).status, sc::Status::invalid_argument);
  EXPECT_EQ(s.open("averyveryverylongname0", {}).status, sc::Status::invalid_argument);
  std::array<std::uint32_t, sc::CanSocket::kMaxIds + 1> ids{};
  EXPECT_EQ(s.open("lo", ids).status, sc::Status::invalid_argument);
  EXPECT_EQ(s.reopen().status, sc::Status::not_open);  // never configured
}

TEST(SocketCanOpen, OpenOnANonCanInterfaceFails) {
  // Without SocketCAN (this machine's kernel): can_unsupported with the socket() errno.
  // With SocketCAN: bind() to a non-CAN device fails with ENODEV.
  sc::CanSocket s;
  const sc::Error e = s.open("lo", {});
  EXPECT_FALSE(e.ok());
  EXPECT_TRUE(e.status == sc::Status::can_unsupported || e.status == sc::Status::no_such_interface) << e.message();
  EXPECT_NE(e.sys_errno, 0);
  EXPECT_FALSE(s.is_open());
}

TEST(SocketCanStatus, EveryValueHasAName) {
  for (int i = 0; i <= static_cast<int>(sc::Status::io_error); ++i) {
    EXPECT_STRNE(sc::to_string(static_cast<sc::Status>(i)), "?");
  }
}
