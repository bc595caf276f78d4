#pragma once
// The loop that runs a UlcNode: 20 ms cycles on absolute deadlines until the run's duration is
// over or SIGINT/SIGTERM arrives, then the shutdown sequence, then the last flush of the record.
//
// Clocks. The node's time is CLOCK_MONOTONIC - base_ns: base 0 on SocketCAN, the start of the
// run with --sim (simulated time 0 = start). With --fast there is no waiting at all: time jumps
// from one piece of work to the next, and only the step and cycle durations are wall-clock.
//
// One wake-up per cycle (real time). The loop sleeps until the next deadline (or, with --sim,
// the next 1 ms world tick) in one clock_nanosleep(TIMER_ABSTIME), or, with --command-source
// lcm, in one ppoll on LCM's descriptor. The CAN transport is not watched: at the deadline every frame
// waiting is drained in one go, each stamped with its kernel receive time (SO_TIMESTAMPNS), so
// the ages the controller sees are those of draining on arrival, and a full bus costs one
// wake-up per cycle instead of one per frame burst. The socket's receive buffer holds several
// cycles of a full bus (can_io::kReceiveBufferBytes); an overflow is counted (SO_RXQ_OVFL,
// BusCounts::rx_dropped). Signals need no wake-up: a handler latches SIGINT/SIGTERM
// (ShutdownSignals) and the loop reads the latch after every wake-up, so the shutdown starts with
// the next cycle, as it would had the signal woken the loop. Served sooner, and why:
//   - LCM commands (--command-source lcm): LCM gives the node no receive time, so a message is
//     stamped when handled; handling it on arrival keeps its age (and the 100 ms TMOUT) true.
//     With source can, LCM messages are only counted, once per cycle at the deadline.
// With --fast nothing waits and nothing in the loop is a system call: LCM is handled once per
// cycle, just before the step, and the signal latch is an atomic read. A cycle that
// ends past the next deadline counts an overrun and the missed deadlines are skipped, never
// caught up in a burst.
//
// Shutdown. From the first cycle at or past the duration, or the first after a signal, the node
// lets go for release_cycles cycles (UlcNode::cycle with letting_go), then sends its release
// frames (EN=0 on every axis it ever commanded), then the record is flushed.

#include <cstdint>
#include <string>

#include "apps/ulc_node/frame_recorder.hpp"
#include "apps/ulc_node/loop_timing.hpp"
#include "apps/ulc_node/shutdown_signals.hpp"
#include "apps/ulc_node/sim_world.hpp"
#include "apps/ulc_node/ulc_node.hpp"

namespace ulc::node {

inline constexpr std::int64_t kCyclePeriodNs = 20'000'000;

/// Called after every cycle (summary statistics, the progress line).
class CycleObserver {
 public:
  virtual ~CycleObserver() = default;
  virtual void after_cycle(std::int64_t now_ns, const UlcNode& node, bool letting_go) = 0;
};

struct LoopOptions {
  bool fast = false;             ///< --sim --fast: no waiting (needs a world)
  std::int64_t base_ns = 0;      ///< node time = CLOCK_MONOTONIC - base_ns (real time only)
  std::int64_t first_deadline_ns = 0;  ///< the first cycle, in node time
  std::int64_t duration_ns = 0;  ///< let go at first_deadline + duration; 0 = only on a signal
  /// Cycles of letting go before the release frames (>= 1): controller.supervisor.
  /// release_cycles, 5 = 100 ms, the modules' command timeout.
  int release_cycles = 5;
};

struct LoopOutcome {
  int signal = 0;                 ///< SIGINT/SIGTERM that ended the run, 0 if the duration did
  std::int64_t first_cycle_ns = 0;
  std::int64_t last_cycle_ns = 0;
  double wall_s = 0.0;
  LoopTimingSummary timing;
};

/// world may be null (SocketCAN), recorder and observer too.
LoopOutcome run_loop(UlcNode& node, ShutdownSignals& signals, SimWorld* world,
                     FrameRecorder* recorder, CycleObserver* observer, const LoopOptions& options);

}  // namespace ulc::node
