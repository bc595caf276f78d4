#include "can_io/virtual_bus.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <system_error>

#include "can_io/frame_check.hpp"

namespace ulc::can_io {

VirtualBus::VirtualBus(Clock now_ns) : now_ns_(std::move(now_ns)) {
  if (!now_ns_) throw std::invalid_argument("VirtualBus: the clock function is empty");
}

VirtualBus::~VirtualBus() = default;

VirtualBus::Endpoint& VirtualBus::attach(std::string name, EndpointOptions options) {
  if (options.queue_capacity == 0) {
    throw std::invalid_argument("VirtualBus endpoint '" + name + "': queue_capacity must be at least 1");
  }
  std::unique_ptr<Endpoint> ep(new Endpoint(*this, std::move(name), std::move(options)));
  const std::lock_guard<std::mutex> lock(mutex_);
  endpoints_.push_back(std::move(ep));
  return *endpoints_.back();
}

VirtualBus::Endpoint::Endpoint(VirtualBus& bus, std::string name, EndpointOptions options)
    : Transport(std::move(name)),
      bus_(bus),
      filter_(std::move(options.filter)),
      ring_(options.queue_capacity) {
  event_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (event_fd_ < 0) {
    throw std::system_error(errno, std::generic_category(),
                            "VirtualBus endpoint '" + this->name() + "': eventfd");
  }
}

VirtualBus::Endpoint::~Endpoint() {
  if (event_fd_ >= 0) ::close(event_fd_);
}

void VirtualBus::Endpoint::deliver_locked(const TimedFrame& tf) noexcept {
  if (!tf.frame.error && !filter_.accepts(tf.frame)) return;  // as a kernel filter: not queued
  if (count_ == ring_.size()) {
    ++dropped_pending_;
    return;
  }
  ring_[(head_ + count_) % ring_.size()] = tf;
  ++count_;
  if (armed_ && !signalled_) signal_locked();
}

void VirtualBus::Endpoint::signal_locked() const noexcept {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(event_fd_, &one, sizeof one);  // cannot fail: counter is 0
  signalled_ = true;
}

int VirtualBus::Endpoint::poll_fd() const noexcept {
  const std::lock_guard<std::mutex> lock(bus_.mutex_);
  if (!armed_) {
    armed_ = true;
    if (count_ > 0) signal_locked();
  }
  return event_fd_;
}

SendResult VirtualBus::Endpoint::send(const CanFrame& frame) noexcept {
  if (check_frame(frame) != FrameFault::none) {
    ++counters_.tx_invalid;
    return SendResult::invalid_frame;
  }
  {
    const std::lock_guard<std::mutex> lock(bus_.mutex_);
    const TimedFrame tf{bus_.now_ns_(), frame};
    for (const auto& ep : bus_.endpoints_) {
      if (ep.get() != this) ep->deliver_locked(tf);
    }
  }
  ++counters_.tx_frames;
  return SendResult::sent;
}

std::size_t VirtualBus::Endpoint::receive(TimedFrame* out, std::size_t capacity) noexcept {
  const std::lock_guard<std::mutex> lock(bus_.mutex_);
  counters_.rx_dropped += dropped_pending_;
  dropped_pending_ = 0;
  std::size_t n = 0;
  while (n < capacity && count_ > 0) {
    const TimedFrame& tf = ring_[head_];
    if (tf.frame.error) {
      record_error_frame(tf.frame);
    } else {
      out[n++] = tf;
    }
    head_ = (head_ + 1) % ring_.size();
    --count_;
  }
  counters_.rx_frames += n;
  if (signalled_ && count_ == 0) {
    std::uint64_t value = 0;
    // NOLINTNEXTLINE(clang-analyzer-unix.BlockInCriticalSection): the eventfd is EFD_NONBLOCK
    [[maybe_unused]] const ssize_t r = ::read(event_fd_, &value, sizeof value);  // resets to 0
    signalled_ = false;
  }
  return n;
}

std::size_t VirtualBus::Endpoint::waiting() const noexcept {
  const std::lock_guard<std::mutex> lock(bus_.mutex_);
  return count_;
}

}  // namespace ulc::can_io
