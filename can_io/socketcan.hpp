#pragma once
// SocketCAN transport: a CAN_RAW socket bound to one interface (can0, vcan0, ...).
//
// Setup (SocketCanTransport::open, may throw CanSetupError with a message naming the
// interface and the remedy):
//   socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW)  no AF_CAN -> "this kernel has no SocketCAN..."
//   SIOCGIFINDEX / SIOCGIFHWADDR / SIOCGIFFLAGS         missing, not CAN, or down -> named error
//   CAN_RAW_FILTER      the IdFilter's ids (kernel drops everything else)
//   CAN_RAW_ERR_FILTER  error classes to report (all by default)
//   CAN_RAW_RECV_OWN_MSGS = 0   never receive our own frames (the kernel default, made explicit)
//   SO_TIMESTAMPNS, SO_RXQ_OVFL, SO_RCVBUF (sized below)   (enable_receive_metadata)
//   bind to the interface index
// I/O (receive/send, on the already-open descriptor; never blocks, throws or allocates):
//   receive: recvmmsg in batches of kBatch; each datagram is one struct can_frame; the kernel
//     receive time comes from the SO_TIMESTAMPNS control message (CLOCK_REALTIME) and is moved
//     onto CLOCK_MONOTONIC by default; the SO_RXQ_OVFL message gives the socket's cumulative
//     drop count. Error frames are decoded into bus_errors(); frames the IdFilter rejects are
//     counted in rx_filtered (zero when the kernel filter works) and never returned.
//   send: one struct can_frame with MSG_DONTWAIT. ENOBUFS (the interface's queue is full) and
//     EAGAIN (the socket's send buffer is full) give queue_full: the frame is not sent and the
//     caller decides next cycle; ENETDOWN gives interface_down.
//   send_batch: the cycle's frames in one sendmmsg (one struct can_frame per message), with the
//     results and counters of one send() per frame: sendmmsg stops at the first message that
//     fails, so that message gets the call's errno (as send() would) and the rest go in the next
//     sendmmsg; a full queue therefore costs one call per remaining frame, as send() did.
// Because setup and I/O are separate, the I/O is tested on an AF_UNIX datagram socketpair,
// which carries struct can_frame datagrams exactly as a raw CAN socket does.

#include <linux/can.h>
#include <sys/socket.h>
#include <sys/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

#include "can_io/id_filter.hpp"
#include "can_io/transport.hpp"

namespace ulc::can_io {

/// ulc::CanFrame -> struct can_frame (the caller has checked check_frame()).
can_frame to_can_frame(const CanFrame& f) noexcept;

/// struct can_frame -> ulc::CanFrame. False (out unspecified) if can_dlc > 8, or a standard
/// id has bits above 0x7FF, or an error frame also carries the EFF or RTR flag.
bool from_can_frame(const can_frame& in, CanFrame& out) noexcept;

/// What the control messages of one received datagram carried.
struct RxControl {
  bool has_time = false;
  std::int64_t time_ns = 0;  ///< SO_TIMESTAMPNS / SO_TIMESTAMP: kernel receive time, CLOCK_REALTIME
  bool has_drop_count = false;
  std::uint32_t drop_count = 0;  ///< SO_RXQ_OVFL: frames the socket has dropped since it opened
};

/// Reads the control messages of a received msghdr. Pure; unknown messages are skipped.
RxControl parse_rx_control(const msghdr& msg) noexcept;

/// Turns SO_RXQ_OVFL's cumulative 32-bit count into new drops since the last datagram.
struct DropCounter {
  std::uint32_t last = 0;
  /// New drops since the previous call (modulo 2^32, so a wrapped counter still counts right).
  std::uint32_t update(std::uint32_t cumulative) noexcept {
    const std::uint32_t delta = cumulative - last;
    last = cumulative;
    return delta;
  }
};

/// Which clock receive timestamps are given on.
enum class TimeBase : std::uint8_t {
  monotonic,  ///< CLOCK_MONOTONIC, as ulc_node's loop (kernel stamps are shifted onto it)
  realtime,   ///< CLOCK_REALTIME, the kernel's own stamps (what candump logs)
};

// Receive-buffer sizing. ulc_node drains its socket once per 20 ms cycle (apps/ulc_node/
// node_loop.hpp), so the socket must hold every frame that can arrive between two drains, with
// room for a late wake-up. The kernel queues a frame while the bytes already queued are below
// the socket's receive buffer (sk_rcvbuf, what getsockopt(SO_RCVBUF) reports: twice the value
// given to setsockopt, capped by net.core.rmem_max), each frame costing its sk_buff's truesize.
// Worst case, every frame passes the filter (a babbling sender on one of our ids) and is as
// short as a frame can be:
//   shortest frame      47 bits on the wire (standard id, no data, no stuff bits, 3-bit IFS)
//   frames per second   500,000 / 47 = 10,638 (a full bus of 8-byte frames is 111 bits: 4,505)
//   cost per frame      768 bytes (x86-64: sk_buff 256 + skb_shared_info 320 + 192 of data
//                       head, the smallest slab a CAN skb fits)
//   window              50 ms: the 20 ms cycle, plus one wake-up up to 30 ms late
//   buffer              ceil(10,638 * 0.050) = 532 frames * 768 = 408,576 bytes
// That fits the kernel's default cap (rmem_max 212,992, doubled: 425,984), so no privilege is
// needed. At 4,505 frames/s the same buffer holds 118 ms. A smaller buffer granted (a lower
// rmem_max) is visible in SocketCanTransport::receive_buffer_bytes(); what overflows anyway is
// counted (SO_RXQ_OVFL -> TransportCounters::rx_dropped).
inline constexpr std::int64_t kBusBitrate = 500'000;
inline constexpr std::int64_t kShortestFrameBits = 47;
inline constexpr std::int64_t kWorstCaseFramesPerSecond = kBusBitrate / kShortestFrameBits;
inline constexpr std::int64_t kQueuedFrameBytes = 768;
inline constexpr std::int64_t kReceiveWindowNs = 50'000'000;

/// The receive buffer (sk_rcvbuf bytes) that holds `window_ns` of the worst-case bus.
constexpr int receive_buffer_for(std::int64_t window_ns) noexcept {
  const std::int64_t frames = (kWorstCaseFramesPerSecond * window_ns + 999'999'999) / 1'000'000'000;
  return static_cast<int>(frames * kQueuedFrameBytes);
}
/// How many worst-case frames a receive buffer of `sk_rcvbuf_bytes` holds.
constexpr std::int64_t frames_held(int sk_rcvbuf_bytes) noexcept {
  return sk_rcvbuf_bytes / kQueuedFrameBytes;
}
inline constexpr int kReceiveBufferBytes = receive_buffer_for(kReceiveWindowNs);
static_assert(kReceiveBufferBytes == 408'576, "the sizing documented above");

struct SocketCanOptions {
  IdFilter filter;                           ///< ids to receive (kernel and user space); default all
  can_err_mask_t error_mask = CAN_ERR_MASK;  ///< CAN_RAW_ERR_FILTER classes; default all
  /// The receive buffer wanted, as getsockopt(SO_RCVBUF) reports it (sizing above); 0 keeps the
  /// kernel default.
  int receive_buffer_bytes = kReceiveBufferBytes;
  TimeBase time_base = TimeBase::monotonic;
};

/// Why SocketCAN setup failed. what() is a complete sentence with the remedy.
class CanSetupError : public std::runtime_error {
 public:
  enum class Reason : std::uint8_t {
    no_socketcan,        ///< socket(PF_CAN) fails with EAFNOSUPPORT / EPROTONOSUPPORT
    bad_interface_name,  ///< empty or over 15 characters
    no_such_interface,   ///< ENODEV from SIOCGIFINDEX
    not_can_interface,   ///< the link type is not ARPHRD_CAN
    interface_down,      ///< IFF_UP not set
    too_many_filters,    ///< more ids than the kernel's CAN_RAW_FILTER_MAX (512)
    system_call,         ///< another call failed; error_number() has errno
  };

  CanSetupError(Reason reason, const std::string& iface, const char* step, int error_number);

  Reason reason() const noexcept { return reason_; }
  int error_number() const noexcept { return errno_; }

  /// The message for a reason (pure; what() is this).
  static std::string message(Reason reason, const std::string& iface, const char* step, int error_number);

 private:
  Reason reason_;
  int errno_;
};

/// The kernel's CAN_RAW_FILTER_MAX: most filters one socket may have.
inline constexpr std::size_t kMaxKernelFilters = 512;

/// Opens and configures a raw CAN socket bound to `iface` (every setup step above). Returns
/// the descriptor, owned by the caller. Throws CanSetupError.
int open_can_raw_socket(const std::string& iface, const SocketCanOptions& options);

/// The SOL_SOCKET options the receive path reads: SO_TIMESTAMPNS, SO_RXQ_OVFL, and, if
/// receive_buffer_bytes > 0, SO_RCVBUF = half of it (the kernel doubles it for its overhead, so
/// getsockopt then reports receive_buffer_bytes, or less where net.core.rmem_max caps it). Works
/// on any socket (the tests use a socketpair). Throws CanSetupError(system_call).
void enable_receive_metadata(int fd, const std::string& iface, int receive_buffer_bytes);

/// getsockopt(SO_RCVBUF): the receive buffer the kernel granted, in bytes; -1 if it fails.
int receive_buffer_bytes(int fd) noexcept;

class SocketCanTransport final : public Transport {
 public:
  /// The send syscalls, replaceable so that tests can inject ENOBUFS or ENETDOWN.
  using SendFunction = ssize_t (*)(int fd, const void* buf, std::size_t len, int flags);
  using SendManyFunction = int (*)(int fd, mmsghdr* msgs, unsigned int n, int flags);

  static constexpr std::size_t kBatch = 32;  ///< datagrams per recvmmsg call

  /// Opens `iface` (open_can_raw_socket) and wraps it. Throws CanSetupError.
  static std::unique_ptr<SocketCanTransport> open(const std::string& iface, SocketCanOptions options = {});

  /// Takes ownership of `fd`, an already set-up socket carrying struct can_frame datagrams.
  /// Throws std::invalid_argument if fd < 0.
  SocketCanTransport(int fd, std::string name, SocketCanOptions options, SendFunction send_fn = &::send,
                     SendManyFunction send_many_fn = &::sendmmsg);
  ~SocketCanTransport() override;

  std::size_t receive(TimedFrame* out, std::size_t capacity) noexcept override;
  /// Error frames and frames failing check_frame() are refused as invalid_frame.
  SendResult send(const CanFrame& frame) noexcept override;
  /// One sendmmsg per kBatch valid frames (invalid ones are refused as send() refuses them).
  std::size_t send_batch(const CanFrame* frames, std::size_t n, SendResult* results) noexcept override;
  int poll_fd() const noexcept override { return fd_; }
  /// The receive buffer the kernel granted (getsockopt(SO_RCVBUF)); -1 if it cannot say.
  int receive_buffer_bytes() const noexcept { return can_io::receive_buffer_bytes(fd_); }

 private:
  // Room for SO_TIMESTAMPNS (or SO_TIMESTAMP) plus SO_RXQ_OVFL, with slack for the kernel
  // adding a message we did not ask for (it is skipped, or MSG_CTRUNC if it does not fit).
  static constexpr std::size_t kControlBytes =
      CMSG_SPACE(sizeof(struct timespec)) + CMSG_SPACE(sizeof(std::uint32_t)) + 64;

  /// Counts and refuses an error frame or a frame failing check_frame(); false for the others.
  bool refused(const CanFrame& frame) noexcept;
  /// Counts a datagram of `bytes` the kernel took and gives its result (short: failed).
  SendResult written(std::size_t bytes) noexcept;
  /// Counts a send that failed with err and gives its result.
  SendResult send_failed(int err) noexcept;
  /// Sets what the kernel overwrites in a received message back for the next recvmmsg (the
  /// control buffer's length, the flags, the datagram length); the kernel leaves the messages it
  /// did not fill as they were, so after a call only the filled ones need it.
  static void ready_message(mmsghdr& msg) noexcept;
  void take(const mmsghdr& msg, const can_frame& raw, std::int64_t now_ns, std::int64_t shift_ns,
            TimedFrame* out, std::size_t& n) noexcept;

  int fd_;
  IdFilter filter_;
  TimeBase time_base_;
  SendFunction send_fn_;
  SendManyFunction send_many_fn_;
  DropCounter drops_;
  std::array<can_frame, kBatch> frames_{};
  std::array<iovec, kBatch> iov_{};
  std::array<mmsghdr, kBatch> msgs_{};
  struct alignas(cmsghdr) ControlBuffer {
    unsigned char bytes[kControlBytes];
  };
  std::array<ControlBuffer, kBatch> control_{};
  // send_batch's messages: one struct can_frame each, and which input frame it carries.
  std::array<can_frame, kBatch> tx_frames_{};
  std::array<iovec, kBatch> tx_iov_{};
  std::array<mmsghdr, kBatch> tx_msgs_{};
  std::array<std::size_t, kBatch> tx_index_{};
};

}  // namespace ulc::can_io
