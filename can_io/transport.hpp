#pragma once
// The transport interface: how the node and the simulator put frames on a bus and take them
// off. Implementations: VirtualBus::Endpoint (in-process, virtual_bus.hpp) and
// SocketCanTransport (Linux SocketCAN raw socket, socketcan.hpp).
//
// Real-time rules (hold for every implementation; the node calls these in its 20 ms loop):
//  - receive() and send() never block, never throw and allocate nothing. Whatever goes wrong
//    comes back as a SendResult or shows in counters() and bus_errors().
//  - Setup (constructors, factories) may allocate and throws on failure, with a message that
//    names the interface and the remedy.
//  - One thread at a time per transport object. (VirtualBus endpoints may be used from
//    different threads, one thread per endpoint.)
// Guarantees:
//  - Frames come out of receive() in bus order, each with its receive time.
//  - A transport never receives the frames it sent itself (SocketCAN: CAN_RAW_RECV_OWN_MSGS
//    off). The node relies on this to tell foreign commands from its own.
//  - Error frames are never returned as data: they are decoded into bus_errors().
//  - Only frames passing the IdFilter given at setup are returned.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "can_io/can_error.hpp"
#include "ulc/common/can_frame.hpp"

namespace ulc::can_io {

enum class SendResult : std::uint8_t {
  sent,            ///< handed to the bus (SocketCAN: queued in the kernel)
  queue_full,      ///< transmit queue full (ENOBUFS / EAGAIN): not sent, try next cycle
  invalid_frame,   ///< check_frame() failed: not sent
  interface_down,  ///< ENETDOWN: the interface went down
  failed,          ///< another error; counters().last_errno has it
};

const char* describe(SendResult result) noexcept;

/// What a transport has counted since it was opened. All counts only ever grow.
struct TransportCounters {
  std::uint64_t rx_frames = 0;       ///< data frames returned by receive()
  std::uint64_t tx_frames = 0;       ///< frames send() handed to the bus
  std::uint64_t rx_dropped = 0;      ///< frames lost before receive() could take them (kernel
                                     ///< socket overflow, SO_RXQ_OVFL; full virtual-bus queue)
  std::uint64_t tx_queue_full = 0;   ///< send() results queue_full
  std::uint64_t tx_invalid = 0;      ///< send() results invalid_frame
  std::uint64_t tx_failed = 0;       ///< send() results interface_down or failed
  std::uint64_t rx_filtered = 0;     ///< frames received that the IdFilter rejected in user space
  std::uint64_t rx_malformed = 0;    ///< datagrams that are not a valid classic CAN frame
  std::uint64_t rx_failed = 0;       ///< receive syscalls that failed (not EAGAIN)
  std::uint64_t rx_time_fallback = 0;  ///< frames stamped with the receive() time because the
                                       ///< kernel timestamp was missing or in the future
  std::uint64_t error_frames = 0;    ///< error frames received (classes in bus_errors())
  int last_errno = 0;                ///< errno of the last failed syscall, 0 if none
};

class Transport {
 public:
  virtual ~Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  /// Moves waiting data frames into out[0, capacity), oldest first, and returns how many.
  /// Returns less than `capacity` only when nothing more was waiting. Never blocks.
  virtual std::size_t receive(TimedFrame* out, std::size_t capacity) noexcept = 0;

  /// Sends one frame without waiting. A full queue is reported, never waited on.
  virtual SendResult send(const CanFrame& frame) noexcept = 0;

  /// Sends frames[0, n) in order without waiting, as n send() calls would (each frame's result in
  /// results[i], the same counters), and returns how many were sent. The default calls send();
  /// SocketCAN hands the batch to the kernel in one sendmmsg (one system call per cycle).
  virtual std::size_t send_batch(const CanFrame* frames, std::size_t n, SendResult* results) noexcept {
    std::size_t sent = 0;
    for (std::size_t i = 0; i < n; ++i) {
      results[i] = send(frames[i]);
      if (results[i] == SendResult::sent) ++sent;
    }
    return sent;
  }

  /// A descriptor that polls readable (POLLIN) while frames may be waiting, or -1 if there is
  /// none. Edge cases are allowed to wake the poll spuriously; receive() then returns 0.
  virtual int poll_fd() const noexcept = 0;

  /// Interface name (SocketCAN) or endpoint name (virtual bus); used in candump records.
  const std::string& name() const noexcept { return name_; }
  const TransportCounters& counters() const noexcept { return counters_; }
  const BusErrors& bus_errors() const noexcept { return bus_errors_; }

 protected:
  explicit Transport(std::string name) : name_(std::move(name)) {}

  /// Counts an error frame received from the bus and decodes it into bus_errors().
  void record_error_frame(const CanFrame& frame) noexcept {
    ++counters_.error_frames;
    bus_errors_.record(decode_error_frame(frame));
  }

  TransportCounters counters_;
  BusErrors bus_errors_;

 private:
  std::string name_;
};

}  // namespace ulc::can_io
