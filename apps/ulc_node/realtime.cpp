#include "apps/ulc_node/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace ulc::node {

RealtimeResult set_fifo_priority(int priority) {
  const int lo = sched_get_priority_min(SCHED_FIFO);
  const int hi = sched_get_priority_max(SCHED_FIFO);
  const std::string what = "SCHED_FIFO priority " + std::to_string(priority);
  if (priority < lo || priority > hi) {
    return {false, what + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "]; running with normal scheduling"};
  }
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) return {true, what + " set"};
  const int err = errno;
  if (err == EPERM) {
    return {false, what + " not permitted (EPERM): run as root, grant CAP_SYS_NICE "
                          "(setcap cap_sys_nice+ep ulc_node) or raise RLIMIT_RTPRIO (ulimit -r); "
                          "running with normal scheduling"};
  }
  return {false, what + " failed: " + std::strerror(err) + "; running with normal scheduling"};
}

RealtimeResult lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {true, "memory locked (mlockall)"};
  const int err = errno;
  if (err == EPERM) {
    return {false, "memory locking not permitted (EPERM): run as root, grant CAP_IPC_LOCK or "
                   "raise RLIMIT_MEMLOCK (ulimit -l); running with pageable memory"};
  }
  if (err == ENOMEM) {
    return {false, "memory locking refused (ENOMEM): RLIMIT_MEMLOCK (ulimit -l) is smaller than "
                   "the process; running with pageable memory"};
  }
  return {false, std::string("memory locking failed: ") + std::strerror(err) +
                     "; running with pageable memory"};
}

}  // namespace ulc::node
