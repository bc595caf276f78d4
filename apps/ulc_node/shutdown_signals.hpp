#pragma once
// SIGINT and SIGTERM as a readable file descriptor (signalfd), so a shutdown request wakes the
// loop's one poll like any other input, and is acted on between cycles, never inside one.
//
// Construct it first thing in main(), before any thread starts (LCM may start one): the signals
// are blocked for the process, and threads inherit the mask.

#include <csignal>

namespace ulc::node {

class ShutdownSignals {
 public:
  /// Blocks SIGINT and SIGTERM and opens a non-blocking signalfd for them. Throws
  /// std::system_error if the kernel refuses.
  ShutdownSignals();
  ~ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;

  int fd() const { return fd_; }

  /// The signal number of a pending SIGINT/SIGTERM (consuming it), or 0 if none. Never blocks.
  int take() noexcept;

 private:
  int fd_ = -1;
  sigset_t previous_mask_{};
};

}  // namespace ulc::node
