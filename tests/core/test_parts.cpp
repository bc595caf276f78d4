// Unit tests of the core's parts with hand-computed expectations: tracking mode, speed and
// grade estimation, speed control, steering, gear.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/fixtures.hpp"
#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/gear_manager.hpp"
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

TEST(GradeEstimator, ConvergesToTheResidualOfTheModel) {
  const params::VehicleParams v = test::pacifica();
  const params::SpeedControlParams p;
  GradeEstimator g(v, p);
  const ResistanceModel model(v, p);
  // Cruising at 10 m/s on a slope with g sin(theta) = 0.5: the axle torque that holds the
  // speed is (drag + roll + m 0.5) r.
  const double torque = (model.force_n(10.0) + v.mass_kg * 0.5) * v.wheel_radius_m;
  GradeEstimator::Result r;
  for (int i = 0; i < 1000; ++i) r = g.update(10.0, 0.0, torque, 0.0, 1.0, true, kDt);
  EXPECT_NEAR(r.grade_accel_mps2, 0.5, 1e-6);
}

TEST(GradeEstimator, IsHeldAtStandstill) {
  const params::VehicleParams v = test::pacifica();
  GradeEstimator g(v, params::SpeedControlParams{});
  for (int i = 0; i < 500; ++i) g.update(0.0, 0.0, 0.0, 1600.0, 1.0, true, kDt);
  EXPECT_EQ(g.grade_accel_mps2(), 0.0);
}

TEST(GradeEstimator, IsClampedToMaxGrade) {
  const params::VehicleParams v = test::pacifica();
  GradeEstimator g(v, params::SpeedControlParams{});
  GradeEstimator::Result r;
  for (int i = 0; i < 2000; ++i) r = g.update(10.0, -5.0, 0.0, 0.0, 1.0, true, kDt);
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

TEST(SpeedControl, CruiseThrottleIsDragPlusRollOverTmax) {
  // 20 m/s, no error: F = 0.5 * 1.225 * 0.93 * 400 + 0.012 * 2242 * g = 227.85 + 263.84 N,
  // T = F * 0.365 = 179.47 N-m, T_max(20) = 214000 * 0.365 / 20 = 3905.5 N-m.
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  c.update(driving(20.0), kDt);  // engagement step
  const SpeedControlOutput o = c.update(driving(20.0), kDt);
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
  c.update(driving(10.0, -2.0), kDt);
  const SpeedControlOutput o = c.update(driving(10.0, -2.0), kDt);
  const double force = -2.0 * 2242.0 + 0.5 * 1.225 * 0.93 * 100.0 + 0.012 * 2242.0 * kG;
  EXPECT_NEAR(o.brake_torque_nm, -force * 0.365, 1e-9);
  EXPECT_EQ(o.throttle_fraction, 0.0);
  EXPECT_TRUE(o.braking);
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

TEST(SpeedControl, IntegratorHoldsWhileTheThrottleIsSaturated) {
  const params::VehicleParams v = test::pacifica();
  SpeedController c(v, test::shipped());
  SpeedControlInput in = driving(10.0, 3.0);
  in.speed_ref_mps = 15.0;  // 5 m/s behind, 3 m/s^2 wanted: far above T_max
  c.update(in, kDt);
  SpeedControlOutput o;
  for (int i = 0; i < 50; ++i) o = c.update(in, kDt);
  EXPECT_TRUE(o.throttle_saturated);
  EXPECT_TRUE(o.anti_windup);
  EXPECT_TRUE(o.saturated_against_error);
  EXPECT_EQ(o.integrator_mps2, 0.0);
  EXPECT_EQ(o.throttle_fraction, 1.0);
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
  c.update(driving(0.5), kDt);
  const SpeedControlOutput o = c.update(driving(0.5), kDt);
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
  // swa = 16.2 (atan(3.089 * 0.005) + 0.0035 * 400 * 0.005) rad = 20.832 deg -> MAX_ANG 20.
  SteeringController s(test::pacifica(), open_loop());
  const SteeringBounds b = s.bounds(20.0, 1.0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(b.curvature_max_1pm, 0.005);
  const double swa = 16.2 * (std::atan(3.089 * 0.005) + 0.0035 * 2.0) * 180.0 / kPi;
  EXPECT_NEAR(b.max_ang_deg, swa, 1e-9);
  EXPECT_NEAR(b.max_ang_deg, 20.832, 1e-3);
  EXPECT_EQ(std::lround(std::floor(b.max_ang_deg / 5.0)) * 5, 20);
}

TEST(Steering, MaxRateIsTheWheelRateOfAngAccel) {
  // 20 m/s, ANG_ACCEL 1: 16.2 (3.089 + 0.0035 * 400) * 1 / 20 rad/s = 3.63609 rad/s = 208.33 deg/s.
  SteeringController s(test::pacifica(), open_loop());
  EXPECT_NEAR(s.bounds(20.0, 1.0, 4.0, 1.0).max_rate_degps,
              16.2 * (3.089 + 0.0035 * 400.0) / 20.0 * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(s.bounds(20.0, 1.0, 4.0, 1.0).max_rate_degps, 208.33, 0.01);
}

TEST(Steering, AtLowSpeedBoundsAreThePhysicalOnes) {
  SteeringController s(test::pacifica(), open_loop());
  const SteeringBounds b = s.bounds(0.5, 1.0, 4.0, 1.0);
  EXPECT_DOUBLE_EQ(b.max_ang_deg, 550.0);
  EXPECT_DOUBLE_EQ(b.max_rate_degps, 500.0);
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
