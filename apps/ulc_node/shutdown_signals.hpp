#pragma once
// SIGINT and SIGTERM latched by a signal handler, so that the loop sees a shutdown request with
// no system call of its own: the handler (sigaction, SA_RESTART) stores the first signal's
// number in a lock-free atomic, and take() reads it between cycles, never inside one. The loop
// sleeps with no descriptor for signals: a signal that interrupts its sleep (EINTR) only
// shortens the wait, and the shutdown starts with the next cycle, as it would anyway.
//
// SA_RESTART: a system call that a handler interrupts elsewhere (the record's write, LCM's
// receive thread) is restarted by the kernel rather than failing with EINTR; the calls the
// kernel never restarts (clock_nanosleep, ppoll, recvmmsg with a timeout) are retried by their
// callers on EINTR.
//
// One instance at a time (the handler writes to one process-wide latch); construct it first
// thing in main(). The destructor puts the previous handlers back.

#include <csignal>

namespace ulc::node {

class ShutdownSignals {
 public:
  /// Installs the handler for SIGINT and SIGTERM. Throws std::system_error if the kernel
  /// refuses, std::logic_error if another instance is alive.
  ShutdownSignals();
  ~ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;

  /// The number of the first SIGINT/SIGTERM since the last take() (consuming it), or 0 if none.
  /// A load and a store of one atomic: no system call, never blocks.
  int take() noexcept;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace ulc::node
