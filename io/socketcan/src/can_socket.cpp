#include "derail/socketcan/can_socket.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <new>
#include <utility>

#include "derail/can/error_frame.hpp"
#include "derail/socketcan/linux_frame.hpp"

// The project's copy of the kernel's error-frame ABI (used where there are no Linux headers: a
// replayed log, a microcontroller) is the kernel's.
namespace ef = derail::can::error_frame;
static_assert(ef::kFlag == CAN_ERR_FLAG && ef::kClassController == CAN_ERR_CRTL && ef::kClassBusOff == CAN_ERR_BUSOFF &&
              ef::kClassRestarted == CAN_ERR_RESTARTED && ef::kClassCounters == CAN_ERR_CNT);
static_assert(ef::kCtrlRxOverflow == CAN_ERR_CRTL_RX_OVERFLOW && ef::kCtrlTxOverflow == CAN_ERR_CRTL_TX_OVERFLOW &&
              ef::kCtrlRxWarning == CAN_ERR_CRTL_RX_WARNING && ef::kCtrlTxWarning == CAN_ERR_CRTL_TX_WARNING &&
              ef::kCtrlRxPassive == CAN_ERR_CRTL_RX_PASSIVE && ef::kCtrlTxPassive == CAN_ERR_CRTL_TX_PASSIVE &&
              ef::kCtrlActive == CAN_ERR_CRTL_ACTIVE);

namespace derail::socketcan {

// Control space for SCM_TIMESTAMPNS (or SCM_TIMESTAMP) and SO_RXQ_OVFL.
constexpr std::size_t kControlBytes =
    CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t));

struct RxBatch {
  std::array<can_frame, CanSocket::kRxBatch> frames{};
  std::array<iovec, CanSocket::kRxBatch> iov{};
  std::array<mmsghdr, CanSocket::kRxBatch> msgs{};
  struct alignas(cmsghdr) Control {
    char bytes[kControlBytes];
  };
  std::array<Control, CanSocket::kRxBatch> control{};
};

namespace {

constexpr can_err_mask_t kErrMask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;

Error fail(Status s, int e, const char* call) noexcept { return Error{s, e, call}; }

Status status_from_errno(int e) noexcept {
  switch (e) {
    case EAGAIN: return Status::would_block;
    case ENOBUFS: return Status::tx_queue_full;
    case ENETDOWN: return Status::interface_down;
    case ENODEV:
    case ENXIO: return Status::no_such_interface;
    case EAFNOSUPPORT:
    case EPROTONOSUPPORT:
    case ESOCKTNOSUPPORT: return Status::can_unsupported;
    case EPERM:
    case EACCES: return Status::permission;
    case EINVAL: return Status::invalid_argument;
    default: return Status::io_error;
  }
}

std::int64_t realtime_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The receive filter of one ID: that ID exactly, standard or extended, no remote frames.
can_filter filter_of(std::uint32_t id) noexcept {
  if ((id & kExtendedIdFlag) != 0U) {
    return can_filter{(id & CAN_EFF_MASK) | CAN_EFF_FLAG, CAN_EFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
  }
  return can_filter{id & CAN_SFF_MASK, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
}

// A new socket's options: the ID filters, the error classes, own messages, receive timestamps,
// queue-overflow counts and the buffer size. Returns the call that failed (errno says why), or
// nullptr.
const char* configure(int fd, std::span<const std::uint32_t> ids, const Options& options) noexcept {
  std::array<can_filter, CanSocket::kMaxIds> filters{};
  for (std::size_t i = 0; i < ids.size(); ++i) filters[i] = filter_of(ids[i]);
  if (options.accept_all_ids) {
    filters[0] = can_filter{0, 0};
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(), sizeof(can_filter)) != 0) {
      return "setsockopt(CAN_RAW_FILTER)";
    }
  } else if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, ids.empty() ? nullptr : filters.data(),
                        static_cast<socklen_t>(ids.size() * sizeof(can_filter))) != 0) {
    return "setsockopt(CAN_RAW_FILTER)";
  }
  const can_err_mask_t err_mask = kErrMask;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    return "setsockopt(CAN_RAW_ERR_FILTER)";
  }
  const int on = 1;
  if (options.receive_own_messages && setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof on) != 0) {
    return "setsockopt(CAN_RAW_RECV_OWN_MSGS)";
  }
  // Nanosecond receive timestamps (the SO_TIMESTAMP family, struct timespec cmsg).
  if (setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0 &&
      setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) != 0) {
    return "setsockopt(SO_TIMESTAMP)";
  }
  if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0) return "setsockopt(SO_RXQ_OVFL)";
  // Beyond net.core.rmem_max where the process may (CAP_NET_ADMIN), else up to it.
  if (options.receive_buffer_bytes > 0 &&
      setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &options.receive_buffer_bytes, sizeof options.receive_buffer_bytes) !=
          0 &&
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &options.receive_buffer_bytes, sizeof options.receive_buffer_bytes) != 0) {
    return "setsockopt(SO_RCVBUF)";
  }
  return nullptr;
}

}  // namespace

const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::would_block: return "would_block";
    case Status::tx_queue_full: return "tx_queue_full";
    case Status::interface_down: return "interface_down";
    case Status::no_such_interface: return "no_such_interface";
    case Status::can_unsupported: return "can_unsupported";
    case Status::permission: return "permission";
    case Status::invalid_argument: return "invalid_argument";
    case Status::not_open: return "not_open";
    case Status::io_error: return "io_error";
  }
  return "?";
}

std::string Error::message() const {
  std::string m = call;
  m += ": ";
  m += to_string(status);
  if (sys_errno != 0) {
    char buf[128];
    m += ": ";
    m += strerror_r(sys_errno, buf, sizeof buf);  // GNU strerror_r returns the text
  }
  return m;
}

CanSocket::CanSocket() noexcept = default;
CanSocket::~CanSocket() { close(); }

CanSocket::CanSocket(CanSocket&& o) noexcept { *this = std::move(o); }

CanSocket& CanSocket::operator=(CanSocket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = std::exchange(o.fd_, -1);
    iface_ = o.iface_;
    iface_len_ = o.iface_len_;
    ids_ = o.ids_;
    id_count_ = o.id_count_;
    options_ = o.options_;
    link_up_ = o.link_up_;
    needs_reopen_ = o.needs_reopen_;
    last_errno_ = o.last_errno_;
    kernel_drops_ = o.kernel_drops_;
    batch_ = std::move(o.batch_);
    stats_ = o.stats_;
    controller_ = o.controller_;
  }
  return *this;
}

void CanSocket::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  kernel_drops_ = 0;
}

Error CanSocket::open(std::string_view iface, std::span<const std::uint32_t> ids, const Options& options) noexcept {
  close();
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    return fail(Status::invalid_argument, 0, "interface name (1..15 characters)");
  }
  if (ids.size() > kMaxIds) return fail(Status::invalid_argument, 0, "too many IDs (max 64)");
  // Remember the configuration first so that reopen() works even after a failed open.
  iface_ = {};
  std::memcpy(iface_.data(), iface.data(), iface.size());
  iface_len_ = iface.size();
  id_count_ = 0;
  for (const std::uint32_t id : ids) ids_[id_count_++] = id;
  options_ = options;
  link_up_ = true;
  needs_reopen_ = true;  // until the bind below succeeds

  // Resolve the name first (works without SocketCAN): ENODEV for a missing interface.
  const unsigned index = if_nametoindex(iface_.data());
  if (index == 0) return fail(Status::no_such_interface, errno, "if_nametoindex");

  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    return fail(status_from_errno(e) == Status::permission ? Status::permission : Status::can_unsupported, e,
                "socket(PF_CAN, SOCK_RAW, CAN_RAW)");
  }
  auto bail = [fd](int e, const char* call) noexcept {
    ::close(fd);
    return fail(status_from_errno(e), e, call);
  };

  if (const char* call = configure(fd, std::span<const std::uint32_t>{ids_.data(), id_count_}, options)) {
    return bail(errno, call);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return bail(errno, "bind");
  }
  fd_ = fd;
  needs_reopen_ = false;
  if (!batch_) batch_.reset(new (std::nothrow) RxBatch);
  check_link();
  return {};
}

Error CanSocket::reopen() noexcept {
  if (iface_len_ == 0) return fail(Status::not_open, 0, "reopen before open");
  ++stats_.reopens;
  const std::array<char, 16> name = iface_;
  const std::array<std::uint32_t, kMaxIds> ids = ids_;
  return open(std::string_view{name.data(), iface_len_}, std::span<const std::uint32_t>{ids.data(), id_count_},
              options_);
}

void CanSocket::mark_down() noexcept {
  if (link_up_) ++stats_.link_down_events;
  link_up_ = false;
}

bool CanSocket::interface_is_up() noexcept {
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface_.data(), iface_len_);
  if (ioctl(fd_, SIOCGIFFLAGS, &ifr) != 0) {
    last_errno_ = errno;
    return false;
  }
  return (ifr.ifr_flags & IFF_UP) != 0;
}

bool CanSocket::check_link() noexcept {
  if (fd_ < 0) return false;
  if (!interface_is_up()) {
    mark_down();
  } else if (!link_up_) {
    link_up_ = true;
    ++stats_.link_up_events;
  }
  return link_up_;
}

Status CanSocket::map_errno(int e) noexcept {
  last_errno_ = e;
  const Status s = status_from_errno(e);
  if (s == Status::interface_down || s == Status::no_such_interface) mark_down();
  if (s == Status::no_such_interface) needs_reopen_ = true;
  return s;
}

bool CanSocket::retry_after(int e, bool& retried_stale, Status& status) noexcept {
  if (e == EINTR) return true;
  // The kernel reports ENETDOWN once per socket (sk_err); if the interface is up again by
  // the time we read it, it is stale: consume it and read on.
  if (e == ENETDOWN && !retried_stale && interface_is_up()) {
    retried_stale = true;
    ++stats_.link_down_events;
    ++stats_.link_up_events;
    return true;
  }
  status = map_errno(e);
  if (status != Status::would_block && status != Status::interface_down && status != Status::no_such_interface) {
    ++stats_.rx_errors;
  }
  return false;
}

void CanSocket::take(const void* linux_frame, const void* msghdr_ptr, RawFrame& out) noexcept {
  const can_frame& cf = *static_cast<const can_frame*>(linux_frame);
  const msghdr& msg = *static_cast<const msghdr*>(msghdr_ptr);
  std::int64_t t = -1;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(const_cast<msghdr*>(&msg), c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      t = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    } else if (c->cmsg_type == SCM_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      t = static_cast<std::int64_t>(tv.tv_sec) * 1'000'000'000 + tv.tv_usec * 1000;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
      // Cumulative per socket, wraps at 2^32: add the difference.
      stats_.rx_queue_drops += static_cast<std::uint32_t>(drops - kernel_drops_);
      kernel_drops_ = drops;
    }
  }
  if (t < 0) {
    ++stats_.rx_no_timestamp;
    t = realtime_ns();
  }
  out = from_linux(cf, t);
  if (out.error_frame) {
    ++stats_.rx_error_frames;
    controller_.on_error_frame(out.id, out.data, out.dlc);
  } else {
    ++stats_.rx_frames;
  }
}

Status CanSocket::receive(RawFrame& out) noexcept {
  can_frame cf{};
  iovec iov{&cf, sizeof cf};
  alignas(cmsghdr) char control[kControlBytes];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  bool retried_stale = false;
  for (;;) {
    const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n < 0) {
      Status s = Status::ok;
      if (retry_after(errno, retried_stale, s)) continue;
      return s;
    }
    if (static_cast<std::size_t>(n) != sizeof cf || cf.len > CAN_MAX_DLEN) {
      ++stats_.rx_malformed;
      msg.msg_controllen = sizeof control;
      continue;
    }
    break;
  }
  take(&cf, &msg, out);
  return Status::ok;
}

Status CanSocket::poll_one(RawFrame& out) noexcept {
  if (fd_ < 0) return Status::not_open;
  if (needs_reopen_) return Status::no_such_interface;
  if (!link_up_ && !check_link()) return Status::interface_down;
  return receive(out);
}

DrainResult CanSocket::drain(std::span<RawFrame> out) noexcept {
  DrainResult r;
  if (fd_ < 0 || needs_reopen_) {
    r.status = fd_ < 0 ? Status::not_open : Status::no_such_interface;
    return r;
  }
  if (!link_up_ && !check_link()) {
    r.status = Status::interface_down;
    return r;
  }
  if (!batch_) {  // no batch buffers (their allocation failed in open): frame by frame
    while (r.count < out.size()) {
      const Status s = receive(out[r.count]);
      if (s != Status::ok) {
        r.status = s;
        return r;
      }
      ++r.count;
    }
    r.status = Status::ok;
    return r;
  }
  RxBatch& b = *batch_;
  bool retried_stale = false;
  while (r.count < out.size()) {
    const std::size_t want = std::min(kRxBatch, out.size() - r.count);
    for (std::size_t i = 0; i < want; ++i) {
      b.iov[i] = iovec{&b.frames[i], sizeof(can_frame)};
      msghdr& h = b.msgs[i].msg_hdr;
      h = msghdr{};
      h.msg_iov = &b.iov[i];
      h.msg_iovlen = 1;
      h.msg_control = b.control[i].bytes;
      h.msg_controllen = kControlBytes;
      b.msgs[i].msg_len = 0;
    }
    const int n = recvmmsg(fd_, b.msgs.data(), static_cast<unsigned>(want), MSG_DONTWAIT, nullptr);
    if (n < 0) {
      Status s = Status::ok;
      if (retry_after(errno, retried_stale, s)) continue;
      r.status = s;
      return r;
    }
    ++stats_.rx_batches;
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      if (b.msgs[k].msg_len != sizeof(can_frame) || b.frames[k].len > CAN_MAX_DLEN) {
        ++stats_.rx_malformed;
        continue;
      }
      take(&b.frames[k], &b.msgs[k].msg_hdr, out[r.count]);
      ++r.count;
    }
    // Fewer than asked: the queue is empty (a later error is reported by the next call).
    if (static_cast<std::size_t>(n) < want) {
      r.status = Status::would_block;
      return r;
    }
  }
  r.status = Status::ok;
  return r;
}

Status CanSocket::send(const RawFrame& f) noexcept {
  if (fd_ < 0) return Status::not_open;
  if (needs_reopen_) return Status::no_such_interface;
  if (f.dlc > CAN_MAX_DLEN) return Status::invalid_argument;
  const can_frame cf = to_linux(f);
  for (;;) {
    const ssize_t n = ::send(fd_, &cf, sizeof cf, MSG_DONTWAIT);
    if (n == static_cast<ssize_t>(sizeof cf)) {
      ++stats_.tx_frames;
      if (!link_up_) check_link();
      return Status::ok;
    }
    if (n >= 0) {
      ++stats_.tx_errors;
      return Status::io_error;
    }
    const int e = errno;
    if (e == EINTR) continue;
    if (e == EAGAIN) {
      last_errno_ = e;
      ++stats_.tx_would_block;
      return Status::tx_queue_full;
    }
    if (e == ENOBUFS) {
      last_errno_ = e;
      ++stats_.tx_no_buffers;
      return Status::tx_queue_full;
    }
    const Status s = map_errno(e);
    if (s != Status::interface_down && s != Status::no_such_interface) ++stats_.tx_errors;
    return s;
  }
}

}  // namespace derail::socketcan
