// SocketCAN transport: one CAN_RAW socket bound to a named interface.
//
// Non-blocking everywhere; the 200 Hz loop calls drain()/poll_one() and send() every tick.
// After open(), nothing allocates, nothing throws, nothing blocks (MSG_DONTWAIT on every call).
//
//   CanSocket s;
//   if (auto e = s.open("vcan0", ids); !e.ok()) log(e.message());
//   std::array<RawFrame, 32> buf;  auto r = s.drain(buf);   // r.count frames, r.status
//   s.send(frame);                                           // Status::tx_queue_full counted
//
// Error frames (CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED) are received regardless of
// the ID filter, update controller() and are also returned (RawFrame::error_frame).
// Interface down: the kernel reports ENETDOWN once on a bound socket (and on every send while
// down); the socket then reports Status::interface_down and checks the link (SIOCGIFFLAGS)
// on each call until the interface is up again, when it carries on by itself - the binding
// survives down/up. If the interface is deleted (ENODEV), call reopen() until it returns ok.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "derail/can/controller_state.hpp"
#include "derail/socketcan/raw_frame.hpp"

namespace derail::socketcan {

enum class Status : std::uint8_t {
  ok,
  would_block,        // receive: no frame waiting
  tx_queue_full,      // send: EAGAIN / ENOBUFS (counted, not fatal; the frame was not sent)
  interface_down,     // ENETDOWN: the interface is administratively down
  no_such_interface,  // ENODEV / ENXIO: unknown interface, deleted, or not a CAN interface
  can_unsupported,    // socket(PF_CAN) failed: the kernel has no SocketCAN (EAFNOSUPPORT ...)
  permission,         // EPERM / EACCES
  invalid_argument,   // bad interface name, too many IDs, bad DLC
  not_open,
  io_error,  // anything else; see Error::sys_errno
};

const char* to_string(Status s) noexcept;

struct Error {
  Status status{Status::ok};
  int sys_errno{0};      // errno of the failing call, 0 if none
  const char* call{""};  // the failing step ("socket", "bind", "setsockopt(CAN_RAW_FILTER)", ...)
  bool ok() const noexcept { return status == Status::ok; }
  // "bind vcan0: no_such_interface: No such device". Allocates: not for the hot path.
  std::string message() const;
};

struct DrainResult {
  std::size_t count{0};                // frames written to the front of the buffer
  Status status{Status::would_block};  // why it stopped: would_block (queue empty), ok (buffer
                                       // full), interface_down, or an error
};

struct Options {
  bool accept_all_ids{false};        // ignore the ID list: every data frame
  bool receive_own_messages{false};  // CAN_RAW_RECV_OWN_MSGS
  int receive_buffer_bytes{0};       // SO_RCVBUF if > 0 (small values provoke queue drops)
};

struct SocketStats {
  std::uint64_t rx_frames{0};        // data frames received
  std::uint64_t rx_error_frames{0};  // error frames received
  std::uint64_t rx_queue_drops{0};   // dropped in the socket queue (SO_RXQ_OVFL), all opens
  std::uint64_t rx_malformed{0};     // short reads, bad DLC
  std::uint64_t rx_no_timestamp{0};  // no SCM_TIMESTAMP(NS) cmsg; clock_gettime used instead
  std::uint64_t rx_errors{0};        // other recvmsg failures
  std::uint64_t tx_frames{0};
  std::uint64_t tx_would_block{0};  // EAGAIN
  std::uint64_t tx_no_buffers{0};   // ENOBUFS (driver/qdisc queue full)
  std::uint64_t tx_errors{0};       // other send failures (not counting interface down)
  std::uint64_t link_down_events{0};
  std::uint64_t link_up_events{0};
  std::uint64_t reopens{0};
  std::uint64_t rx_batches{0};  // recvmmsg calls that returned frames
};

struct RxBatch;  // recvmmsg buffers (linux types), allocated by open()

class CanSocket {
 public:
  static constexpr std::size_t kMaxIds = 64;

  CanSocket() noexcept;  // defined where RxBatch is complete
  ~CanSocket();
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;
  CanSocket(CanSocket&& o) noexcept;
  CanSocket& operator=(CanSocket&& o) noexcept;

  // Opens and binds; closes any previous socket first. ids: 11-bit IDs, or 29-bit ones with
  // kExtendedIdFlag; an empty list receives no data frames (error frames still arrive) unless
  // options.accept_all_ids. Stats and controller state survive a re-open.
  Error open(std::string_view iface, std::span<const std::uint32_t> ids, const Options& options = {}) noexcept;
  // Closes and opens again with the same interface, IDs and options (after ENODEV, or at will).
  Error reopen() noexcept;
  void close() noexcept;

  // One frame if one is waiting. ok: out is filled; would_block: nothing waiting.
  Status poll_one(RawFrame& out) noexcept;
  // Up to out.size() frames without blocking, kRxBatch per system call (recvmmsg): under a
  // flood of thousands of frames per second the 200 Hz loop pays one call per batch, not per frame.
  DrainResult drain(std::span<RawFrame> out) noexcept;
  static constexpr std::size_t kRxBatch = 32;
  // Non-blocking send of a data frame, or of an error frame (error_frame: id | CAN_ERR_FLAG;
  // only useful to inject them in tests on vcan).
  Status send(const RawFrame& f) noexcept;

  bool is_open() const noexcept { return fd_ >= 0; }
  // False from an ENETDOWN until the interface is seen up again.
  bool link_up() const noexcept { return link_up_; }
  // True after ENODEV/ENXIO (interface deleted: the kernel unbinds the socket); poll/send
  // then return no_such_interface until reopen() succeeds.
  bool needs_reopen() const noexcept { return needs_reopen_; }
  // Queries the interface flags now; updates link_up(). Returns link_up().
  bool check_link() noexcept;
  int fd() const noexcept { return fd_; }
  std::string_view interface_name() const noexcept { return {iface_.data(), iface_len_}; }
  int last_errno() const noexcept { return last_errno_; }
  const SocketStats& stats() const noexcept { return stats_; }
  const can::ControllerMonitor& controller() const noexcept { return controller_; }

 private:
  Status receive(RawFrame& out) noexcept;
  // After a failed receive call: EINTR/stale ENETDOWN -> true (read again), else false with *status set.
  bool retry_after(int e, bool& retried_stale, Status& status) noexcept;
  // Timestamp, queue-drop counter, controller state and counts of one received frame.
  void take(const void* linux_frame, const void* msghdr_ptr, RawFrame& out) noexcept;
  Status map_errno(int e) noexcept;
  void mark_down() noexcept;
  bool interface_is_up() noexcept;

  int fd_{-1};
  std::array<char, 16> iface_{};  // IFNAMSIZ
  std::size_t iface_len_{0};
  std::array<std::uint32_t, kMaxIds> ids_{};
  std::size_t id_count_{0};
  Options options_{};
  bool link_up_{true};
  bool needs_reopen_{false};
  int last_errno_{0};
  std::uint32_t kernel_drops_{0};   // last SO_RXQ_OVFL value of the current socket
  std::unique_ptr<RxBatch> batch_;  // null if its allocation failed: drain() reads frame by frame
  SocketStats stats_{};
  can::ControllerMonitor controller_{};
};

}  // namespace derail::socketcan
