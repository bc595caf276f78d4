#include "apps/ulc_node/shutdown_signals.hpp"

#include <atomic>
#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace ulc::node {

namespace {
// The latch: 0, or the number of the first signal not yet taken. Lock-free, so the handler may
// touch it (async-signal-safe).
std::atomic<int> g_latched{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free latch");
std::atomic<bool> g_installed{false};
}  // namespace

// The handler (C linkage, as a signal handler must have).
extern "C" void ulc_node_latch_signal(int sig) {
  int none = 0;
  g_latched.compare_exchange_strong(none, sig);  // the first signal wins until taken
}

ShutdownSignals::ShutdownSignals() {
  if (g_installed.exchange(true)) throw std::logic_error("ShutdownSignals: only one instance at a time");
  struct sigaction action {};
  action.sa_handler = ulc_node_latch_signal;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  g_latched.store(0);
  if (sigaction(SIGINT, &action, &previous_int_) != 0) {
    const int err = errno;
    g_installed = false;
    throw std::system_error(err, std::generic_category(), "sigaction(SIGINT)");
  }
  if (sigaction(SIGTERM, &action, &previous_term_) != 0) {
    const int err = errno;
    sigaction(SIGINT, &previous_int_, nullptr);
    g_installed = false;
    throw std::system_error(err, std::generic_category(), "sigaction(SIGTERM)");
  }
}

ShutdownSignals::~ShutdownSignals() {
  sigaction(SIGTERM, &previous_term_, nullptr);
  sigaction(SIGINT, &previous_int_, nullptr);
  g_latched.store(0);
  g_installed = false;
}

int ShutdownSignals::take() noexcept {
  if (g_latched.load(std::memory_order_relaxed) == 0) return 0;  // the common case: a plain load
  return g_latched.exchange(0);
}

}  // namespace ulc::node
