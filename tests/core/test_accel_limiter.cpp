#include <gtest/gtest.h>

#include "ulc/core/accel_limiter.hpp"

namespace ulc::core {
namespace {

constexpr double kDt = 0.02;

AccelLimitInput forward(double want, double meas) {
  AccelLimitInput in;
  in.accel_want_mps2 = want;
  in.direction = 1.0;
  in.accel_meas_mps2 = meas;
  in.meas_valid = true;
  in.lin_accel_mps2 = 1.0;
  in.lin_decel_mps2 = 2.0;
  return in;
}

TEST(AccelLimiter, WithinTheLimitsOnTheCarTheCommandPassesUnchanged) {
  AccelLimiter l;
  const AccelLimitOutput o = l.update(forward(0.8, 0.9), kDt);
  EXPECT_DOUBLE_EQ(o.accel_mps2, 0.8);
  EXPECT_FALSE(o.acted);
  EXPECT_DOUBLE_EQ(o.trim_up_mps2, 0.0);
}

TEST(AccelLimiter, CutsTheCommandToLinAccelOpenLoop) {
  AccelLimiter l;
  const AccelLimitOutput o = l.update(forward(1.6, 0.5), kDt);
  EXPECT_DOUBLE_EQ(o.accel_mps2, 1.0);
  EXPECT_TRUE(o.acted);
}

TEST(AccelLimiter, ACarFasterThanLinAccelIsTakenBackWhateverTheCommand) {
  // The command is within the limit, but the car accelerates at 1.2 (a model error): the
  // correction is k_p x 0.2 at once, and the trim integrates k_i x 0.2 x dt.
  AccelLimiter l;
  const AccelLimitOutput o = l.update(forward(0.9, 1.2), kDt);
  EXPECT_NEAR(o.accel_mps2, 0.9 - AccelLimiter::kProportional * 0.2, 1e-12);
  EXPECT_NEAR(o.trim_up_mps2, AccelLimiter::kIntegral_per_s * 0.2 * kDt, 1e-12);
  const AccelLimitOutput o2 = l.update(forward(0.9, 1.2), kDt);
  EXPECT_NEAR(o2.accel_mps2, 0.9 - o.trim_up_mps2 - AccelLimiter::kProportional * 0.2, 1e-12);
}

TEST(AccelLimiter, TheTrimSettlesWhereTheMeasuredAccelerationIsTheLimit) {
  // A plant that accelerates 30 % more than commanded, at the cut: the trim converges to
  // 1 - 1 / 1.3 so that the car shows exactly LIN_ACCEL.
  AccelLimiter l;
  double a_car = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const AccelLimitOutput o = l.update(forward(3.0, a_car), kDt);
    a_car += 0.3 * (1.3 * o.accel_mps2 - a_car);  // a lagged response
  }
  EXPECT_NEAR(a_car, 1.0, 1e-3);
  EXPECT_NEAR(l.update(forward(3.0, a_car), kDt).trim_up_mps2, 1.0 - 1.0 / 1.3, 1e-3);
}

TEST(AccelLimiter, TheTrimLeaksAwayOnceTheCommandIsBelowTheCut) {
  AccelLimiter l;
  for (int k = 0; k < 10; ++k) l.update(forward(0.9, 1.3), kDt);
  const double t0 = l.update(forward(0.5, 0.5), kDt).trim_up_mps2;
  const double t1 = l.update(forward(0.5, 0.5), kDt).trim_up_mps2;
  EXPECT_NEAR(t0 - t1, AccelLimiter::kLeak_mps3 * kDt, 1e-12);
}

TEST(AccelLimiter, BrakingHarderThanLinDecelIsTakenBackToo) {
  AccelLimiter l;
  const AccelLimitOutput o = l.update(forward(-1.5, -2.5), kDt);  // LIN_DECEL 2.0, car at 2.5
  EXPECT_NEAR(o.accel_mps2, -1.5 + AccelLimiter::kProportional * 0.5, 1e-12);
  EXPECT_GT(o.trim_down_mps2, 0.0);
}

TEST(AccelLimiter, InReverseTheLimitsApplyAlongTheDirectionOfTravel) {
  AccelLimiter l;
  AccelLimitInput in = forward(-1.5, 0.0);
  in.direction = -1.0;  // backward: -1.5 speeds the car up, so LIN_ACCEL 1.0 bounds it
  EXPECT_DOUBLE_EQ(l.update(in, kDt).accel_mps2, -1.0);
}

TEST(AccelLimiter, ACarBehindItsReferenceMayCatchUpBySlightlyMoreThanTheLimit) {
  AccelLimiter l;
  AccelLimitInput in = forward(2.0, 0.5);
  in.catch_up_mps2 = 1.0;  // far behind: the margin is capped
  EXPECT_DOUBLE_EQ(l.update(in, kDt).accel_mps2, 1.0 + AccelLimiter::kCatchUpWide_mps2);
}

TEST(AccelLimiter, ACarThatHasOvershotTheLimitCatchesUpOnlyByTheNarrowMargin) {
  AccelLimiter l;
  const double trim = l.update(forward(2.0, 1.5), kDt).trim_up_mps2;  // beyond LIN_ACCEL
  ASSERT_GT(trim, 0.0);
  AccelLimitInput in = forward(2.0, 0.5);
  in.catch_up_mps2 = 1.0;
  EXPECT_NEAR(l.update(in, kDt).accel_mps2, 1.0 + AccelLimiter::kCatchUpNarrow_mps2 - trim, 1e-12);
}

TEST(AccelLimiter, WithoutAMeasurementOnlyTheOpenLoopCutActs) {
  AccelLimiter l;
  AccelLimitInput in = forward(0.9, 5.0);
  in.meas_valid = false;
  const AccelLimitOutput o = l.update(in, kDt);
  EXPECT_DOUBLE_EQ(o.accel_mps2, 0.9);
  EXPECT_DOUBLE_EQ(o.trim_up_mps2, 0.0);
}

TEST(AccelLimiter, TheLinAccelCutStartsAtTheLightestCarsShare) {
  // Before the car has shown its mass the cut assumes the lightest: the model's force for
  // 0.85 LIN_ACCEL moves a car 15 % lighter than the model at exactly LIN_ACCEL.
  AccelLimiter l;
  AccelLimitInput in = forward(3.0, 0.0);
  in.light_scale = 0.85;
  const AccelLimitOutput o = l.update(in, kDt);
  EXPECT_DOUBLE_EQ(o.accel_mps2, 0.85);
  EXPECT_DOUBLE_EQ(o.scale_up, 0.85);
}

// A plant of gain k (model mass / true mass) with a first-order lag, driven at the cut for
// `steps`; returns the car's acceleration at the end.
double drive_at_cut(AccelLimiter& l, double k, int steps) {
  double a_car = 0.0;
  for (int i = 0; i < steps; ++i) {
    AccelLimitInput in = forward(3.0, a_car);
    in.light_scale = 0.85;
    a_car += 0.3 * (k * l.update(in, kDt).accel_mps2 - a_car);
  }
  return a_car;
}

TEST(AccelLimiter, ACarThatStaysBelowTheLimitAtTheCutRaisesItToLinAccel) {
  AccelLimiter l;
  EXPECT_NEAR(drive_at_cut(l, 1.0, 500), 1.0, 1e-3);  // the model's own mass
  EXPECT_DOUBLE_EQ(l.update(forward(3.0, 1.0), kDt).scale_up, 1.0);
}

TEST(AccelLimiter, TheRaiseWaitsUntilTheCarHasSettledAtTheCut) {
  AccelLimiter l;
  const int before = static_cast<int>(AccelLimiter::kRaiseDelay_s / kDt) - 2;
  drive_at_cut(l, 1.0, before);
  AccelLimitInput in = forward(3.0, 0.0);
  in.light_scale = 0.85;
  EXPECT_DOUBLE_EQ(l.update(in, kDt).scale_up, 0.85);
}

TEST(AccelLimiter, OnTheLightestCarTheCutKeepsItsShareAndTheCarItsLimit) {
  // 15 % lighter than the model: 0.85 x 1 / 0.85 = LIN_ACCEL, nothing to raise or take back.
  AccelLimiter l;
  EXPECT_NEAR(drive_at_cut(l, 1.0 / 0.85, 500), 1.0, 1e-3);
  EXPECT_NEAR(l.update(forward(3.0, 1.0), kDt).scale_up, 0.85, 1e-3);
}

TEST(AccelLimiter, ACarHeavierThanTheModelRaisesTheCutPastTheModelsForceToLinAccel) {
  // A full car (gain 0.78): at the model's force for LIN_ACCEL it shows 0.78; s+ goes on
  // rising past 1 until the car itself is at LIN_ACCEL (s+ = 1 / 0.78).
  AccelLimiter l;
  EXPECT_NEAR(drive_at_cut(l, 0.78, 1000), 1.0, 1e-3);
  EXPECT_NEAR(l.update(forward(3.0, 1.0), kDt).scale_up, 1.0 / 0.78, 2e-3);
}

TEST(AccelLimiter, TheCutPastTheModelsForceIsBoundedAtSMax) {
  AccelLimiter l;
  EXPECT_NEAR(drive_at_cut(l, 0.6, 1000), 0.6 * AccelLimiter::kScaleMax, 1e-3);
  EXPECT_DOUBLE_EQ(l.update(forward(3.0, 0.5), kDt).scale_up, AccelLimiter::kScaleMax);
}

TEST(AccelLimiter, TheRaisePastTheModelsForceWaitsLongerThanTheActuatorsLag) {
  // A car slower than the model is below the limit for a while after reaching the cut: that
  // lag must not read as mass, so s+ stays at 1 until t_h at the cut.
  AccelLimiter l;
  drive_at_cut(l, 0.78, static_cast<int>(AccelLimiter::kHeavyDelay_s / kDt) - 2);
  AccelLimitInput in = forward(3.0, 0.5);
  in.light_scale = 0.85;
  EXPECT_LE(l.update(in, kDt).scale_up, 1.0);
}

TEST(AccelLimiter, AnExcessAtTheCutTakesTheHeavyShareBackToTheModelsForceNotBelow) {
  // s+ learnt on a heavy car, then the car shows more than LIN_ACCEL (lighter load, a slope
  // now helping): s+ falls while the excess lasts, never below 1; with the trim it holds the
  // car at LIN_ACCEL.
  AccelLimiter l;
  drive_at_cut(l, 0.78, 1000);
  const double heavy = l.update(forward(3.0, 1.0), kDt).scale_up;
  const double a_car = drive_at_cut(l, 1.2, 1000);
  const AccelLimitOutput o = l.update(forward(3.0, a_car), kDt);
  EXPECT_LT(o.scale_up, heavy - 0.1);
  EXPECT_GE(o.scale_up, 1.0);
  EXPECT_NEAR(a_car, 1.0, 1e-2);
  EXPECT_GT(o.trim_up_mps2, 0.0);
  // Far lighter still: s+ reaches 1 and stays there, the trim takes back the rest.
  drive_at_cut(l, 2.0, 1000);
  EXPECT_DOUBLE_EQ(l.update(forward(3.0, 1.0), kDt).scale_up, 1.0);
}

// ACCEL_MEAS alternating +-amp around `mean` for n steps, the command below the cut.
AccelLimitOutput noisy_cruise(AccelLimiter& l, double mean, double amp, int n) {
  AccelLimitOutput o;
  for (int i = 0; i < n; ++i) o = l.update(forward(0.8, mean + (i % 2 == 0 ? amp : -amp)), kDt);
  return o;
}

TEST(AccelLimiter, TheSpecsSensorNoiseLeavesTheProportionalCorrectionUnbanded) {
  // Step-to-step change 2 x 0.03 = 0.06 m/s^2, below n_0: no band.
  AccelLimiter l;
  EXPECT_DOUBLE_EQ(noisy_cruise(l, 0.9, 0.03, 1000).noise_band_mps2, 0.0);
}

TEST(AccelLimiter, NoisierSensorsWidenTheBandSoNoiseAroundAMeanBelowTheLimitIsNotCorrected) {
  // Step-to-step change 2 x 0.08 = 0.16 m/s^2 (the sweep's x3 noise): band 2 (0.16 - 0.07) =
  // 0.18, held at b_max = 0.15; the car averages 0.95 (below LIN_ACCEL 1.0) and its noise peaks
  // at 1.03 are not taken off the command.
  AccelLimiter l;
  const AccelLimitOutput o = noisy_cruise(l, 0.95, 0.08, 1000);
  EXPECT_NEAR(o.noise_band_mps2, AccelLimiter::kNoiseBandMax_mps2, 1e-6);
  const AccelLimitOutput peak = l.update(forward(0.8, 1.03), kDt);
  EXPECT_DOUBLE_EQ(peak.accel_mps2, 0.8);
  // Beyond the band the correction acts as before.
  const AccelLimitOutput over = l.update(forward(0.8, 1.35), kDt);
  EXPECT_LT(over.accel_mps2, 0.8);
}

TEST(AccelLimiter, WithoutTheBandTheSameNoiseWouldBeCorrected) {
  // The same peak on a quiet sensor is taken off: the band is what makes the difference.
  AccelLimiter l;
  noisy_cruise(l, 0.95, 0.01, 1000);
  EXPECT_LT(l.update(forward(0.8, 1.03), kDt).accel_mps2, 0.8);
}

}  // namespace
}  // namespace ulc::core
