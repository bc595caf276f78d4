// Unit tests of the core's parts with hand-computed expectations: tracking mode, speed and
// grade estimation, speed control, steering, gear.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tests/core/fixtures.hpp"
#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/gear_manager.hpp"
#include "ulc/core/limits.hpp"
#include "ulc/core/grade_estimator.hpp"
#include "ulc/core/speed_controller.hpp"
#include "ulc/core/speed_estimator.hpp"
#include "ulc/core/steering_controller.hpp"
#include "ulc/core/tracking_mode.hpp"

namespace ulc::core {
namespace {

constexpr double kDt = 0.02;
constexpr double kG = kGravity_mps2;

// ---------------------------------------------------------------------------------------------
// Tracking mode.

TrackingInputs tracking(bool engaged = false, double error = 0.0, bool saturated = false) {
  return {true, engaged, saturated, error};
}

TEST(TrackingMode, EngagementIsLooseThenTightAfterTheHold) {
  TrackingModeSelector t(params::TrackingParams{});  // hold 0.5 s = 25 steps
  EXPECT_EQ(t.update(tracking(true), kDt), TrackingMode::kLoose);
  EXPECT_EQ(t.reason(), LooseReason::kEngaging);
  for (int i = 0; i < 24; ++i) EXPECT_EQ(t.update(tracking(), kDt), TrackingMode::kLoose) << i;
  EXPECT_EQ(t.reason(), LooseReason::kEngaging);
  EXPECT_EQ(t.update(tracking(), kDt), TrackingMode::kTight);
  EXPECT_EQ(t.reason(), LooseReason::kNone);
}

TEST(TrackingMode, LargeErrorGoesLooseAtOnce) {
  TrackingModeSelector t(params::TrackingParams{});
  t.update(tracking(true), kDt);
  for (int i = 0; i < 30; ++i) t.update(tracking(), kDt);
  ASSERT_EQ(t.mode(), TrackingMode::kTight);
  EXPECT_EQ(t.update(tracking(false, 0.99), kDt), TrackingMode::kTight);
  EXPECT_EQ(t.update(tracking(false, -1.01), kDt), TrackingMode::kLoose);
  EXPECT_EQ(t.reason(), LooseReason::kSpeedError);
}

TEST(TrackingMode, SaturationCountsOnlyAfterSaturationTime) {
  TrackingModeSelector t(params::TrackingParams{});  // 0.2 s = 10 steps
  t.update(tracking(true), kDt);
  for (int i = 0; i < 30; ++i) t.update(tracking(), kDt);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(t.update(tracking(false, 0.0, true), kDt), TrackingMode::kTight);
  EXPECT_EQ(t.update(tracking(false, 0.0, true), kDt), TrackingMode::kLoose);
  EXPECT_EQ(t.reason(), LooseReason::kSaturated);
}

TEST(TrackingMode, PedalsInactiveIsLoose) {
  TrackingModeSelector t(params::TrackingParams{});
  EXPECT_EQ(t.update({false, false, false, 0.0}, kDt), TrackingMode::kLoose);
  EXPECT_EQ(t.reason(), LooseReason::kPedalsInactive);
}

// ---------------------------------------------------------------------------------------------
// Speed estimation.

TEST(SpeedEstimator, SpeedIsTheRearWheelMeanTimesTheRadius) {
  const params::VehicleParams v = test::pacifica();
  SpeedEstimator e(v, params::SpeedControlParams{});
  const dbw::WheelSpeedReport w{0.0, 0.0, 9.0, 11.0};
  const SpeedMeasurement m = e.update(w, true, dbw::SteeringReport{}, false, dbw::Gear::kDrive, kDt);
  EXPECT_DOUBLE_EQ(m.speed_mps, 10.0 * 0.365);
  EXPECT_DOUBLE_EQ(m.yaw_rate_radps, 0.365 * 2.0 / 1.73);
  EXPECT_TRUE(m.from_wheels);
}

TEST(SpeedEstimator, UnsignedWheelSpeedsTakeTheSignOfTheGear) {
  params::SpeedControlParams p;
  p.wheel_speed_signed = false;
  SpeedEstimator e(test::pacifica(), p);
  const dbw::WheelSpeedReport w{0.0, 0.0, 2.0, 2.0};
  EXPECT_DOUBLE_EQ(e.update(w, true, {}, false, dbw::Gear::kReverse, kDt).speed_mps, -0.73);
}

TEST(SpeedEstimator, AccelIsAFilteredDerivative) {
  // tau 0.1 s, dt 0.02 s: a step of 0.1 m/s gives a = 0.1 / (0.1 + 0.02) = 0.8333 m/s^2,
  // the next step with no change a = 0.1 * 0.8333 / 0.12 = 0.6944 m/s^2.
  SpeedEstimator e(test::pacifica(), params::SpeedControlParams{});
  e.update({0, 0, 0, 0}, true, {}, false, dbw::Gear::kDrive, kDt);
  const double w = 0.1 / 0.365;
  EXPECT_NEAR(e.update({0, 0, w, w}, true, {}, false, dbw::Gear::kDrive, kDt).accel_mps2, 0.1 / 0.12, 1e-12);
  EXPECT_NEAR(e.update({0, 0, w, w}, true, {}, false, dbw::Gear::kDrive, kDt).accel_mps2,
              0.1 * (0.1 / 0.12) / 0.12, 1e-12);
}

TEST(SpeedEstimator, WithoutWheelSpeedsFallsBackToTheSteeringReport) {
  SpeedEstimator e(test::pacifica(), params::SpeedControlParams{});
  dbw::SteeringReport s;
  s.speed_kph = 36.0;
  const SpeedMeasurement m = e.update({}, false, s, true, dbw::Gear::kReverse, kDt);
  EXPECT_DOUBLE_EQ(m.speed_mps, -10.0);
  EXPECT_FALSE(m.from_wheels);
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.accel_mps2, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Grade estimation.

GradeEstimator::Input moving_at(double speed_mps, double accel_mps2, double axle_torque_nm) {
  GradeEstimator::Input in;
  in.speed_mps = speed_mps;
  in.accel_meas_mps2 = accel_mps2;
  in.axle_torque_nm = axle_torque_nm;
  in.in_gear = true;
  in.valid = true;
  return in;
}

GradeEstimator::Input standing_with(double axle_torque_nm, double brake_torque_nm) {
  GradeEstimator::Input in = moving_at(0.0, 0.0, axle_torque_nm);
  in.brake_torque_nm = brake_torque_nm;
  in.stationary = true;
  return in;
}

TEST(GradeEstimator, ConvergesToTheResidualOfTheModel) {
  const params::VehicleParams v = test::pacifica();
  const params::SpeedControlParams p;
  GradeEstimator g(v, p);
  const ResistanceModel model(v, p);
  // Cruising at 10 m/s on a slope with g sin(theta) = 0.5: the axle torque that holds the
  // speed is (drag + roll + m 0.5) r.
  const double torque = (model.force_n(10.0) + v.mass_kg * 0.5) * v.wheel_radius_m;
  GradeEstimator::Result r;
  for (int i = 0; i < 1000; ++i) r = g.update(moving_at(10.0, 0.0, torque), kDt);
  EXPECT_NEAR(r.grade_accel_mps2, 0.5, 1e-6);
  EXPECT_TRUE(r.known);
}

TEST(GradeEstimator, IsKnownOnceItHasFilteredForItsTimeConstantWhileMoving) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.grade_filter_s = 0.3;
  GradeEstimator g(v, p);
  GradeEstimator::Result r;
  for (int i = 0; i < 14; ++i) r = g.update(moving_at(5.0, 0.0, 0.0), kDt);  // 0.28 s
  EXPECT_FALSE(r.known);
  r = g.update(moving_at(5.0, 0.0, 0.0), kDt);  // 0.30 s
  EXPECT_TRUE(r.known);
  g.reset();
  EXPECT_FALSE(g.update(standing_with(0.0, 1600.0), kDt).known);
}

TEST(GradeEstimator, IsHeldWhileTheBrakeHoldsTheCar) {
  const params::VehicleParams v = test::pacifica();
  GradeEstimator g(v, params::SpeedControlParams{});
  // The band |T r^-1 - m g sin| <= 1600 / r + F_roll contains 0: nothing to learn.
  for (int i = 0; i < 500; ++i) g.update(standing_with(0.0, 1600.0), kDt);
  EXPECT_EQ(g.grade_accel_mps2(), 0.0);
}

TEST(GradeEstimator, StandingWithTheBrakeReleasedTheSlopeIsAtLeastTheDriveMinusFriction) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.0;  // the axle torque is its demand
  GradeEstimator g(v, p);
  // 1000 N-m holds the car still with no brake: g sin(theta) >= (1000 / 0.365 - 0.012 m g) / m
  // = (2739.73 - 263.93) / 2242 = 1.10428 m/s^2. The band moves the estimate at 10 m/s^3,
  // i.e. 0.2 per 20 ms step, using the band of two steps before (STATNRY, reported every 20 ms,
  // may lag a breakaway by a report period and a step, and a band from the breakaway itself
  // would read a flat road as a hill).
  const double bound = (1000.0 / v.wheel_radius_m - v.rolling_resistance * v.mass_kg * kG) / v.mass_kg;
  EXPECT_NEAR(bound, 1.10432, 1e-5);
  for (int i = 0; i < 2; ++i) {
    g.update(standing_with(1000.0, 0.0), kDt);
    EXPECT_EQ(g.grade_accel_mps2(), 0.0);
  }
  g.update(standing_with(1000.0, 0.0), kDt);
  EXPECT_NEAR(g.grade_accel_mps2(), 0.2, 1e-12);
  for (int i = 0; i < 20; ++i) g.update(standing_with(1000.0, 0.0), kDt);
  EXPECT_NEAR(g.grade_accel_mps2(), bound, 1e-12);
}

TEST(GradeEstimator, TheStaticBandStaysOutOfAKnownSlope) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.0;
  GradeEstimator g(v, p);
  for (int i = 0; i < 200; ++i) g.update(moving_at(5.0, 0.0, 0.0), kDt);  // known: about flat
  const double flat = g.grade_accel_mps2();
  for (int i = 0; i < 50; ++i) g.update(standing_with(1000.0, 0.0), kDt);
  EXPECT_EQ(g.grade_accel_mps2(), flat);
}

// A car standing in gear with the brake at brake_nm and creep 350 N-m (no lag), then rolling at
// speed_mps with the brake released: returns the estimate after the breakaway.
GradeEstimator::Result break_away(GradeEstimator& g, double brake_nm, double speed_mps) {
  for (int i = 0; i < 10; ++i) g.update(standing_with(350.0, brake_nm), kDt);
  GradeEstimator::Input rolling = moving_at(0.01, 0.0, 350.0);  // STATNRY clear, |v| in the noise
  rolling.brake_torque_nm = brake_nm;
  GradeEstimator::Result r = g.update(rolling, kDt);
  EXPECT_FALSE(r.breakaway);
  rolling.speed_mps = speed_mps;
  return g.update(rolling, kDt);
}

TEST(GradeEstimator, RollingForwardOffTheBrakeBoundsTheSlopeByTheBandsLowerEdge) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.0;
  GradeEstimator g(v, p);
  // Down a hill, the car rolls forward with 900 N-m of brake still on against 350 N-m of creep:
  // g sin(theta) <= (350 - 900) / 0.365 / 2242 - 0.012 g = -0.78978 m/s^2, known from then.
  const double lo = ((350.0 - 900.0) / v.wheel_radius_m - v.rolling_resistance * v.mass_kg * kG) / v.mass_kg;
  EXPECT_NEAR(lo, -0.78978, 1e-5);
  const GradeEstimator::Result r = break_away(g, 900.0, 0.04);
  EXPECT_TRUE(r.breakaway);
  EXPECT_TRUE(r.known);
  EXPECT_NEAR(r.grade_accel_mps2, lo, 1e-12);
}

TEST(GradeEstimator, RollingBackOffTheBrakeBoundsTheSlopeByTheBandsUpperEdge) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.0;
  GradeEstimator g(v, p);
  // Up a hill, the car rolls back with 500 N-m of brake: g sin(theta) >= (350 + 500) / 0.365 /
  // 2242 + 0.012 g = 1.15638 m/s^2.
  const double hi = ((350.0 + 500.0) / v.wheel_radius_m + v.rolling_resistance * v.mass_kg * kG) / v.mass_kg;
  EXPECT_NEAR(hi, 1.15638, 1e-5);
  const GradeEstimator::Result r = break_away(g, 500.0, -0.04);
  EXPECT_TRUE(r.breakaway);
  EXPECT_TRUE(r.known);
  EXPECT_NEAR(r.grade_accel_mps2, hi, 1e-12);
}

TEST(GradeEstimator, ABreakawayThatAgreesWithTheEstimateLeavesTheSlopeUnknown) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.0;
  GradeEstimator g(v, p);
  // Standing with 100 N-m of brake against 350 N-m of creep, the static band already lifted the
  // estimate to its lower edge (350 - 100) / 0.365 / 2242 - 0.012 g = 0.18782 m/s^2; rolling
  // forward says g sin(theta) <= that edge, which it already is: nothing new, still unknown.
  const double lo = ((350.0 - 100.0) / v.wheel_radius_m - v.rolling_resistance * v.mass_kg * kG) / v.mass_kg;
  EXPECT_NEAR(lo, 0.18782, 1e-5);
  const GradeEstimator::Result r = break_away(g, 100.0, 0.04);
  EXPECT_FALSE(r.breakaway);
  EXPECT_FALSE(r.known);
  EXPECT_NEAR(r.grade_accel_mps2, lo, 1e-12);
}

TEST(GradeEstimator, ComparesTheMeasuredAccelerationWithTheLaggedAxleTorque) {
  const params::VehicleParams v = test::pacifica();
  params::SpeedControlParams p;
  p.powertrain_lag_s = 0.25;
  p.accel_filter_s = 0.0;
  p.grade_filter_s = 0.05;
  GradeEstimator g(v, p);
  const ResistanceModel model(v, p);
  const double cruise = model.force_n(10.0) * v.wheel_radius_m;
  for (int i = 0; i < 500; ++i) g.update(moving_at(10.0, 0.0, cruise), kDt);
  // A step of the demand by 100 N-m (inside the settled band of 150 N-m): the axle torque, and
  // so the acceleration, follow it through the lag, x += (1 - exp(-dt / tau)) (u - x) per step. A car
  // that shows exactly that acceleration is on a flat road.
  double lagged = cruise;
  for (int i = 0; i < 100; ++i) {
    lagged += (1.0 - std::exp(-kDt / 0.25)) * (cruise + 100.0 - lagged);
    const double accel = (lagged - cruise) / v.wheel_radius_m / v.mass_kg;
    g.update(moving_at(10.0, accel, cruise + 100.0), kDt);
  }
  EXPECT_NEAR(g.grade_accel_mps2(), 0.0, 1e-9);
}

TEST(GradeEstimator, WithTheAppliedGainALighterCarsBrakingReadsAsFlat) {
  // A car 13 % lighter than the model (k = 1.15) braking at 1500 N-m on the flat shows 1.15 times
  // the model's deceleration: without the gain the estimator reads the extra deceleration as
  // uphill, with k_a = 1.15 it reads the flat road.
  const params::VehicleParams v = test::pacifica();
  const params::SpeedControlParams p;
  const ResistanceModel model(v, p);
  const double push = (-1500.0 / v.wheel_radius_m - model.force_n(10.0)) / v.mass_kg;
  GradeEstimator::Input in = moving_at(10.0, 1.15 * push, 0.0);
  in.brake_torque_nm = 1500.0;
  GradeEstimator without(v, p);
  GradeEstimator with(v, p);
  for (int i = 0; i < 1000; ++i) without.update(in, kDt);
  in.accel_gain = 1.15;
  for (int i = 0; i < 1000; ++i) with.update(in, kDt);
  EXPECT_NEAR(without.grade_accel_mps2(), -0.15 * push, 1e-9);
  EXPECT_GT(without.grade_accel_mps2(), 0.2);
  EXPECT_NEAR(with.grade_accel_mps2(), 0.0, 1e-9);
}

TEST(GradeEstimator, IsClampedToMaxGrade) {
  const params::VehicleParams v = test::pacifica();
  GradeEstimator g(v, params::SpeedControlParams{});
  GradeEstimator::Result r;
  for (int i = 0; i < 2000; ++i) r = g.update(moving_at(10.0, -5.0, 0.0), kDt);
  EXPECT_NEAR(r.grade_accel_mps2, 0.3 * kG, 1e-12);
  EXPECT_TRUE(r.clamped);
}

// ---------------------------------------------------------------------------------------------
// Speed control.

SpeedControlInput driving(double v, double a_ref = 0.0) {
  SpeedControlInput in;
  in.active = true;
  in.target_mps = v;
  in.speed_ref_mps = v;
  in.accel_ref_mps2 = a_ref;
  in.speed_mps = v;
  in.drive_allowed = true;
  return in;
}

// The lag compensation closes a share 1 - exp(-dt / torque_response_s) of the gap between the
// modelled and the wanted torque per step: with the shipped 0.03 s, 0.487 per 20 ms step, so
// after 60 steps the commands equal the wanted torques to 1e-17 of the first gap.
constexpr int kSettle = 60;

TEST(SpeedControl, CruiseThrottleIsDragPlusRollOverTmax) {
  // 20 m/s, no error: F = 0.5 * 1.225 * 0.93 * 400 + 0.012 * 2242 * g = 227.85 + 263.84 N,
  // T = F * 0.365 = 179.47 N-m, T_max(20) = 214000 * 0.365 / 20 = 3905.5 N-m.
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(driving(20.0), kDt);
  const double force = 0.5 * 1.225 * 0.93 * 400.0 + 0.012 * 2242.0 * kG;
  EXPECT_NEAR(o.wheel_force_n, force, 1e-9);
  EXPECT_NEAR(o.drive_torque_max_nm, 3905.5, 1e-9);
  EXPECT_NEAR(o.throttle_fraction, force * 0.365 / 3905.5, 1e-12);
  EXPECT_EQ(o.brake_torque_nm, 0.0);
  EXPECT_EQ(o.state, LonState::kDriving);
}

TEST(SpeedControl, DecelerationBrakesWithTheInverseModel) {
  // 10 m/s, a_ref = -2: F = -2 * 2242 + 56.96 + 263.84 = -4163.2 N -> 1519.6 N-m of brake.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  SpeedControlInput in = driving(10.0, -2.0);
  in.lin_decel_mps2 = 2.0;
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(in, kDt);
  const double force = -2.0 * 2242.0 + 0.5 * 1.225 * 0.93 * 100.0 + 0.012 * 2242.0 * kG;
  EXPECT_NEAR(o.brake_torque_nm, -force * 0.365, 1e-9);
  EXPECT_EQ(o.throttle_fraction, 0.0);
  EXPECT_TRUE(o.braking);
}

TEST(SpeedControl, ALearntLighterCarGetsTheForceOfItsOwnMass) {
  // 10 m/s, a_ref = 1, a slope of 0.5 estimated: F = m / k_a (1 + 0.5) + drag + roll + D v^2.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  SpeedControlInput in = driving(10.0, 1.0);
  in.lin_accel_mps2 = 2.0;
  in.grade_accel_mps2 = 0.5;
  const double road = 0.5 * 1.225 * 0.93 * 100.0 + 0.012 * 2242.0 * kG;
  EXPECT_NEAR(c.wheel_force_n(1.0, in), 2242.0 * 1.5 + road, 1e-9);
  in.accel_gain = 1.15;
  in.extra_drag_kgpm = 0.2;
  EXPECT_NEAR(c.wheel_force_n(1.0, in), 2242.0 / 1.15 * 1.5 + road + 0.2 * 100.0, 1e-9);
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(in, kDt);
  EXPECT_NEAR(o.wheel_force_n, c.wheel_force_n(1.0, in), 1e-9);
}

TEST(SpeedControl, SmallNegativeForceCoastsInsideTheBand) {
  // Wanted force -100 N, band 200 N: the throttle stays the pedal in use, at 0 (coasting).
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  const ResistanceModel model(v, p.speed_control);
  const double a = (-100.0 - model.force_n(20.0)) / v.mass_kg;
  c.update(driving(20.0, a), kDt);
  const SpeedControlOutput o = c.update(driving(20.0, a), kDt);
  EXPECT_TRUE(o.coasting);
  EXPECT_FALSE(o.braking);
  EXPECT_EQ(o.throttle_fraction, 0.0);
  EXPECT_EQ(o.brake_torque_nm, 0.0);
}

TEST(SpeedControl, HoldsAtStandstillWithTheHoldTorque) {
  const params::VehicleParams v = test::pacifica();
  const params::ControllerParams p = test::shipped();
  SpeedController c(v, p);
  SpeedControlInput in = driving(0.0);
  const SpeedControlOutput o = c.update(in, kDt);
  EXPECT_EQ(o.state, LonState::kHolding);
  EXPECT_EQ(o.brake_torque_nm, p.standstill.hold_brake_torque_nm);
  EXPECT_GE(o.brake_torque_nm, 1.2 * v.mass_kg * kG * std::sin(std::atan(0.1)) * v.wheel_radius_m);
}

TEST(SpeedControl, StoppingRampsTheBrakeUpToTheHold) {
  const params::VehicleParams v = test::pacifica();
  const params::ControllerParams p = test::shipped();
  SpeedController c(v, p);
  c.update(driving(5.0), kDt);  // engaged while driving
  SpeedControlInput in = driving(0.05);
  in.target_mps = 0.0;
  in.speed_ref_mps = 0.0;
  SpeedControlOutput o = c.update(in, kDt);
  ASSERT_EQ(o.state, LonState::kHolding);
  const double first = o.brake_torque_nm;
  o = c.update(in, kDt);
  EXPECT_NEAR(o.brake_torque_nm - first, p.standstill.hold_apply_rate_nmps * kDt, 1e-9);
}

TEST(SpeedControl, LaunchReleasesTheHoldAsDriveBuilds) {
  const params::VehicleParams v = test::pacifica();
  const params::ControllerParams p = test::shipped();
  SpeedController c(v, p);
  c.update(driving(0.0), kDt);  // holding
  // The reference leaves 0 with its slope rising at the jerk limit; the car is still held.
  SpeedControlInput in = driving(0.0, 0.0);
  in.target_mps = 5.0;
  auto advance = [&]() {
    in.accel_ref_mps2 = std::min(0.5, in.accel_ref_mps2 + p.speed_reference.jerk_mps3 * kDt);
    in.speed_ref_mps += in.accel_ref_mps2 * kDt;
  };
  advance();
  SpeedControlOutput o = c.update(in, kDt);
  EXPECT_EQ(o.state, LonState::kLaunching);
  double last = o.brake_torque_nm;
  EXPECT_LT(last, p.standstill.hold_brake_torque_nm);
  int steps = 1;
  while (o.state == LonState::kLaunching && steps < 100) {
    advance();
    o = c.update(in, kDt);
    EXPECT_LE(o.brake_torque_nm, last);
    last = o.brake_torque_nm;
    ++steps;
  }
  EXPECT_EQ(o.state, LonState::kDriving);
  EXPECT_LE(steps * kDt, p.standstill.launch_release_s + 2 * kDt);
}

TEST(SpeedControl, LaunchDrivePushesAgainstHalfTheMeasuredBrakeWhileTheCarStands) {
  // Launching, the same step with BRKTRQA 1000 N-m instead of 0: the drive wanted is larger by
  // k_b x 1000 = 500 N-m while the car stands (|v| < 0.15 m/s); once it moves, by nothing.
  const params::VehicleParams v = test::pacifica();
  const params::ControllerParams p = test::shipped();
  for (const double speed : {0.0, 0.2}) {
    double wanted[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i) {
      SpeedController c(v, p);
      SpeedControlInput in = driving(0.0);
      c.update(in, kDt);  // holding
      in.target_mps = 5.0;
      in.speed_ref_mps = 0.5;
      in.accel_ref_mps2 = 0.5;
      in.speed_mps = speed;
      in.brake_actual_nm = i == 0 ? 0.0 : 1000.0;
      const SpeedControlOutput o = c.update(in, kDt);
      ASSERT_FALSE(o.braking);
      wanted[i] = o.drive_torque_nm;
    }
    EXPECT_NEAR(wanted[1] - wanted[0], speed == 0.0 ? 500.0 : 0.0, 1e-9) << "speed " << speed;
  }
}

TEST(SpeedControl, LaunchWithAKnownSlopeHoldsOnlyWhatTheSlopeNeeds) {
  // Held, then a launch with the grade estimate known. The hold becomes 1.2 m g sin(theta) r:
  // for g sin(theta) = 0.5, 1.2 * 0.5 * 2242 * 0.365 = 491.0 N-m, minus the modelled drive
  // torque, the 350 N-m of creep held against so far: 141.0 N-m. On a known flat road: none.
  const params::VehicleParams v = test::pacifica();
  const params::ControllerParams p = test::shipped();
  for (const double grade : {0.5, 0.0}) {
    SpeedController c(v, p);
    SpeedControlInput in = driving(0.0);
    in.grade_accel_mps2 = grade;
    in.grade_known = true;
    c.update(in, kDt);  // holding
    in.target_mps = 5.0;
    in.accel_ref_mps2 = 0.5;  // the reference leaves 0
    const SpeedControlOutput o = c.update(in, kDt);
    EXPECT_EQ(o.state, LonState::kLaunching);
    EXPECT_NEAR(o.brake_torque_nm, grade > 0.0 ? 1.2 * 0.5 * 2242.0 * 0.365 - 350.0 : 0.0, 1e-9) << grade;
  }
}

TEST(SpeedControl, IntegratorHoldsWhileTheThrottleIsSaturated) {
  // At 40 m/s T_max = 214000 * 0.365 / 40 = 1952.75 N-m, i.e. 5350 N; drag (911 N) and rolling
  // resistance (264 N) leave 1.86 m/s^2 for the LIN_ACCEL of 3.0 asked for.
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  SpeedControlInput in = driving(40.0, 3.0);
  in.speed_ref_mps = 42.0;  // 2 m/s behind
  in.lin_accel_mps2 = 3.0;
  SpeedControlOutput o;
  for (int i = 0; i < 50; ++i) o = c.update(in, kDt);
  EXPECT_TRUE(o.throttle_saturated);
  EXPECT_TRUE(o.anti_windup);
  EXPECT_TRUE(o.saturated_against_error);
  EXPECT_EQ(o.integrator_mps2, 0.0);
  EXPECT_EQ(o.throttle_fraction, 1.0);
}

TEST(SpeedControl, TheAccelerationAskedForIsCutToLinAccel) {
  // 1 m/s behind at 10 m/s with a_ref = 1.0: a_ref + kp e = 1 + 3 * 1 = 4 m/s^2, cut to LIN_ACCEL
  // 1.5 plus the catch-up margin 0.07 (the car is behind and untrimmed, AccelLimiter), times the share s+ =
  // light_mass_ratio 0.85 while no measurement has shown the car heavier than the lightest:
  // F = 0.85 * 1.57 * 2242 + 68.92 + 263.84 = 3324.7 N.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  SpeedController c(v, p);
  SpeedControlInput in = driving(10.0, 1.0);
  in.speed_ref_mps = 11.0;
  in.speed_mps = 10.0;
  in.lin_accel_mps2 = 1.5;
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(in, kDt);
  const double force = 0.85 * (1.5 + AccelLimiter::kCatchUpWide_mps2) * 2242.0 + 0.5 * 1.225 * 0.93 * 121.0 + 0.012 * 2242.0 * kG;
  EXPECT_TRUE(o.accel_clamped);
  EXPECT_NEAR(o.wheel_force_n, force, 1e-9);
  EXPECT_EQ(o.integrator_mps2, 0.0) << "no windup against the cut";
  EXPECT_TRUE(o.saturated_against_error) << "the car cannot make up the error: loose tracking";
  // Slowing down, LIN_DECEL bounds it the same way: -1 - 3 * 1 = -4, cut to -(2 + 0.07).
  SpeedController d(v, p);
  in = driving(10.0, -1.0);
  in.speed_ref_mps = 9.0;
  in.lin_decel_mps2 = 2.0;
  for (int i = 0; i < kSettle; ++i) o = d.update(in, kDt);
  EXPECT_TRUE(o.accel_clamped);
  EXPECT_NEAR(o.wheel_force_n, -(2.0 + AccelLimiter::kCatchUpWide_mps2) * 2242.0 + 0.5 * 1.225 * 0.93 * 81.0 + 0.012 * 2242.0 * kG, 1e-9);
}

TEST(SpeedControl, InReverseLinAccelBoundsTheBackwardAcceleration) {
  // R, v_ref = -3: |v| grows with a negative acceleration, so LIN_ACCEL (1.0) bounds a_cmd
  // from below and LIN_DECEL (2.0) from above.
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  SpeedControlInput in = driving(-3.0, -0.5);
  in.speed_ref_mps = -4.0;  // 1 m/s behind (too slow backwards): -0.5 - 3 = -3.5
  in.direction = -1.0;
  in.lin_accel_mps2 = 1.0;
  in.lin_decel_mps2 = 2.0;
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(in, kDt);
  EXPECT_TRUE(o.accel_clamped);
  const ResistanceModel model(v, params::SpeedControlParams{});
  // LIN_ACCEL plus the catch-up margin of a car behind its reference, at the lightest car's
  // share 0.85 (AccelLimiter).
  EXPECT_NEAR(o.wheel_force_n, -0.85 * (1.0 + AccelLimiter::kCatchUpWide_mps2) * 2242.0 + model.force_n(-4.0), 1e-9);
}

TEST(SpeedControl, TheThrottleLeadsThePowertrainLagToTheResponseTime) {
  // From a settled cruise, the wanted drive torque steps by W. The model of the axle torque,
  // x += alpha (u - x) with alpha = 1 - exp(-0.02 / 0.25) = 0.076884, closes a share
  // beta = 1 - exp(-0.02 / 0.03) = 0.486583 of the gap per step if the command is
  // u = x + (beta / alpha) (W - x): the first command overshoots by beta / alpha = 6.3288.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(driving(20.0), kDt);
  const double t_max = o.drive_torque_max_nm;
  const double x0 = o.throttle_fraction * t_max;  // settled: the model equals the command
  SpeedControlInput in = driving(20.0, 0.5);
  o = c.update(in, kDt);  // a_ref 0.5 (no lead): W = x0 + 0.5 * 2242 * 0.365
  const double want = x0 + 0.5 * 2242.0 * 0.365;
  const double alpha = 1.0 - std::exp(-0.02 / 0.25);
  const double beta = 1.0 - std::exp(-0.02 / 0.03);
  EXPECT_NEAR(beta / alpha, 6.3288, 1e-4);
  EXPECT_NEAR(o.throttle_fraction * t_max, x0 + beta / alpha * (want - x0), 1e-6);
  // The modelled torque moved by beta (W - x0); the next command closes beta of what is left.
  const double x1 = x0 + beta * (want - x0);
  o = c.update(in, kDt);
  EXPECT_NEAR(o.throttle_fraction * t_max, x1 + beta / alpha * (want - x1), 1e-6);
}

// From a settled push at the LIN_ACCEL cut (0.85 of 1.0), the reference turns to slow the car
// while the force wanted stays positive (throttle side of the coast band). The throttle command
// clamps at 0, so the powertrain's torque falls only through its own lag, to
// x0 (1 - alpha); the brake takes the rest of what torque_response_s would have removed:
//   excess = x0 (1 - alpha) - (x0 + beta (W - x0)),  brake = (beta / alpha_b) excess
// with alpha_b = 1 - exp(-0.02 / 0.1) the brake's lag.
TEST(SpeedControl, WhenTheReferenceSlowsTheCarTheBrakeTakesWhatTheReleasedThrottleCannot) {
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(driving(10.0, 1.0), kDt);
  const double x0 = o.throttle_fraction * o.drive_torque_max_nm;
  o = c.update(driving(10.0, -0.1), kDt);
  const double force = -0.1 * 2242.0 + 0.5 * 1.225 * 0.93 * 100.0 + 0.012 * 2242.0 * kG;
  ASSERT_GT(force, -p.speed_control.coast_band_n);  // the throttle stays the pedal in use
  const double want = force * 0.365;
  const double alpha = 1.0 - std::exp(-0.02 / 0.25);
  const double beta = 1.0 - std::exp(-0.02 / 0.03);
  const double alpha_b = 1.0 - std::exp(-0.02 / 0.1);
  const double excess = x0 * (1.0 - alpha) - (x0 + beta * (want - x0));
  EXPECT_EQ(o.throttle_fraction, 0.0);
  EXPECT_FALSE(o.braking);
  EXPECT_NEAR(o.brake_torque_nm, beta / alpha_b * excess, 1e-6);
}

TEST(SpeedControl, AReleasedThrottleBrakesOnlyWhileTheReferenceSlowsTheCar) {
  // The same step down of the wanted torque with a_ref = 0 (a speed error or noise in the
  // feedback, not the reference): the throttle clamps at 0 and the brake stays off.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  p.speed_control.feedforward_lead_s = 0.0;
  SpeedController c(v, p);
  for (int i = 0; i < kSettle; ++i) c.update(driving(10.0, 1.0), kDt);
  const SpeedControlOutput o = c.update(driving(10.0, 0.0), kDt);
  EXPECT_EQ(o.throttle_fraction, 0.0);
  EXPECT_EQ(o.brake_torque_nm, 0.0);
}

TEST(SpeedControl, NoThrottleWhenTheGearCannotDrive) {
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  SpeedControlInput in = driving(5.0, 1.0);
  in.drive_allowed = false;
  c.update(in, kDt);
  EXPECT_EQ(c.update(in, kDt).throttle_fraction, 0.0);
}

TEST(SpeedControl, CreepIsHeldBackWithTheBrakeAtCrawlSpeed) {
  // 0.5 m/s steady, creep 350 * (1 - 0.5 / 2.5) = 280 N-m, wanted force only the rolling
  // resistance (F = 263.8 N + drag): the brake must take away the excess.
  const params::VehicleParams v = test::pacifica();
  params::ControllerParams p = test::shipped();
  SpeedController c(v, p);
  SpeedControlOutput o;
  for (int i = 0; i < kSettle; ++i) o = c.update(driving(0.5), kDt);
  const double force = 0.5 * 1.225 * 0.93 * 0.25 + 0.012 * 2242.0 * kG;
  EXPECT_TRUE(o.braking);
  EXPECT_NEAR(o.brake_torque_nm, 280.0 - force * 0.365, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Steering.

SteeringInput yaw(double yaw_radps, double v, double lat = 4.0, double ang = 1.0) {
  SteeringInput in;
  in.yaw_cmd = yaw_radps;
  in.speed_mps = v;
  in.lat_accel_mps2 = lat;
  in.ang_accel_radps2 = ang;
  return in;
}

params::SteeringParams open_loop() {
  params::SteeringParams p;
  p.yaw_feedback_ki_per_s = 0.0;
  p.lead_time_s = 0.0;
  return p;
}

TEST(Steering, MaxAngAt20MpsWithLatAccel2IsTheBicycleAngleOfTheBound) {
  // kappa_max = 2 / 400 = 0.005 1/m;
  // swa = 16.2 (atan(3.089 * 0.005) + 0.0035 * 400 * 0.005) rad = 20.832 deg; 0x078 reports it
  // rounded up to 5 deg steps: MAX_ANG 25 (Controller::make_report).
  SteeringController s(test::pacifica(), open_loop());
  const SteeringBounds b = s.bounds(20.0, 1.0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(b.curvature_max_1pm, 0.005);
  const double swa = 16.2 * (std::atan(3.089 * 0.005) + 0.0035 * 2.0) * 180.0 / kPi;
  EXPECT_NEAR(b.max_ang_deg, swa, 1e-9);
  EXPECT_NEAR(b.max_ang_deg, 20.832, 1e-3);
  EXPECT_EQ(round_up_to(b.max_ang_deg, kMaxAngStep_deg), 25.0);
}

TEST(Steering, TheReportStepsAndTheRateCapComeFromTheDescription) {
  EXPECT_EQ(kMaxAngStep_deg, 5.0);       // 0x078 MAX_ANG, 5 deg/LSB (NOTES.md)
  EXPECT_EQ(kMaxRateStep_degps, 8.0);    // 0x078 MAX_RATE, 8 deg/s/LSB
  EXPECT_EQ(kSteeringRateCap_degps, 496.0);  // SVEL 0xFA = 500 deg/s, down to 62 * 8
}

TEST(Limits, RoundUpToGivesTheSmallestWholeStepNotBelow) {
  EXPECT_EQ(round_up_to(20.832, 5.0), 25.0);
  EXPECT_EQ(round_up_to(45.0, 5.0), 45.0);  // a whole step stays
  EXPECT_EQ(round_up_to(0.0, 5.0), 0.0);
  EXPECT_EQ(round_up_to(208.33, 8.0), 216.0);
  EXPECT_EQ(round_up_to(496.0, 8.0), 496.0);
  EXPECT_TRUE(std::isnan(round_up_to(std::nan(""), 8.0)));
}

TEST(Steering, MaxRateIsTheWheelRateOfAngAccel) {
  // 20 m/s, ANG_ACCEL 1: 16.2 (3.089 + 0.0035 * 400) * 1 / 20 rad/s = 3.63609 rad/s = 208.33 deg/s.
  SteeringController s(test::pacifica(), open_loop());
  EXPECT_NEAR(s.bounds(20.0, 1.0, 4.0, 1.0).max_rate_degps,
              16.2 * (3.089 + 0.0035 * 400.0) / 20.0 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(s.bounds(20.0, 1.0, 4.0, 1.0).max_rate_degps, 208.33, 0.01);
}

TEST(Steering, LatAccelHoldsOnTheMeasuredMotionOfACarThatTurnsMoreThanTheModel) {
  // 15 m/s, LAT_ACCEL 1.0: kappa_max = 1 / 225 1/m. The car shows 1.5 m/s^2 (r = 0.1 rad/s) at
  // the bound: the trim grows by k_lat dt (1.5 - 1.0) / v^2 per cycle and the command falls
  // below kappa_max, reported as the LAT_ACCEL limit; under the limit, the room comes back.
  SteeringController s(test::pacifica(), open_loop());  // no yaw feedback, no lead: the trim only
  s.engage(0.0, 15.0);
  SteeringInput in = yaw(0.3, 15.0, 1.0, 5.0);  // ANG_ACCEL 5: the ramp is at the bound at once
  in.yaw_rate_valid = true;
  in.yaw_rate_meas_radps = 0.1;
  SteeringOutput o;
  for (int i = 0; i < 10; ++i) o = s.update(in, kDt);
  const double kappa_max = 1.0 / 225.0;
  EXPECT_NEAR(o.curvature_trim_1pm, 10 * 4.0 * kDt * 0.5 / 225.0, 1e-12);
  EXPECT_NEAR(o.curvature_cmd_1pm, kappa_max - o.curvature_trim_1pm, 1e-12);
  EXPECT_TRUE(o.lat_limited);
  in.yaw_rate_meas_radps = 0.5 / 15.0;  // 0.5 m/s^2: under the limit
  for (int i = 0; i < 200; ++i) o = s.update(in, kDt);
  EXPECT_DOUBLE_EQ(o.curvature_trim_1pm, 0.0);
  EXPECT_NEAR(o.curvature_cmd_1pm, kappa_max, 1e-12);
}

TEST(Steering, AtLowSpeedBoundsAreThePhysicalOnes) {
  SteeringController s(test::pacifica(), open_loop());
  const SteeringBounds b = s.bounds(0.5, 1.0, 4.0, 1.0);
  EXPECT_DOUBLE_EQ(b.max_ang_deg, 550.0);
  // SVEL's 500 deg/s in whole 8 deg/s MAX_RATE steps: 0x078 can report it exactly (raw 62).
  EXPECT_DOUBLE_EQ(b.max_rate_degps, 496.0);
  EXPECT_TRUE(b.curvature_max_is_stop);
}

TEST(Steering, YawRateBecomesCurvatureThroughTheSpeed) {
  // 0.2 rad/s at 10 m/s: kappa = 0.02 1/m (< 4 / 100); swa = 16.2 (atan(0.06178) + 0.0035 * 2).
  SteeringController s(test::pacifica(), open_loop());
  s.engage(0.0, 10.0);
  SteeringOutput o;
  for (int i = 0; i < 100; ++i) o = s.update(yaw(0.2, 10.0), kDt);
  EXPECT_DOUBLE_EQ(o.curvature_requested_1pm, 0.02);
  EXPECT_NEAR(o.curvature_cmd_1pm, 0.02, 1e-12);
  EXPECT_NEAR(o.swa_deg, 16.2 * (std::atan(3.089 * 0.02) + 0.0035 * 2.0) * 180.0 / kPi, 1e-9);
  EXPECT_FALSE(o.lat_limited);
}

TEST(Steering, NearStandstillTheYawRateIsReadAtTheMinimumSpeed) {
  SteeringController s(test::pacifica(), open_loop());
  s.engage(0.0, 0.0);
  EXPECT_DOUBLE_EQ(s.update(yaw(0.1, 0.2), kDt).curvature_requested_1pm, 0.1 / 1.0);
  SteeringInput rev = yaw(0.1, -0.2);
  rev.direction = -1.0;
  EXPECT_DOUBLE_EQ(s.update(rev, kDt).curvature_requested_1pm, -0.1);
}

TEST(Steering, CurvatureIsCappedAtLatAccelOverVSquared) {
  SteeringController s(test::pacifica(), open_loop());
  s.engage(0.0, 10.0);
  SteeringOutput o;
  for (int i = 0; i < 200; ++i) o = s.update(yaw(1.0, 10.0), kDt);
  EXPECT_DOUBLE_EQ(o.curvature_limited_1pm, 0.04);
  EXPECT_TRUE(o.lat_limited);
  EXPECT_NEAR(o.curvature_cmd_1pm, 0.04, 1e-12);
}

TEST(Steering, CurvatureRateIsAngAccelOverV) {
  // 10 m/s, ANG_ACCEL 1: the curvature moves 1 / 10 * 0.02 = 0.002 1/m per step.
  SteeringController s(test::pacifica(), open_loop());
  s.engage(0.0, 10.0);
  const SteeringOutput o = s.update(yaw(0.3, 10.0), kDt);
  EXPECT_NEAR(o.curvature_ramped_1pm, 0.002, 1e-15);
  EXPECT_TRUE(o.ang_limited);
}

TEST(Steering, EngagementStartsFromTheMeasuredAngleAndMovesAtMaxRate) {
  SteeringController s(test::pacifica(), open_loop());
  s.engage(100.0, 5.0);
  const SteeringOutput o = s.update(yaw(0.0, 5.0, 4.0, 5.1), kDt);
  EXPECT_NEAR(o.swa_deg, 100.0 - o.max_rate_degps * kDt, 1e-9);
  EXPECT_TRUE(o.rate_capped);
}

TEST(Steering, CurvatureModeIsPassedThroughToThePhysicalStop) {
  SteeringController s(test::pacifica(), open_loop());
  s.engage(0.0, 0.5);
  SteeringInput in = yaw(0.1999, 0.5);
  in.curvature_mode = true;
  SteeringOutput o;
  for (int i = 0; i < 300; ++i) o = s.update(in, kDt);
  EXPECT_LE(o.swa_deg, 550.0);
  EXPECT_GT(o.swa_deg, 500.0);
}

TEST(Steering, YawFeedbackRemovesASteadyUndersteerError) {
  params::SteeringParams p = open_loop();
  p.yaw_feedback_ki_per_s = 2.0;
  SteeringController s(test::pacifica(), p);
  s.engage(0.0, 10.0);
  SteeringInput in = yaw(0.2, 10.0);
  in.yaw_rate_valid = true;
  SteeringOutput o;
  for (int i = 0; i < 500; ++i) {
    in.yaw_rate_meas_radps = 0.9 * o.curvature_cmd_1pm * 10.0;  // the car turns 10 % less
    o = s.update(in, kDt);
  }
  EXPECT_NEAR(0.9 * o.curvature_cmd_1pm * 10.0, 0.2, 1e-4);
}

TEST(BicycleModel, CurvatureInvertsTheSteeringWheelAngle) {
  const BicycleModel m(test::pacifica());
  for (double v : {0.0, 5.0, 20.0}) {
    for (double k : {-0.15, -0.01, 0.0, 0.004, 0.1}) {
      EXPECT_NEAR(m.curvature(m.swa_deg(k, v), v), k, 1e-12) << v << " " << k;
    }
  }
}

TEST(LagStep, RemembersTheLastDtAndGivesLagStepsValueForEveryDt) {
  LagStep lag(0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double dt : {0.02, 0.02, 0.01, 0.0, 0.02, 0.5, 0.02}) {
    EXPECT_EQ(lag(dt), lag_step(dt, 0.3)) << dt;
  }
  EXPECT_TRUE(std::isnan(lag(nan)));
  EXPECT_EQ(lag(0.02), lag_step(0.02, 0.3));
  LagStep none(0.0);
  EXPECT_EQ(none(0.02), 1.0);
}

TEST(BicycleModel, CurvatureLowerBoundIsBelowTheStopsCurvatureAtEverySpeed) {
  const BicycleModel m(test::pacifica());
  const double stop_deg = test::pacifica().max_steering_wheel_angle_deg;
  for (double v = 0.0; v <= 60.0; v += 0.25) {
    const double bound = m.curvature_lower_bound(stop_deg, v);
    EXPECT_GT(bound, 0.0) << v;
    EXPECT_LT(bound, m.curvature(stop_deg, v)) << v;
  }
}

// bounds() uses the division-free forms (the step's cost): the same bits as the general ones.
TEST(BicycleModel, StraightLineSlopeAndRadianBoundEqualTheGeneralFormsBitForBit) {
  const BicycleModel m(test::pacifica());
  const double stop_deg = test::pacifica().max_steering_wheel_angle_deg;
  for (double v = -45.0; v <= 60.0; v += 0.37) {
    EXPECT_EQ(m.swa_per_curvature_straight(v), m.swa_per_curvature(0.0, v)) << v;
    EXPECT_EQ(m.curvature_lower_bound_rad(stop_deg / kDegPerRad, v), m.curvature_lower_bound(stop_deg, v)) << v;
  }
}

// bounds() skips Newton's method where LAT_ACCEL's curvature is below the stop's lower bound:
// its result must be the full computation's, bit for bit, on both sides of the switch.
TEST(Steering, BoundsEqualTheFullStopComputationOnBothSidesOfTheShortcut) {
  const params::VehicleParams car = test::pacifica();
  const BicycleModel m(car);
  const SteeringController s(car, open_loop());
  int stop_binds = 0;
  int lat_binds = 0;
  for (double lat : {1.0, 3.0, 6.0, 12.75}) {
    for (double v = -10.0; v <= 45.0; v += 0.01) {
      const SteeringBounds b = s.bounds(v, v < 0.0 ? -1.0 : 1.0, lat, 1.0);
      const double kappa_lat = lat / std::max(v * v, 1e-6);
      const double kappa_stop = m.curvature(car.max_steering_wheel_angle_deg, v);
      const bool is_stop = kappa_stop < kappa_lat;
      ASSERT_EQ(b.curvature_max_is_stop, is_stop) << v << " " << lat;
      ASSERT_EQ(b.curvature_max_1pm, is_stop ? kappa_stop : kappa_lat) << v << " " << lat;
      (is_stop ? stop_binds : lat_binds) += 1;
    }
  }
  EXPECT_GT(stop_binds, 100);  // both sides were exercised
  EXPECT_GT(lat_binds, 100);
}

// ---------------------------------------------------------------------------------------------
// Gear.

TEST(Gear, TargetIsGatedToTheGearsDirection) {
  GearManager g(params::ShiftParams{});
  EXPECT_EQ(g.update({false, false, -3.0, dbw::Gear::kDrive, false}, kDt).target_mps, 0.0);
  EXPECT_EQ(g.update({false, false, 3.0, dbw::Gear::kReverse, false}, kDt).target_mps, 0.0);
  EXPECT_EQ(g.update({false, false, -3.0, dbw::Gear::kReverse, false}, kDt).target_mps, -3.0);
  EXPECT_EQ(g.update({false, false, 3.0, dbw::Gear::kPark, false}, kDt).target_mps, 0.0);
  EXPECT_TRUE(g.update({false, false, 3.0, dbw::Gear::kNeutral, false}, kDt).gated);
}

TEST(Gear, ShiftsOnlyOnceHeldAndUntilConfirmed) {
  GearManager g(params::ShiftParams{});
  GearOutput o = g.update({true, false, -1.0, dbw::Gear::kDrive, false}, kDt);
  EXPECT_TRUE(o.started);
  EXPECT_FALSE(o.send);
  o = g.update({true, false, -1.0, dbw::Gear::kDrive, true}, kDt);
  EXPECT_TRUE(o.send);
  EXPECT_EQ(o.command, dbw::Gear::kReverse);
  o = g.update({true, false, -1.0, dbw::Gear::kReverse, true}, kDt);
  EXPECT_TRUE(o.completed);
  EXPECT_FALSE(o.send);
  EXPECT_EQ(o.target_mps, -1.0);
}

TEST(Gear, LeavingParkNeedsTheParkBit) {
  GearManager g(params::ShiftParams{});
  EXPECT_FALSE(g.update({true, false, 2.0, dbw::Gear::kPark, true}, kDt).send);
  const GearOutput o = g.update({true, true, 2.0, dbw::Gear::kPark, true}, kDt);
  EXPECT_TRUE(o.send);
  EXPECT_EQ(o.command, dbw::Gear::kDrive);
}

TEST(Gear, UnconfirmedShiftTimesOutAndWaits) {
  params::ShiftParams p;
  p.shift_timeout_s = 0.1;  // 5 steps
  GearManager g(p);
  GearOutput o;
  for (int i = 0; i < 5; ++i) o = g.update({true, false, 2.0, dbw::Gear::kNeutral, true}, kDt);
  EXPECT_TRUE(o.timed_out);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(g.update({true, false, 2.0, dbw::Gear::kNeutral, true}, kDt).send);
  g.update({true, false, 2.0, dbw::Gear::kNeutral, true}, kDt);
  EXPECT_TRUE(g.update({true, false, 2.0, dbw::Gear::kNeutral, true}, kDt).send);
}

}  // namespace
}  // namespace ulc::core
