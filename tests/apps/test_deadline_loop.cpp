#include <gtest/gtest.h>
#include <unistd.h>

#include "apps/ulc_node/deadline_loop.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kPeriod = 20'000'000;

TEST(DeadlineSchedule, OnTimeCycleMovesToTheNextGridPoint) {
  DeadlineSchedule s(1'000, kPeriod);
  EXPECT_EQ(s.advance(1'000 + 3'000'000), 0);
  EXPECT_EQ(s.next_deadline_ns(), 1'000 + kPeriod);
}

TEST(DeadlineSchedule, WorkEndingExactlyOnTheNextDeadlineMissesNothing) {
  DeadlineSchedule s(0, kPeriod);
  EXPECT_EQ(s.advance(kPeriod), 0);
  EXPECT_EQ(s.next_deadline_ns(), kPeriod);
}

TEST(DeadlineSchedule, LateCycleSkipsMissedDeadlinesInsteadOfBursting) {
  DeadlineSchedule s(0, kPeriod);
  // The cycle for deadline 0 ended at 55 ms: deadlines 20 and 40 ms are gone.
  EXPECT_EQ(s.advance(55'000'000), 2);
  EXPECT_EQ(s.next_deadline_ns(), 60'000'000);
  // The grid is unchanged: the next on-time cycle is at 80 ms, not 55 + 20.
  EXPECT_EQ(s.advance(61'000'000), 0);
  EXPECT_EQ(s.next_deadline_ns(), 80'000'000);
}

TEST(DeadlineSchedule, JustPastTheNextDeadlineCountsOneMiss) {
  DeadlineSchedule s(0, kPeriod);
  EXPECT_EQ(s.advance(kPeriod + 1), 1);
  EXPECT_EQ(s.next_deadline_ns(), 2 * kPeriod);
}

TEST(WaitUntil, ReturnsAtOrAfterTheDeadlineWhenNothingIsReadable) {
  int p[2];
  ASSERT_EQ(pipe(p), 0);
  pollfd fds[1] = {{p[0], POLLIN, 0}};
  const std::int64_t deadline = monotonic_now_ns() + 5'000'000;
  EXPECT_EQ(wait_until(deadline, fds, 1), Wake::kDeadline);
  EXPECT_GE(monotonic_now_ns(), deadline);
  EXPECT_EQ(fds[0].revents, 0);
  close(p[0]);
  close(p[1]);
}

TEST(WaitUntil, WithoutDescriptorsSleepsToTheDeadline) {
  const std::int64_t deadline = monotonic_now_ns() + 2'000'000;
  EXPECT_EQ(wait_until(deadline, nullptr, 0), Wake::kDeadline);
  EXPECT_GE(monotonic_now_ns(), deadline);
}

TEST(WaitUntil, AReadableDescriptorWakesItBeforeTheDeadline) {
  int p[2];
  ASSERT_EQ(pipe(p), 0);
  ASSERT_EQ(write(p[1], "x", 1), 1);
  pollfd fds[1] = {{p[0], POLLIN, 0}};
  const std::int64_t deadline = monotonic_now_ns() + 60'000'000'000;  // a minute away
  EXPECT_EQ(wait_until(deadline, fds, 1), Wake::kReadable);
  EXPECT_LT(monotonic_now_ns(), deadline);
  EXPECT_TRUE(fds[0].revents & POLLIN);
  close(p[0]);
  close(p[1]);
}

TEST(WaitUntil, AReadableDescriptorWinsOverAPassedDeadline) {
  int p[2];
  ASSERT_EQ(pipe(p), 0);
  ASSERT_EQ(write(p[1], "x", 1), 1);
  pollfd fds[1] = {{p[0], POLLIN, 0}};
  EXPECT_EQ(wait_until(monotonic_now_ns() - 1'000'000, fds, 1), Wake::kReadable);
  close(p[0]);
  close(p[1]);
}

}  // namespace
}  // namespace ulc::node
