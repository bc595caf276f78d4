#pragma once
// Optional real-time setup of ulc_node: SCHED_FIFO priority and locked memory. Both need
// privileges (root, CAP_SYS_NICE / CAP_IPC_LOCK, or RLIMIT_RTPRIO / RLIMIT_MEMLOCK); when they
// are missing the node runs on with normal scheduling and says so, naming what to change.

#include <string>

namespace ulc::node {

struct RealtimeResult {
  bool applied = false;
  std::string message;  ///< what was done, or why not and how to permit it
};

/// Runs the calling process under SCHED_FIFO at `priority` (1..99).
RealtimeResult set_fifo_priority(int priority);

/// Locks all current and future pages in RAM (mlockall MCL_CURRENT | MCL_FUTURE), so no page
/// fault stalls a cycle.
RealtimeResult lock_memory();

}  // namespace ulc::node
