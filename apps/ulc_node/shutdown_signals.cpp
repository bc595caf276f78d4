#include "apps/ulc_node/shutdown_signals.hpp"

#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace ulc::node {

ShutdownSignals::ShutdownSignals() {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  if (sigprocmask(SIG_BLOCK, &mask, &previous_mask_) != 0) {
    throw std::system_error(errno, std::generic_category(), "sigprocmask(SIGINT, SIGTERM)");
  }
  fd_ = signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
    throw std::system_error(err, std::generic_category(), "signalfd(SIGINT, SIGTERM)");
  }
}

ShutdownSignals::~ShutdownSignals() {
  // A second signal that arrived during shutdown is consumed here rather than delivered with
  // its default action (termination) once the mask is restored.
  while (take() != 0) {
  }
  close(fd_);
  sigprocmask(SIG_SETMASK, &previous_mask_, nullptr);
}

int ShutdownSignals::take() noexcept {
  signalfd_siginfo info{};
  const ssize_t got = read(fd_, &info, sizeof info);
  if (got != static_cast<ssize_t>(sizeof info)) return 0;
  return static_cast<int>(info.ssi_signo);
}

}  // namespace ulc::node
