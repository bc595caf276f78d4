// LoadEstimator (ulc/core/load_estimator.hpp): the acceleration gain and road load from
// settled pushes only.
#include <gtest/gtest.h>

#include <algorithm>

#include "ulc/core/load_estimator.hpp"

namespace ulc::core {
namespace {

constexpr double kDt = 0.02;
constexpr double kModelMass = 2242.0;

LoadEstimator::Input settled_push(double push, double accel_meas, double speed = 10.0) {
  LoadEstimator::Input in;
  in.push_mps2 = push;
  in.drag_per_mass = speed * speed / kModelMass;
  in.accel_meas_mps2 = accel_meas;
  in.speed_mps = speed;
  in.torque_settled = true;
  in.valid = true;
  return in;
}

/// Plays `seconds` of a constant push p on a car of gain k on a slope of g sin(theta) = c.
LoadEstimator::Result push_for(LoadEstimator& e, double seconds, double p, double k, double c) {
  LoadEstimator::Result r;
  for (double t = 0.0; t < seconds; t += kDt) r = e.update(settled_push(p, k * p - c), kDt);
  return r;
}

TEST(LoadEstimator, LearnsTheGainAndTheSlopeFromPushesOfDifferentSize) {
  LoadEstimator e(kModelMass);
  LoadEstimator::Result r;
  for (int i = 0; i < 4; ++i) {
    r = push_for(e, 3.0, 1.0, 1.15, 0.2);  // a car 13 % lighter than the model, 2 % uphill
    r = push_for(e, 3.0, 0.2, 1.15, 0.2);
  }
  EXPECT_NEAR(r.accel_gain, 1.15, 0.02);
  EXPECT_NEAR(r.mass_kg, kModelMass / 1.15, 40.0);
  EXPECT_NEAR(r.offset_mps2, 0.2, 0.03);
  EXPECT_TRUE(r.learning);
  EXPECT_FALSE(r.gain_bounded);
  EXPECT_LT(r.gain_sigma, 0.05);
}

TEST(LoadEstimator, AppliesOnlyAGainThatMakesTheCarLighter) {
  for (const double k : {1.15, 0.8}) {
    LoadEstimator e(kModelMass);
    LoadEstimator::Result r;
    for (int i = 0; i < 4; ++i) {
      push_for(e, 3.0, 1.0, k, 0.0);
      r = push_for(e, 3.0, 0.2, k, 0.0);
    }
    EXPECT_NEAR(r.accel_gain, k, 0.02) << k;
    EXPECT_EQ(r.applied_gain, std::max(1.0, r.accel_gain)) << k;
    EXPECT_EQ(e.applied_gain(), r.applied_gain) << k;
  }
}

TEST(LoadEstimator, AConstantPushOnTheModelCarLeavesTheGainAtOne) {
  LoadEstimator e(kModelMass);
  const LoadEstimator::Result r = push_for(e, 10.0, 0.5, 1.0, 0.0);
  EXPECT_NEAR(r.accel_gain, 1.0, 1e-3);
}

TEST(LoadEstimator, ATransientIsNotLearnt) {
  // A launch: the push ramps at 2 m/s^3 while the measured acceleration lags far behind it.
  LoadEstimator e(kModelMass);
  LoadEstimator::Result r;
  for (int i = 0; i < 50; ++i) r = e.update(settled_push(0.04 * i, 0.0), kDt);
  EXPECT_FALSE(r.learning);
  EXPECT_EQ(r.accel_gain, 1.0);
}

TEST(LoadEstimator, LearnsOnlyAfterThePushHasSettledForTwiceTheLag) {
  LoadEstimator e(kModelMass);
  const int settle_steps = static_cast<int>(LoadEstimator::kSettle_s / kDt);
  for (int i = 0; i < settle_steps - 1; ++i) EXPECT_FALSE(e.update(settled_push(1.0, 1.3), kDt).learning) << i;
  LoadEstimator::Result r;
  for (int i = 0; i < 3; ++i) r = e.update(settled_push(1.0, 1.3), kDt);
  EXPECT_TRUE(r.learning);
  EXPECT_GT(r.accel_gain, 1.0);
}

TEST(LoadEstimator, NotFromASlowCarUnsettledTorqueStandstillOrStaleData) {
  LoadEstimator e(kModelMass);
  for (int i = 0; i < 200; ++i) {
    LoadEstimator::Input slow = settled_push(1.0, 1.3, 0.99 * LoadEstimator::kMinSpeed_mps);
    EXPECT_FALSE(e.update(slow, kDt).learning);
    LoadEstimator::Input unsettled = settled_push(1.0, 1.3);
    unsettled.torque_settled = false;
    EXPECT_FALSE(e.update(unsettled, kDt).learning);
    LoadEstimator::Input standing = settled_push(1.0, 1.3);
    standing.stationary = true;
    EXPECT_FALSE(e.update(standing, kDt).learning);
    LoadEstimator::Input stale = settled_push(1.0, 1.3);
    stale.valid = false;
    EXPECT_FALSE(e.update(stale, kDt).learning);
  }
  EXPECT_EQ(e.accel_gain(), 1.0);
}

TEST(LoadEstimator, TheGainStaysWithinItsBoundsAndSaysSo) {
  for (const double k : {3.0, 0.2}) {
    LoadEstimator e(kModelMass);
    bool bounded = false;
    for (int i = 0; i < 4; ++i) {
      for (const double p : {1.0, 0.1}) {
        for (double t = 0.0; t < 3.0; t += kDt) {
          const LoadEstimator::Result r = e.update(settled_push(p, k * p), kDt);
          EXPECT_GE(r.accel_gain, LoadEstimator::kGainMin);
          EXPECT_LE(r.accel_gain, LoadEstimator::kGainMax);
          bounded = bounded || r.gain_bounded;
        }
      }
    }
    EXPECT_TRUE(bounded) << k;
    EXPECT_NEAR(e.accel_gain(), k > 1.0 ? LoadEstimator::kGainMax : LoadEstimator::kGainMin, 0.01) << k;
  }
}

TEST(LoadEstimator, LearnsExtraDragFromSpeedsOfDifferentSize) {
  // Drag 0.3 kg/m beyond the model's: at speed v the car loses 0.3 v^2 / m_t more.
  LoadEstimator e(kModelMass);
  LoadEstimator::Result r;
  for (int i = 0; i < 6; ++i) {
    for (const double v : {8.0, 30.0}) {
      for (double t = 0.0; t < 4.0; t += kDt) {
        const double q = v * v / kModelMass;
        r = e.update(settled_push(0.3, 0.3 - 0.3 * q, v), kDt);
      }
    }
  }
  EXPECT_NEAR(r.extra_drag_kgpm, 0.3, 0.1);
  EXPECT_NEAR(r.accel_gain, 1.0, 0.05);
}

TEST(LoadEstimator, ResetRestoresTheModel) {
  LoadEstimator e(kModelMass);
  push_for(e, 3.0, 1.0, 1.2, 0.0);
  push_for(e, 3.0, 0.2, 1.2, 0.0);
  ASSERT_GT(e.accel_gain(), 1.05);
  e.reset();
  EXPECT_EQ(e.accel_gain(), 1.0);
  EXPECT_EQ(e.extra_drag_kgpm(), 0.0);
  EXPECT_FALSE(e.update(settled_push(1.0, 1.0), kDt).learning);  // the settle time restarts
}

}  // namespace
}  // namespace ulc::core
