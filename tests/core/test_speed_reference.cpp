#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ulc/core/speed_reference.hpp"

namespace ulc::core {
namespace {

constexpr double kDt = 0.02;

TEST(SpeedRef, AfterOneSecondOfAStepFollowsTheJerkLimitedFormula) {
  // 0 -> 10 m/s, LIN_ACCEL 1.0, J 2.0: the slope builds for A/J = 0.5 s, then holds A.
  // v(1.0 s) = A t - A^2 / (2 J) = 1.0 - 0.25 = 0.75 m/s; a = 1.0 m/s^2.
  SpeedReference r;
  for (int i = 0; i < 50; ++i) r.update(10.0, {1.0, 1.5, 2.0, 2.0}, kDt);
  EXPECT_NEAR(r.speed_mps(), 0.75, 1e-12);
  EXPECT_NEAR(r.accel_mps2(), 1.0, 1e-12);
}

TEST(SpeedRef, BeforeTheSlopeIsBuiltItIsHalfJerkTimeSquared) {
  // t = 0.4 s < A/J = 0.5 s: v = J t^2 / 2 = 2 * 0.16 / 2 = 0.16 m/s, a = J t = 0.8 m/s^2.
  SpeedReference r;
  for (int i = 0; i < 20; ++i) r.update(10.0, {1.0, 1.5, 2.0, 2.0}, kDt);
  EXPECT_NEAR(r.speed_mps(), 0.16, 1e-12);
  EXPECT_NEAR(r.accel_mps2(), 0.8, 1e-12);
}

TEST(SpeedRef, ShippedJerkGivesTheFormulaWithinHalfAStepsKink) {
  // J = 8: A/J = 0.125 s is not a whole number of 20 ms steps; the trapezoid is then off by at
  // most J dt^2 / 8 = 4e-4 m/s. v(1.0 s) = 1.0 - 1 / 16 = 0.9375 m/s.
  SpeedReference r;
  for (int i = 0; i < 50; ++i) r.update(10.0, {1.0, 1.5, 8.0, 4.0}, kDt);
  EXPECT_NEAR(r.speed_mps(), 1.0 - 1.0 / 16.0, 8.0 * kDt * kDt / 8.0);
}

TEST(SpeedRef, TheApproachToTheTargetHasItsOwnJerk) {
  // 0 -> 1 m/s, A = 1, onset J = 8, approach J = 4: the slope builds in A/J = 0.125 s (to
  // v = A^2 / (2 J) = 0.0625), holds A, and comes down in A/J_a = 0.25 s over
  // A^2 / (2 J_a) = 0.125 m/s: it starts down at 0.875 m/s and arrives at
  // t = 0.125 + (0.875 - 0.0625) / 1 + 0.25 = 1.1875 s.
  SpeedReference r;
  const SpeedRefLimits lim{1.0, 1.5, 8.0, 4.0};
  double max_rise = 0.0;  // largest |change of a_ref| in a step where |a_ref| grew
  double max_fall = 0.0;  // ... where it shrank
  int steps = 0;
  while ((r.speed_mps() != 1.0 || r.accel_mps2() != 0.0) && steps < 200) {
    const double a_prev = r.accel_mps2();
    r.update(1.0, lim, kDt);
    const double change = std::fabs(r.accel_mps2() - a_prev);
    double& bucket = std::fabs(r.accel_mps2()) > std::fabs(a_prev) ? max_rise : max_fall;
    bucket = std::max(bucket, change);
    ++steps;
  }
  EXPECT_NEAR(max_rise, 8.0 * kDt, 1e-12);
  EXPECT_LE(max_fall, 4.0 * kDt + 1e-12);
  EXPECT_GT(max_fall, 0.9 * 4.0 * kDt);
  EXPECT_NEAR(steps * kDt, 1.1875, 2 * kDt);
}

TEST(SpeedRef, RampsNoFasterThanLinAccelAndSettlesOnTheTarget) {
  SpeedReference r;
  const SpeedRefLimits lim{1.5, 2.0, 3.0, 3.0};
  double prev_v = 0.0;
  double prev_a = 0.0;
  bool limited = false;
  for (int i = 0; i < 600; ++i) {
    const SpeedRefActed acted = r.update(10.0, lim, kDt);
    limited |= acted.accel;
    EXPECT_LE(r.speed_mps() - prev_v, 1.5 * kDt + 1e-12);
    EXPECT_LE(r.speed_mps(), 10.0);
    EXPECT_LE(std::fabs(r.accel_mps2() - prev_a), 3.0 * kDt + 1e-12) << "step " << i;
    prev_v = r.speed_mps();
    prev_a = r.accel_mps2();
  }
  EXPECT_TRUE(limited);
  EXPECT_EQ(r.speed_mps(), 10.0);
  EXPECT_EQ(r.accel_mps2(), 0.0);
}

TEST(SpeedRef, SlowsDownAtLinDecel) {
  SpeedReference r;
  r.reset(10.0, 0.0);
  double min_a = 0.0;
  for (int i = 0; i < 600; ++i) {
    r.update(0.0, {1.0, 2.0, 3.0, 3.0}, kDt);
    min_a = std::min(min_a, r.accel_mps2());
  }
  EXPECT_DOUBLE_EQ(min_a, -2.0);
  EXPECT_EQ(r.speed_mps(), 0.0);
}

TEST(SpeedRef, ReverseSpeedGrowsAtLinAccel) {
  // |v| grows going to -5 m/s: LIN_ACCEL (1.0) bounds it, not LIN_DECEL (2.0).
  SpeedReference r;
  double min_a = 0.0;
  for (int i = 0; i < 500; ++i) {
    r.update(-5.0, {1.0, 2.0, 3.0, 3.0}, kDt);
    min_a = std::min(min_a, r.accel_mps2());
  }
  EXPECT_DOUBLE_EQ(min_a, -1.0);
  EXPECT_EQ(r.speed_mps(), -5.0);
}

TEST(SpeedRef, ThroughZeroUsesDecelThenAccel) {
  SpeedReference r;
  r.reset(3.0, 0.0);
  const SpeedRefLimits lim{0.5, 2.0, 3.0, 3.0};
  for (int i = 0; i < 1000; ++i) {
    const double v_before = r.speed_mps();
    r.update(-3.0, lim, kDt);
    if (v_before > 0.0) {
      EXPECT_GE(r.accel_mps2(), -2.0);
    }
    if (v_before < 0.0) {
      EXPECT_GE(r.accel_mps2(), -0.5) << "reverse grows at LIN_ACCEL";
    }
  }
  EXPECT_EQ(r.speed_mps(), -3.0);
}

TEST(SpeedRef, ZeroDtChangesNothing) {
  SpeedReference r;
  r.reset(2.0, 0.5);
  r.update(10.0, {1.0, 1.0, 1.0, 1.0}, 0.0);
  EXPECT_EQ(r.speed_mps(), 2.0);
  EXPECT_EQ(r.accel_mps2(), 0.5);
}

TEST(SpeedRef, LoweredLimitCutsTheSlopeAtOnce) {
  // The accel limit has priority over the jerk limit.
  SpeedReference r;
  r.reset(5.0, 3.0);
  const SpeedRefActed acted = r.update(20.0, {0.3, 1.0, 1.0, 1.0}, kDt);
  EXPECT_DOUBLE_EQ(r.accel_mps2(), 0.3);
  EXPECT_TRUE(acted.accel);
}

}  // namespace
}  // namespace ulc::core
