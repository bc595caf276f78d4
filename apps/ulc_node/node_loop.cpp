#include "apps/ulc_node/node_loop.hpp"

#include <algorithm>

#include "apps/ulc_node/deadline_loop.hpp"

namespace ulc::node {

namespace {
constexpr std::int64_t kFlushPeriodNs = 1'000'000'000;  // the record reaches the kernel each second
}  // namespace

LoopOutcome run_loop(UlcNode& node, ShutdownSignals& signals, SimWorld* world,
                     FrameRecorder* recorder, CycleObserver* observer,
                     const LoopOptions& options) {
  const bool fast = options.fast && world != nullptr;
  const std::int64_t wall_start = monotonic_now_ns();
  std::int64_t virtual_now = options.first_deadline_ns;
  auto now = [&] { return fast ? virtual_now : monotonic_now_ns() - options.base_ns; };

  DeadlineSchedule schedule(options.first_deadline_ns, kCyclePeriodNs);
  LoopTiming timing(kCyclePeriodNs);
  // The wait watches only what cannot wait for the deadline: LCM's descriptor when the commands
  // come from LCM (until LCM fails), else nothing: one clock_nanosleep. Signals need no
  // descriptor (a handler latches them). The CAN socket is not watched: its frames carry the
  // kernel's receive time, so draining them at the deadline gives the controller the same ages
  // as draining on arrival.
  const bool lcm_polled = !fast && node.command_source() == CommandSource::kLcm;
  pollfd lcm_fd{-1, POLLIN, 0};
  const std::int64_t end_ns = options.duration_ns > 0
                                  ? options.first_deadline_ns + options.duration_ns
                                  : INT64_MAX;
  int release_left = std::max(options.release_cycles, 1);
  bool letting_go = false;
  std::int64_t next_flush_ns = options.first_deadline_ns + kFlushPeriodNs;
  LoopOutcome outcome;
  outcome.first_cycle_ns = options.first_deadline_ns;

  for (;;) {
    const std::int64_t deadline = schedule.next_deadline_ns();
    const std::int64_t wake = world != nullptr ? std::min(deadline, world->next_tick_ns())
                                               : deadline;
    bool lcm_readable = false;
    if (fast) {
      virtual_now = wake;
    } else {
      lcm_fd.fd = lcm_polled ? node.lcm_fd() : -1;
      lcm_fd.revents = 0;
      wait_until(wake + options.base_ns, &lcm_fd, lcm_fd.fd >= 0 ? 1 : 0);
      // POLLHUP/POLLERR too: handling then finds LCM's error and the input stops polling it.
      lcm_readable = lcm_fd.revents != 0;
    }
    if (const int sig = signals.take(); sig != 0 && outcome.signal == 0 && !letting_go) {
      outcome.signal = sig;
      letting_go = true;
    }
    const std::int64_t t = now();
    if (world != nullptr) world->advance_to(t);
    if (lcm_readable) node.handle_lcm(t);  // LCM commands are stamped when handled: at once
    if (t < deadline) continue;

    node.drain();  // every frame since the last cycle, each with its receive time
    if (!lcm_polled) node.handle_lcm(t);  // counted and ignored (source can), or --fast
    const std::int64_t work_start = monotonic_now_ns();
    if (!letting_go && deadline >= end_ns) letting_go = true;
    timing.begin(deadline, t);
    node.cycle(t, timing, letting_go);
    outcome.last_cycle_ns = t;
    if (letting_go) --release_left;
    if (observer != nullptr) observer->after_cycle(t, node, letting_go);
    const std::int64_t skipped = schedule.advance(fast ? deadline : now());
    timing.end(monotonic_now_ns() - work_start, skipped);

    if (release_left == 0) {
      node.release(t);
      break;
    }
    if (recorder != nullptr && t >= next_flush_ns) {
      recorder->flush();
      next_flush_ns = t + kFlushPeriodNs;
    }
  }
  if (recorder != nullptr) recorder->flush();
  outcome.wall_s = static_cast<double>(monotonic_now_ns() - wall_start) * 1e-9;
  outcome.timing = timing.summary();
  return outcome;
}

}  // namespace ulc::node
