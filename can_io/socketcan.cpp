#include "can_io/socketcan.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <net/if_arp.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "can_io/frame_check.hpp"

namespace ulc::can_io {
namespace {

constexpr std::int64_t kNsPerSec = 1'000'000'000;

std::int64_t clock_ns(clockid_t clock) noexcept {
  timespec ts{};
  ::clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
}

// RAII for the descriptor while setup may still throw.
struct FdGuard {
  int fd;
  ~FdGuard() {
    if (fd >= 0) ::close(fd);
  }
  int release() noexcept {
    const int f = fd;
    fd = -1;
    return f;
  }
};

void set_option(int fd, int level, int name, const void* value, socklen_t size, const std::string& iface,
                const char* step) {
  if (::setsockopt(fd, level, name, value, size) != 0) {
    throw CanSetupError(CanSetupError::Reason::system_call, iface, step, errno);
  }
}

void fill_ifreq(ifreq& ifr, const std::string& iface) noexcept {
  std::memset(&ifr, 0, sizeof ifr);
  std::memcpy(ifr.ifr_name, iface.data(), iface.size());  // size < IFNAMSIZ checked before
}

}  // namespace

// --- frame conversion ------------------------------------------------------------------------

can_frame to_can_frame(const CanFrame& f) noexcept {
  can_frame out{};
  out.can_id = raw_can_id(f);
  out.can_dlc = f.len;
  if (!f.remote) std::memcpy(out.data, f.data.data(), f.len);
  return out;
}

bool from_can_frame(const can_frame& in, CanFrame& out) noexcept {
  if (in.can_dlc > kMaxDataLen) return false;
  out = CanFrame{};
  const canid_t raw = in.can_id;
  out.len = in.can_dlc;
  if ((raw & CAN_ERR_FLAG) != 0) {
    if ((raw & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0) return false;
    out.error = true;
    out.id = raw & CAN_ERR_MASK;
  } else if ((raw & CAN_EFF_FLAG) != 0) {
    out.extended = true;
    out.id = raw & CAN_EFF_MASK;
  } else {
    if ((raw & CAN_EFF_MASK) > CAN_SFF_MASK) return false;
    out.id = raw & CAN_SFF_MASK;
  }
  out.remote = (raw & CAN_RTR_FLAG) != 0;
  if (!out.remote) std::memcpy(out.data.data(), in.data, out.len);  // bytes past len stay zero
  return true;
}

// --- control messages ------------------------------------------------------------------------

RxControl parse_rx_control(const msghdr& msg) noexcept {
  RxControl rc;
  // CMSG_NXTHDR takes a non-const msghdr; it only reads it.
  msghdr& m = const_cast<msghdr&>(msg);
  // CMSG_NXTHDR (glibc 2.36, Debian 12) does not check that a cmsg_len stays within msg_controllen (a
  // message the kernel truncated, MSG_CTRUNC): one that runs past it ends the walk, unread.
  const auto* const end = static_cast<const unsigned char*>(msg.msg_control) + msg.msg_controllen;
  for (cmsghdr* c = CMSG_FIRSTHDR(&m); c != nullptr; c = CMSG_NXTHDR(&m, c)) {
    if (c->cmsg_len < CMSG_LEN(0) ||
        c->cmsg_len > static_cast<std::size_t>(end - reinterpret_cast<const unsigned char*>(c))) {
      break;
    }
    if (c->cmsg_level != SOL_SOCKET) continue;
    const std::size_t payload = c->cmsg_len - CMSG_LEN(0);
    if (c->cmsg_type == SO_TIMESTAMPNS && payload >= sizeof(timespec)) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      rc.has_time = true;
      rc.time_ns = static_cast<std::int64_t>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
    } else if (c->cmsg_type == SO_TIMESTAMP && payload >= sizeof(timeval)) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      rc.has_time = true;
      rc.time_ns = static_cast<std::int64_t>(tv.tv_sec) * kNsPerSec + static_cast<std::int64_t>(tv.tv_usec) * 1000;
    } else if (c->cmsg_type == SO_RXQ_OVFL && payload >= sizeof(std::uint32_t)) {
      std::memcpy(&rc.drop_count, CMSG_DATA(c), sizeof rc.drop_count);
      rc.has_drop_count = true;
    }
  }
  return rc;
}

// --- setup -----------------------------------------------------------------------------------

CanSetupError::CanSetupError(Reason reason, const std::string& iface, const char* step, int error_number)
    : std::runtime_error(message(reason, iface, step, error_number)), reason_(reason), errno_(error_number) {}

std::string CanSetupError::message(Reason reason, const std::string& iface, const char* step, int error_number) {
  const std::string os = error_number != 0 ? std::string(" [") + step + ": " + std::strerror(error_number) + "]" : "";
  switch (reason) {
    case Reason::no_socketcan:
      return "cannot open CAN interface '" + iface +
             "': this kernel has no SocketCAN support (modprobe can can_raw; vcan for a virtual bus)" + os;
    case Reason::bad_interface_name:
      return "CAN interface name '" + iface + "' must be 1 to 15 characters (IFNAMSIZ - 1)";
    case Reason::no_such_interface:
      return "CAN interface '" + iface +
             "' does not exist (see 'ip link'; for a virtual bus: ip link add dev vcan0 type vcan && "
             "ip link set up vcan0)" + os;
    case Reason::not_can_interface:
      return "interface '" + iface + "' is not a CAN interface (its link type is not ARPHRD_CAN)";
    case Reason::interface_down:
      return "CAN interface '" + iface + "' is down (ip link set up " + iface +
             "; a hardware controller also needs a bitrate: ip link set " + iface + " type can bitrate 500000)";
    case Reason::too_many_filters:
      return "CAN interface '" + iface + "': more receive filter ids than the kernel's limit of 512";
    case Reason::system_call:
      return "CAN interface '" + iface + "': setup failed" + os;
  }
  return "CAN interface '" + iface + "': setup failed" + os;
}

void enable_receive_metadata(int fd, const std::string& iface, int receive_buffer_bytes) {
  const int one = 1;
  set_option(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one, iface, "setsockopt(SO_TIMESTAMPNS)");
  set_option(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one, iface, "setsockopt(SO_RXQ_OVFL)");
  if (receive_buffer_bytes > 0) {
    const int request = (receive_buffer_bytes + 1) / 2;  // the kernel doubles it
    set_option(fd, SOL_SOCKET, SO_RCVBUF, &request, sizeof request, iface, "setsockopt(SO_RCVBUF)");
  }
}

int receive_buffer_bytes(int fd) noexcept {
  int bytes = 0;
  socklen_t size = sizeof bytes;
  return ::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, &size) == 0 ? bytes : -1;
}

int open_can_raw_socket(const std::string& iface, const SocketCanOptions& options) {
  using Reason = CanSetupError::Reason;
  if (iface.empty() || iface.size() >= IFNAMSIZ) throw CanSetupError(Reason::bad_interface_name, iface, "", 0);
  const std::vector<can_filter> filters = options.filter.kernel_filters();
  if (filters.size() > kMaxKernelFilters) throw CanSetupError(Reason::too_many_filters, iface, "", 0);

  FdGuard sock{::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW)};
  if (sock.fd < 0) {
    const int err = errno;
    const bool no_can = err == EAFNOSUPPORT || err == EPROTONOSUPPORT || err == ESOCKTNOSUPPORT;
    throw CanSetupError(no_can ? Reason::no_socketcan : Reason::system_call, iface,
                        "socket(PF_CAN, SOCK_RAW, CAN_RAW)", err);
  }

  ifreq ifr{};
  fill_ifreq(ifr, iface);
  if (::ioctl(sock.fd, SIOCGIFINDEX, &ifr) != 0) {
    const int err = errno;
    throw CanSetupError(err == ENODEV ? Reason::no_such_interface : Reason::system_call, iface, "SIOCGIFINDEX", err);
  }
  const int ifindex = ifr.ifr_ifindex;

  fill_ifreq(ifr, iface);
  if (::ioctl(sock.fd, SIOCGIFHWADDR, &ifr) != 0) {
    throw CanSetupError(Reason::system_call, iface, "SIOCGIFHWADDR", errno);
  }
  if (ifr.ifr_hwaddr.sa_family != ARPHRD_CAN) throw CanSetupError(Reason::not_can_interface, iface, "", 0);

  fill_ifreq(ifr, iface);
  if (::ioctl(sock.fd, SIOCGIFFLAGS, &ifr) != 0) {
    throw CanSetupError(Reason::system_call, iface, "SIOCGIFFLAGS", errno);
  }
  if ((ifr.ifr_flags & IFF_UP) == 0) throw CanSetupError(Reason::interface_down, iface, "", 0);

  if (!filters.empty()) {
    set_option(sock.fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
               static_cast<socklen_t>(filters.size() * sizeof(can_filter)), iface, "setsockopt(CAN_RAW_FILTER)");
  }
  const can_err_mask_t err_mask = options.error_mask;
  set_option(sock.fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask, iface,
             "setsockopt(CAN_RAW_ERR_FILTER)");
  const int off = 0;
  set_option(sock.fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &off, sizeof off, iface,
             "setsockopt(CAN_RAW_RECV_OWN_MSGS)");
  enable_receive_metadata(sock.fd, iface, options.receive_buffer_bytes);

  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(sock.fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int err = errno;
    throw CanSetupError(err == ENODEV ? Reason::no_such_interface : Reason::system_call, iface, "bind", err);
  }
  return sock.release();
}

// --- transport -------------------------------------------------------------------------------

std::unique_ptr<SocketCanTransport> SocketCanTransport::open(const std::string& iface, SocketCanOptions options) {
  const int fd = open_can_raw_socket(iface, options);
  return std::make_unique<SocketCanTransport>(fd, iface, std::move(options));
}

// cppcheck-suppress passedByValue ; by value on purpose: options.filter (a vector) is moved from
SocketCanTransport::SocketCanTransport(int fd, std::string name, SocketCanOptions options, SendFunction send_fn,
                                       SendManyFunction send_many_fn)
    : Transport(std::move(name)),
      fd_(fd),
      filter_(std::move(options.filter)),
      time_base_(options.time_base),
      send_fn_(send_fn),
      send_many_fn_(send_many_fn) {
  if (fd_ < 0) throw std::invalid_argument("SocketCanTransport '" + this->name() + "': invalid descriptor");
  if (send_fn_ == nullptr) send_fn_ = &::send;
  if (send_many_fn_ == nullptr) send_many_fn_ = &::sendmmsg;
  for (std::size_t k = 0; k < kBatch; ++k) {
    iov_[k].iov_base = &frames_[k];
    iov_[k].iov_len = sizeof(can_frame);
    msgs_[k].msg_hdr.msg_iov = &iov_[k];
    msgs_[k].msg_hdr.msg_iovlen = 1;
    msgs_[k].msg_hdr.msg_control = control_[k].bytes;
    ready_message(msgs_[k]);
    tx_iov_[k].iov_base = &tx_frames_[k];
    tx_iov_[k].iov_len = sizeof(can_frame);
    tx_msgs_[k].msg_hdr.msg_iov = &tx_iov_[k];
    tx_msgs_[k].msg_hdr.msg_iovlen = 1;
  }
}

SocketCanTransport::~SocketCanTransport() { ::close(fd_); }

bool SocketCanTransport::refused(const CanFrame& frame) noexcept {
  if (!frame.error && check_frame(frame) == FrameFault::none) return false;
  ++counters_.tx_invalid;
  return true;
}

SendResult SocketCanTransport::send(const CanFrame& frame) noexcept {
  if (refused(frame)) return SendResult::invalid_frame;
  const can_frame raw = to_can_frame(frame);
  ssize_t n = send_fn_(fd_, &raw, sizeof raw, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n < 0 && errno == EINTR) n = send_fn_(fd_, &raw, sizeof raw, MSG_DONTWAIT | MSG_NOSIGNAL);
  return n < 0 ? send_failed(errno) : written(static_cast<std::size_t>(n));
}

SendResult SocketCanTransport::written(std::size_t bytes) noexcept {
  if (bytes != sizeof(can_frame)) return send_failed(EMSGSIZE);  // a short datagram: not on the bus
  ++counters_.tx_frames;
  return SendResult::sent;
}

SendResult SocketCanTransport::send_failed(int err) noexcept {
  counters_.last_errno = err;
  if (err == ENOBUFS || err == EAGAIN || err == EWOULDBLOCK) {
    ++counters_.tx_queue_full;
    return SendResult::queue_full;
  }
  ++counters_.tx_failed;
  return err == ENETDOWN ? SendResult::interface_down : SendResult::failed;
}

std::size_t SocketCanTransport::send_batch(const CanFrame* frames, std::size_t n, SendResult* results) noexcept {
  std::size_t sent = 0;
  std::size_t i = 0;
  while (i < n) {
    // Stage up to kBatch valid frames; invalid ones are refused here, as send() refuses them.
    std::size_t staged = 0;
    for (; i < n && staged < kBatch; ++i) {
      if (refused(frames[i])) {
        results[i] = SendResult::invalid_frame;
        continue;
      }
      tx_frames_[staged] = to_can_frame(frames[i]);
      tx_index_[staged] = i;
      ++staged;
    }
    std::size_t at = 0;
    bool retried = false;
    while (at < staged) {
      const int got = send_many_fn_(fd_, &tx_msgs_[at], static_cast<unsigned>(staged - at), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (got < 0 && errno == EINTR && !retried) {  // once per message, as send()
        retried = true;
        continue;
      }
      retried = false;
      if (got <= 0) {  // the message at `at` failed; sendmmsg reports only the first failure
        results[tx_index_[at]] = send_failed(got < 0 ? errno : EIO);
        ++at;
        continue;
      }
      for (std::size_t k = at; k < at + static_cast<std::size_t>(got); ++k) {
        results[tx_index_[k]] = written(tx_msgs_[k].msg_len);
        if (results[tx_index_[k]] == SendResult::sent) ++sent;
      }
      at += static_cast<std::size_t>(got);
    }
  }
  return sent;
}

void SocketCanTransport::ready_message(mmsghdr& msg) noexcept {
  msg.msg_hdr.msg_controllen = kControlBytes;
  msg.msg_hdr.msg_flags = 0;
  msg.msg_len = 0;
}

void SocketCanTransport::take(const mmsghdr& msg, const can_frame& raw, std::int64_t now_ns, std::int64_t shift_ns,
                              TimedFrame* out, std::size_t& n) noexcept {
  const RxControl rc = parse_rx_control(msg.msg_hdr);
  if (rc.has_drop_count) counters_.rx_dropped += drops_.update(rc.drop_count);
  if (msg.msg_len != sizeof(can_frame) || (msg.msg_hdr.msg_flags & MSG_TRUNC) != 0) {
    ++counters_.rx_malformed;
    return;
  }
  CanFrame f;
  if (!from_can_frame(raw, f)) {
    ++counters_.rx_malformed;
    return;
  }
  if (f.error) {
    record_error_frame(f);
    return;
  }
  if (!filter_.accepts(f)) {
    ++counters_.rx_filtered;
    return;
  }
  std::int64_t t = rc.has_time ? rc.time_ns + shift_ns : now_ns;
  if (!rc.has_time || t > now_ns) {
    t = now_ns;
    ++counters_.rx_time_fallback;
  }
  out[n++] = TimedFrame{t, f};
  ++counters_.rx_frames;
}

std::size_t SocketCanTransport::receive(TimedFrame* out, std::size_t capacity) noexcept {
  std::size_t n = 0;
  while (n < capacity) {
    // Every datagram yields at most one frame, so asking for capacity - n never overfills out.
    // Every message is ready for the kernel (control length, flags and length as set by
    // ready_message()): the kernel writes only the ones it fills, which are made ready again below.
    const std::size_t want = std::min(kBatch, capacity - n);
    const int got = ::recvmmsg(fd_, msgs_.data(), static_cast<unsigned>(want), MSG_DONTWAIT, nullptr);
    if (got < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      if (err != EAGAIN && err != EWOULDBLOCK) {
        ++counters_.rx_failed;
        counters_.last_errno = err;
      }
      break;
    }
    // Kernel stamps are CLOCK_REALTIME. Read both clocks after the datagrams arrived so that
    // every stamp is in the past; shift = monotonic - realtime moves a stamp onto CLOCK_MONOTONIC.
    const std::int64_t real_now = clock_ns(CLOCK_REALTIME);
    const std::int64_t now = time_base_ == TimeBase::monotonic ? clock_ns(CLOCK_MONOTONIC) : real_now;
    const std::int64_t shift = now - real_now;
    for (std::size_t k = 0; k < static_cast<std::size_t>(got); ++k) {
      take(msgs_[k], frames_[k], now, shift, out, n);
      ready_message(msgs_[k]);
    }
    if (static_cast<std::size_t>(got) < want) break;  // the socket is drained
  }
  return n;
}

}  // namespace ulc::can_io
