#pragma once
// The 50 Hz cadence of ulc_node: cycles start on absolute deadlines t0 + k * period of
// CLOCK_MONOTONIC, so lateness in one cycle never shifts the next (no drift), and the wait in
// between is a single system call: clock_nanosleep(TIMER_ABSTIME) when no descriptor needs
// watching (the node on CAN: signals are latched by a handler, shutdown_signals.hpp), else one
// poll over the descriptors that cannot wait for the deadline (LCM commands).
//
// Real-time rules: wait_until() is the only place the loop blocks. It allocates nothing and
// makes one system call per wake-up: the clock_nanosleep, or one ppoll() finished with
// clock_nanosleep(TIMER_ABSTIME) when ppoll's relative timeout (rounded by the kernel) returns
// before the deadline. A signal handler's EINTR resumes the same sleep.

#include <poll.h>

#include <cstddef>
#include <cstdint>

namespace ulc::node {

/// CLOCK_MONOTONIC in nanoseconds.
std::int64_t monotonic_now_ns() noexcept;

/// Deadlines on a fixed grid. Pure: time is passed in.
class DeadlineSchedule {
 public:
  DeadlineSchedule(std::int64_t first_deadline_ns, std::int64_t period_ns)
      : next_ns_(first_deadline_ns), period_ns_(period_ns) {}

  std::int64_t next_deadline_ns() const { return next_ns_; }
  std::int64_t period_ns() const { return period_ns_; }

  /// Moves to the first deadline after `now_ns` (the time the cycle's work finished) and returns
  /// how many deadlines were skipped because the cycle ran past them (0 when on time). Skipping
  /// rather than catching up means a late cycle never causes a burst of back-to-back cycles.
  std::int64_t advance(std::int64_t now_ns) {
    next_ns_ += period_ns_;
    if (now_ns <= next_ns_) return 0;
    const std::int64_t missed = (now_ns - next_ns_ + period_ns_ - 1) / period_ns_;
    next_ns_ += missed * period_ns_;
    return missed;
  }

 private:
  std::int64_t next_ns_;
  std::int64_t period_ns_;
};

enum class Wake : std::uint8_t {
  kDeadline,  ///< the deadline has passed; no descriptor was readable when it did
  kReadable,  ///< one or more descriptors are readable (see their revents); deadline not reached
};

/// Blocks until `deadline_ns` (CLOCK_MONOTONIC) or until one of `fds` has an event, whichever
/// comes first. A descriptor with an event wins even when the deadline has also passed, so the
/// caller drains input before stepping. fds may be empty (n == 0): then it is one
/// clock_nanosleep(TIMER_ABSTIME) to the deadline. Never throws; an unexpected ppoll error (not
/// EINTR) is treated like a deadline wake-up after sleeping to the deadline.
Wake wait_until(std::int64_t deadline_ns, pollfd* fds, std::size_t n) noexcept;

}  // namespace ulc::node
