#include <gtest/gtest.h>

#include "apps/ulc_node/loop_timing.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kPeriod = 20'000'000;

TEST(DurationHistogram, QuantilesAreExactToTheMicrosecondBin) {
  DurationHistogram h(kPeriod);
  for (int i = 1; i <= 100; ++i) h.add(i * 1'000 - 500);  // 0.5, 1.5, ..., 99.5 us
  EXPECT_EQ(h.count(), 100);
  EXPECT_EQ(h.quantile_ns(0.50), 50'000);  // the 50th sample (49.5 us) is in bin [49, 50) us
  EXPECT_EQ(h.quantile_ns(0.99), 99'000);
  EXPECT_EQ(h.max_ns(), 99'500);
  EXPECT_DOUBLE_EQ(h.mean_ns(), 50'000.0);
}

TEST(DurationHistogram, QuantileNeverExceedsTheMaximum) {
  DurationHistogram h(kPeriod);
  h.add(1'200);
  EXPECT_EQ(h.quantile_ns(0.5), 1'200);
  EXPECT_EQ(h.quantile_ns(1.0), 1'200);
}

TEST(DurationHistogram, DurationsBeyondTheCeilingKeepAnExactMaximum) {
  DurationHistogram h(kPeriod);
  h.add(10'000);
  h.add(90'000'000);
  EXPECT_EQ(h.quantile_ns(0.5), 11'000);  // upper edge of the [10, 11) us bin
  EXPECT_EQ(h.quantile_ns(0.99), 90'000'000);
  EXPECT_EQ(h.max_ns(), 90'000'000);
}

TEST(DurationHistogram, EmptyReportsZero) {
  DurationHistogram h(kPeriod);
  EXPECT_EQ(h.quantile_ns(0.99), 0);
  EXPECT_EQ(h.max_ns(), 0);
  EXPECT_EQ(h.mean_ns(), 0.0);
}

TEST(LoopTiming, MeasuresPeriodLatenessStepAndCycle) {
  LoopTiming t(kPeriod);
  t.begin(0, 100'000);  // 100 us late
  t.step_took(30'000);
  t.end(150'000, 0);
  EXPECT_EQ(t.current().period_ns, 0);  // no previous cycle
  EXPECT_EQ(t.current().lateness_ns, 100'000);
  EXPECT_EQ(t.current().step_ns, 30'000);
  EXPECT_EQ(t.current().cycle_ns, 150'000);

  t.begin(kPeriod, kPeriod + 40'000);  // 40 us late: period 19.94 ms
  EXPECT_EQ(t.current().cycle_ns, 150'000);  // still the previous cycle's until end()
  t.end(50'000, 0);
  EXPECT_EQ(t.current().period_ns, kPeriod - 60'000);

  const LoopTimingSummary s = t.summary();
  EXPECT_EQ(s.cycles, 2);
  EXPECT_EQ(s.period_jitter.max_ns, 60'000);  // one period measured, 60 us short
  EXPECT_EQ(s.lateness.max_ns, 100'000);
  EXPECT_EQ(s.cycle.max_ns, 150'000);
  EXPECT_EQ(s.overruns, 0);
}

TEST(LoopTiming, OverrunsAccumulate) {
  LoopTiming t(kPeriod);
  t.begin(0, 0);
  t.end(45'000'000, 2);
  t.begin(60'000'000, 60'000'000);
  t.end(1'000'000, 0);
  t.begin(80'000'000, 80'000'000);
  t.end(21'000'000, 1);
  EXPECT_EQ(t.current().overruns, 3);
  EXPECT_EQ(t.summary().overruns, 3);
}

}  // namespace
}  // namespace ulc::node
