#include "apps/ulc_node/deadline_loop.hpp"

#include <cerrno>
#include <ctime>

namespace ulc::node {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;

timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(ns % kNsPerS);
  return ts;
}

void sleep_until(std::int64_t deadline_ns) {
  const timespec ts = to_timespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}
}  // namespace

std::int64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

Wake wait_until(std::int64_t deadline_ns, pollfd* fds, std::size_t n) noexcept {
  if (n == 0) {  // nothing to watch: one absolute sleep, no clock read, no poll set
    sleep_until(deadline_ns);
    return Wake::kDeadline;
  }
  for (;;) {
    const std::int64_t left_ns = deadline_ns - monotonic_now_ns();
    const timespec timeout = to_timespec(left_ns > 0 ? left_ns : 0);
    const int ready = ppoll(fds, static_cast<nfds_t>(n), &timeout, nullptr);
    if (ready > 0) return Wake::kReadable;
    if (ready < 0 && errno == EINTR) continue;
    // Timed out (or a ppoll error we cannot act on): make sure the deadline has really passed.
    if (monotonic_now_ns() < deadline_ns) sleep_until(deadline_ns);
    return Wake::kDeadline;
  }
}

}  // namespace ulc::node
