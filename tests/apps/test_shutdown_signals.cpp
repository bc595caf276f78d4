#include <gtest/gtest.h>
#include <pthread.h>

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "apps/ulc_node/deadline_loop.hpp"
#include "apps/ulc_node/shutdown_signals.hpp"

extern "C" void ulc_test_ignore_signal(int) {}

namespace ulc::node {
namespace {

TEST(ShutdownSignals, NothingPendingReadsAsZeroWithoutBlocking) {
  ShutdownSignals s;
  EXPECT_EQ(s.take(), 0);
}

TEST(ShutdownSignals, SigtermIsLatchedInsteadOfKilling) {
  ShutdownSignals s;
  ASSERT_EQ(raise(SIGTERM), 0);
  EXPECT_EQ(s.take(), SIGTERM);
  EXPECT_EQ(s.take(), 0);
}

TEST(ShutdownSignals, SigintToo) {
  ShutdownSignals s;
  ASSERT_EQ(raise(SIGINT), 0);
  EXPECT_EQ(s.take(), SIGINT);
}

TEST(ShutdownSignals, TheFirstSignalWinsUntilTaken) {
  ShutdownSignals s;
  ASSERT_EQ(raise(SIGINT), 0);
  ASSERT_EQ(raise(SIGTERM), 0);
  EXPECT_EQ(s.take(), SIGINT);
  EXPECT_EQ(s.take(), 0);
}

TEST(ShutdownSignals, OnlyOneInstanceAtATime) {
  ShutdownSignals s;
  EXPECT_THROW(ShutdownSignals second, std::logic_error);
}

TEST(ShutdownSignals, TheDestructorPutsThePreviousHandlersBack) {
  struct sigaction mine {};
  mine.sa_handler = ulc_test_ignore_signal;
  sigemptyset(&mine.sa_mask);
  struct sigaction before_int {};
  struct sigaction before_term {};
  ASSERT_EQ(sigaction(SIGINT, &mine, &before_int), 0);
  ASSERT_EQ(sigaction(SIGTERM, &mine, &before_term), 0);
  { ShutdownSignals s; }
  struct sigaction now_int {};
  struct sigaction now_term {};
  ASSERT_EQ(sigaction(SIGINT, &before_int, &now_int), 0);
  ASSERT_EQ(sigaction(SIGTERM, &before_term, &now_term), 0);
  EXPECT_EQ(now_int.sa_handler, &ulc_test_ignore_signal);
  EXPECT_EQ(now_term.sa_handler, &ulc_test_ignore_signal);
}

TEST(ShutdownSignals, ASignalDuringTheSleepIsLatchedAndTheSleepRunsToItsDeadline) {
  ShutdownSignals s;
  const pthread_t sleeper = pthread_self();
  std::atomic<bool> sent{false};
  std::thread sender([&] {
    struct timespec ms5 {0, 5'000'000};
    nanosleep(&ms5, nullptr);
    sent = pthread_kill(sleeper, SIGINT) == 0;
  });
  const std::int64_t deadline = monotonic_now_ns() + 30'000'000;
  EXPECT_EQ(wait_until(deadline, nullptr, 0), Wake::kDeadline);  // EINTR resumes the sleep
  EXPECT_GE(monotonic_now_ns(), deadline);
  sender.join();
  ASSERT_TRUE(sent);
  EXPECT_EQ(s.take(), SIGINT);
}

}  // namespace
}  // namespace ulc::node
