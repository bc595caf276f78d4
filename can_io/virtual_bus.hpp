#pragma once
// An in-process CAN bus: the simulator on one endpoint, the node on another, test probes on
// more. It behaves like SocketCAN raw sockets on one interface:
//  - A frame sent on one endpoint is delivered to every OTHER endpoint, never back to its
//    sender (CAN_RAW_RECV_OWN_MSGS off).
//  - Every endpoint sees all frames in the same order: the order of send() calls.
//  - Each frame is stamped once, when sent, with the bus clock (the caller's clock: simulated
//    time in the simulator, CLOCK_MONOTONIC in real time).
//  - Each endpoint has a bounded queue, preallocated when it is attached. When it is full the
//    new frame is dropped for that endpoint and counted in its counters().rx_dropped, as the
//    kernel drops into a full socket buffer; the sender is not told (a bus does not know).
//  - Each endpoint's IdFilter works like a kernel filter: rejected frames are never queued.
//  - An error frame sent on the bus plays a controller's error report: the other endpoints
//    count it in bus_errors(), never receive it as data. (SocketCAN refuses to send them.)
//  - poll_fd() is an eventfd that is readable while the endpoint's queue is not empty, from the
//    first poll_fd() call on ("arming" the endpoint). An endpoint nobody has asked for its
//    descriptor is never signalled, so a single-threaded user that only calls receive() (the
//    simulator, ulc_node --sim --fast, which drains at its deadlines) costs no system call per
//    frame: send() and receive() are then plain memory operations under the mutex.
//  - send() never reports queue_full: the bus has no transmit queue.
//
// Threads: the bus is guarded by one mutex held for the O(endpoints) work of one send or one
// receive, so the simulator and the node may run in different threads, one endpoint each.
// Attach every endpoint before traffic starts; endpoints live as long as the bus.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "can_io/id_filter.hpp"
#include "can_io/transport.hpp"

namespace ulc::can_io {

/// Options of one VirtualBus endpoint.
struct VirtualEndpointOptions {
  std::size_t queue_capacity = 1024;  ///< frames that may wait in receive order (>= 1)
  IdFilter filter;                    ///< which data frames this endpoint receives (default all)
};

class VirtualBus {
 public:
  /// The bus clock: returns "now" in nanoseconds.
  using Clock = std::function<std::int64_t()>;

  using EndpointOptions = VirtualEndpointOptions;

  class Endpoint;

  /// Throws std::invalid_argument if `now_ns` is empty.
  explicit VirtualBus(Clock now_ns);
  ~VirtualBus();
  VirtualBus(const VirtualBus&) = delete;
  VirtualBus& operator=(const VirtualBus&) = delete;

  /// Adds an endpoint (setup: allocates its queue, opens its eventfd). Throws
  /// std::invalid_argument for a zero capacity, std::system_error if eventfd fails.
  Endpoint& attach(std::string name, EndpointOptions options = {});

 private:
  Clock now_ns_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

class VirtualBus::Endpoint final : public Transport {
 public:
  ~Endpoint() override;

  std::size_t receive(TimedFrame* out, std::size_t capacity) noexcept override;
  /// Delivers to every other endpoint; invalid_frame if check_frame() fails, else sent.
  SendResult send(const CanFrame& frame) noexcept override;
  /// Arms the endpoint (see above): from now on the eventfd is readable exactly while frames
  /// wait, including frames already waiting at this call.
  int poll_fd() const noexcept override;

  /// Frames waiting in this endpoint's queue.
  std::size_t waiting() const noexcept;

 private:
  friend class VirtualBus;
  Endpoint(VirtualBus& bus, std::string name, EndpointOptions options);
  void deliver_locked(const TimedFrame& frame) noexcept;
  void signal_locked() const noexcept;  ///< makes the eventfd readable (under the mutex)

  VirtualBus& bus_;
  IdFilter filter_;
  std::vector<TimedFrame> ring_;
  std::size_t head_ = 0;   ///< index of the oldest waiting frame
  std::size_t count_ = 0;  ///< frames waiting
  std::uint64_t dropped_pending_ = 0;  ///< drops not yet moved into counters_ (under the mutex)
  int event_fd_ = -1;
  // Under the bus mutex. mutable: poll_fd() is const in the Transport interface.
  mutable bool armed_ = false;      ///< poll_fd() has been called: signal the eventfd
  mutable bool signalled_ = false;  ///< the eventfd's counter is non-zero
};

}  // namespace ulc::can_io
