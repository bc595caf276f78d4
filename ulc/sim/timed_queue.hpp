#pragma once
// A fixed-capacity queue of frames kept in time order: the car's receive queue and its
// delayed-transmit queue. Frames with the same time leave in the order they came. Real-time
// safe: no allocation.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "ulc/common/can_frame.hpp"

namespace ulc::sim {

template <std::size_t Capacity>
class TimedQueue {
 public:
  /// Inserts f after every frame stamped at or before f.t_ns; false (f lost) when full.
  bool push(const TimedFrame& f) noexcept {
    if (n_ == frames_.size()) {
      return false;
    }
    std::size_t i = n_;
    while (i > 0 && frames_[i - 1].t_ns > f.t_ns) {
      frames_[i] = frames_[i - 1];
      --i;
    }
    frames_[i] = f;
    ++n_;
    return true;
  }

  /// Hands every frame stamped <= t_ns to each(frame), in order, and drops them.
  template <class Each>
  void release_until(std::int64_t t_ns, Each&& each) {
    std::size_t taken = 0;
    while (taken < n_ && frames_[taken].t_ns <= t_ns) {
      each(frames_[taken]);
      ++taken;
    }
    if (taken > 0) {
      std::copy(frames_.begin() + static_cast<std::ptrdiff_t>(taken),
                frames_.begin() + static_cast<std::ptrdiff_t>(n_), frames_.begin());
      n_ -= taken;
    }
  }

  std::size_t size() const noexcept { return n_; }

 private:
  std::array<TimedFrame, Capacity> frames_{};
  std::size_t n_ = 0;
};

}  // namespace ulc::sim
