// The twist-controller baseline against hand-computed values of its published laws, for the
// Pacifica: ratio 16.2, wheelbase 3.089 m, mass 2242 kg, wheel radius 0.365 m (m r = 818.33).

#include <gtest/gtest.h>

#include "ulc/baseline/twist_controller.hpp"
#include "ulc/params/yaml_fields.hpp"

namespace ulc::baseline {
namespace {

constexpr double kR = 0.365;
constexpr std::int64_t kStepNs = 20'000'000;

struct Rig {
  params::VehicleParams vehicle;
  TwistController ctl{vehicle};
  core::Inputs in;
  std::int64_t now_ns = 0;

  Rig() {
    in.command.age_s = 0.0;
    in.command.msg.pedals = true;
    in.command.msg.steer = true;
    in.gear.msg.state = dbw::Gear::kDrive;
    speed(0.0);
  }
  void speed(double v_mps) {
    in.wheel_speed.msg.rl_radps = in.wheel_speed.msg.rr_radps = v_mps / kR;
    in.wheel_speed.age_s = 0.0;
  }
  void command(double lin_vel_mps, double yaw = 0.0) {
    in.command.msg.lin_vel_mps = lin_vel_mps;
    in.command.msg.yaw_cmd = yaw;
  }
  core::Outputs step() {
    const core::Outputs out = ctl.step(in, now_ns);
    now_ns += kStepNs;
    return out;
  }
};

TEST(TwistSpeedLoop, ThrottleIsPiOnTwiceTheSpeedError) {
  Rig r;
  r.speed(5.0);
  r.command(6.0);               // a_cmd = 2.0 * 1.0 = 2.0 m/s^2
  core::Outputs o = r.step();  // e = 2.0 - 0: u = 0.4 * 2 + 0.1 * 0 = 0.8; I = 0.04
  ASSERT_TRUE(o.send_throttle);
  EXPECT_EQ(o.throttle.cmd_type, dbw::ThrottleCmdType::kPercent);
  EXPECT_TRUE(o.throttle.en);
  EXPECT_NEAR(o.throttle.pcmd, 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(o.brake.pcmd, 0.0);
  EXPECT_NEAR(o.diag.reference.accel_mps2, 2.0, 1e-12);
  o = r.step();  // same speed: raw accel 0; u = 0.8 + 0.1 * 0.04 = 0.804
  EXPECT_NEAR(o.throttle.pcmd, 0.804, 1e-12);
  o = r.step();  // I = 0.08: u = 0.808
  EXPECT_NEAR(o.throttle.pcmd, 0.808, 1e-12);
}

TEST(TwistSpeedLoop, AccelerationCommandIsClampedToThreeMps2) {
  Rig r;
  r.speed(5.0);
  r.command(25.0);  // 2.0 * 20 = 40 -> 3.0
  EXPECT_NEAR(r.step().diag.reference.accel_mps2, 3.0, 1e-12);
  r.command(-10.0 + 5.0);  // 2.0 * -10 = -20 -> -3.0 (also under the stop rule)
  EXPECT_NEAR(r.step().diag.reference.accel_mps2, -3.0, 1e-12);
}

TEST(TwistSpeedLoop, LimitMatchedClampIsTheLinAccelAndLinDecelInForce) {
  Rig r;
  TwistParams p;
  p.limits_from_config = true;
  TwistController ctl(r.vehicle, p);
  EXPECT_STREQ(ctl.name(), "baseline_limits");
  r.in.config.age_s = 0.5;
  r.in.config.msg.lin_accel_mps2 = 1.2;
  r.in.config.msg.lin_decel_mps2 = 0.9;
  r.speed(5.0);
  r.command(25.0);  // 2.0 * 20 = 40 -> LIN_ACCEL 1.2
  EXPECT_NEAR(ctl.step(r.in, 0).diag.reference.accel_mps2, 1.2, 1e-12);
  r.command(4.0);  // 2.0 * -1 = -2 -> -LIN_DECEL 0.9
  EXPECT_NEAR(ctl.step(r.in, kStepNs).diag.reference.accel_mps2, -0.9, 1e-12);
  r.in.config.age_s = 1.5;  // stale config: its own +-3
  r.command(25.0);
  EXPECT_NEAR(ctl.step(r.in, 2 * kStepNs).diag.reference.accel_mps2, 3.0, 1e-12);
}

TEST(TwistSpeedLoop, IntegralHoldsWhileTheThrottleIsClipped) {
  Rig r;
  r.speed(5.0);
  r.command(8.0);  // a_cmd = 3.0 (clamped); u = 0.4 * 3 = 1.2 -> 1.0: integral not updated
  for (int k = 0; k < 50; ++k) {
    EXPECT_DOUBLE_EQ(r.step().throttle.pcmd, 1.0);
  }
  r.command(5.625);  // a_cmd = 1.25: u = 0.4 * 1.25 + 0.1 * I = 0.5 only if I stayed 0
  EXPECT_NEAR(r.step().throttle.pcmd, 0.5, 1e-12);
}

TEST(TwistSpeedLoop, MeasuredAccelerationIsLowPassedWithTauHalfASecondAt50Hz) {
  Rig r;
  r.command(20.0);
  r.speed(0.0);
  core::Outputs o = r.step();  // first step: filter starts at 0
  EXPECT_DOUBLE_EQ(o.diag.measurements.speed.accel_mps2, 0.0);
  r.speed(0.02);  // raw accel 1 m/s^2; alpha = 1 / (0.5 / 0.02 + 1) = 1/26
  o = r.step();
  EXPECT_NEAR(o.diag.measurements.speed.accel_mps2, 1.0 / 26.0, 1e-12);
  r.speed(0.04);  // a_f = 1/26 + (1 - 1/26) / 26
  o = r.step();
  EXPECT_NEAR(o.diag.measurements.speed.accel_mps2, 1.0 / 26.0 + (25.0 / 26.0) / 26.0, 1e-12);
}

TEST(TwistBrake, TorqueIsMinusAccelTimesMassTimesWheelRadius) {
  Rig r;
  r.speed(10.0);
  r.command(9.5);  // a_cmd = -1.0 -> 1.0 * 2242 * 0.365 = 818.33 N-m, throttle 0
  const core::Outputs o = r.step();
  ASSERT_TRUE(o.send_brake);
  EXPECT_EQ(o.brake.cmd_type, dbw::BrakeCmdType::kTorque);
  EXPECT_NEAR(o.brake.pcmd, 818.33, 1e-9);
  EXPECT_DOUBLE_EQ(o.throttle.pcmd, 0.0);
}

TEST(TwistBrake, NoBrakeInsideTheDeadbandAndNoThrottleEither) {
  Rig r;
  r.speed(10.0);
  r.command(9.96);  // a_cmd = -0.08: above -0.1, so no brake; negative, so no throttle
  const core::Outputs o = r.step();
  EXPECT_DOUBLE_EQ(o.brake.pcmd, 0.0);
  EXPECT_DOUBLE_EQ(o.throttle.pcmd, 0.0);
}

TEST(TwistBrake, BrakingResetsTheThrottleIntegral) {
  Rig r;
  r.speed(5.0);
  r.command(6.0);
  r.step();
  r.step();  // I = 0.08 now
  r.command(4.0);
  r.step();  // braking: I = 0
  r.command(6.0);
  EXPECT_NEAR(r.step().throttle.pcmd, 0.8, 1e-12);  // 0.4 * 2 + 0.1 * 0
}

TEST(TwistStopRule, CommandAtOrBelowOneCmPerSecondBrakesWithAtLeast530Nm) {
  Rig r;
  r.speed(0.0);
  r.command(0.0);  // a_cmd = min(0, -530 / 818.33) -> exactly 530 N-m
  EXPECT_NEAR(r.step().brake.pcmd, 530.0, 1e-9);
  r.command(0.01);  // a_cmd = 0.02 -> still the stop rule
  EXPECT_NEAR(r.step().brake.pcmd, 530.0, 1e-9);
  r.speed(3.0);
  r.command(0.0);  // a_cmd = -6 -> -3: 3 * 818.33 > 530
  EXPECT_NEAR(r.step().brake.pcmd, 3.0 * 818.33, 1e-9);
  r.speed(0.0);
  r.command(0.02);  // above the stop threshold: a_cmd = 0.04, throttle
  const core::Outputs o = r.step();
  EXPECT_DOUBLE_EQ(o.brake.pcmd, 0.0);
  EXPECT_GT(o.throttle.pcmd, 0.0);
}

TEST(TwistSteering, AngleIsRatioTimesAtanOfWheelbaseTimesYawRateOverMeasuredSpeed) {
  Rig r;
  r.speed(10.0);
  r.command(10.0, 0.1);  // 16.2 atan(3.089 * 0.1 / 10) = 0.50024 rad = 28.6627 deg
  const core::Outputs o = r.step();
  ASSERT_TRUE(o.send_steering);
  EXPECT_EQ(o.steering.cmd_type, dbw::SteerCmdType::kAngle);
  EXPECT_TRUE(o.steering.en);
  EXPECT_NEAR(o.steering.scmd, 28.662725128983528, 1e-9);
}

TEST(TwistSteering, BelowHalfAMetrePerSecondTheCommandedSpeedIsUsed) {
  Rig r;
  r.speed(0.3);
  r.command(2.0, 0.1);  // 16.2 atan(3.089 * 0.1 / 2) = 142.2353 deg
  EXPECT_NEAR(r.step().steering.scmd, 142.2353046608563, 1e-9);
  r.command(0.05, 0.1);  // both speeds small: 0
  EXPECT_DOUBLE_EQ(r.step().steering.scmd, 0.0);
}

TEST(TwistSteering, AngleIsClampedTo8Point2RadAndHasNoLateralLimit) {
  Rig r;
  r.speed(1.0);
  r.command(1.0, 2.0);  // 16.2 atan(6.178) = 22.8 rad -> 8.2 rad = 469.825 deg
  EXPECT_NEAR(r.step().steering.scmd, 469.82539200727496, 1e-9);
  r.speed(30.0);
  r.command(30.0, 0.5);  // 15 m/s^2 lateral, not limited: 16.2 atan(3.089 * 0.5 / 30) = 47.7 deg
  EXPECT_NEAR(r.step().steering.scmd, 47.74424618457926, 1e-9);
}

TEST(TwistSteering, CurvatureModeSteersRatioTimesAtanOfWheelbaseTimesCurvature) {
  Rig r;
  r.in.command.msg.curv = true;
  r.speed(10.0);
  r.command(10.0, 0.02);  // 16.2 atan(3.089 * 0.02) = 57.2709 deg
  EXPECT_NEAR(r.step().steering.scmd, 57.27088955691846, 1e-9);
}

TEST(TwistSteering, ReverseSpeedFlipsTheAngleForTheSameYawRate) {
  Rig r;
  r.in.gear.msg.state = dbw::Gear::kReverse;
  r.speed(-5.0);
  r.command(-5.0, 0.1);  // 16.2 atan(3.089 * 0.1 / -5)
  EXPECT_NEAR(r.step().steering.scmd, -57.27088955691846, 1e-9);
}

TEST(TwistEnables, StaleCommandSendsNothingAndResetsTheIntegral) {
  Rig r;
  r.speed(5.0);
  r.command(6.0);
  r.step();
  r.step();  // I = 0.08
  r.in.command.age_s = 0.21;  // older than 10 periods
  const core::Outputs o = r.step();
  EXPECT_FALSE(o.send_throttle);
  EXPECT_FALSE(o.send_brake);
  EXPECT_FALSE(o.send_steering);
  EXPECT_TRUE(o.report.tmout);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, core::AxisReason::kCommandTimeout);
  r.in.command.age_s = 0.0;
  EXPECT_NEAR(r.step().throttle.pcmd, 0.8, 1e-12);  // integral started again from 0
}

TEST(TwistEnables, EachAxisIsSentOnlyWhileItsBitIsSet) {
  Rig r;
  r.in.command.msg.steer = false;
  core::Outputs o = r.step();
  EXPECT_FALSE(o.send_steering);
  EXPECT_TRUE(o.send_brake);
  r.in.command.msg.steer = true;
  r.in.command.msg.pedals = false;
  o = r.step();
  EXPECT_TRUE(o.send_steering);
  EXPECT_FALSE(o.send_brake);
  EXPECT_FALSE(o.send_throttle);
}

TEST(TwistEnables, WatchdogCountsUpPerFrameAndClearIsForwarded) {
  Rig r;
  r.in.command.msg.clear = true;
  for (std::uint8_t k = 0; k < 3; ++k) {
    const core::Outputs o = r.step();
    EXPECT_EQ(o.steering.count, k);
    EXPECT_EQ(o.brake.count, k);
    EXPECT_EQ(o.throttle.count, k);
    EXPECT_TRUE(o.steering.clear);
    EXPECT_TRUE(o.brake.clear);
  }
}

TEST(TwistGear, InParkItHoldsTheBrakeAndAsksForDriveWhenAllowed) {
  Rig r;
  r.in.gear.msg.state = dbw::Gear::kPark;
  r.command(5.0);
  core::Outputs o = r.step();  // SHIFT not set: no shift, hold with the stop rule
  EXPECT_FALSE(o.send_gear);
  EXPECT_NEAR(o.brake.pcmd, 530.0, 1e-9);
  r.in.command.msg.shift = true;
  o = r.step();  // PARK not set: may not leave park
  EXPECT_FALSE(o.send_gear);
  r.in.command.msg.park = true;
  o = r.step();
  ASSERT_TRUE(o.send_gear);
  EXPECT_EQ(o.gear.gcmd, dbw::Gear::kDrive);
  EXPECT_NEAR(o.brake.pcmd, 530.0, 1e-9);
  EXPECT_FALSE(r.step().send_gear);  // retried only after 0.5 s
  for (int k = 0; k < 23; ++k) r.step();
  EXPECT_TRUE(r.step().send_gear);  // 25 steps = 0.5 s after the first request
  r.in.gear.msg.state = dbw::Gear::kDrive;
  o = r.step();
  EXPECT_FALSE(o.send_gear);
  EXPECT_GT(o.throttle.pcmd, 0.0);
}

TEST(TwistGear, ReverseDrivesAlongTheDirectionOfTravel) {
  Rig r;
  r.in.command.msg.shift = true;
  r.command(-2.0);
  core::Outputs o = r.step();  // in drive, stopped, command backwards: brake and ask for reverse
  ASSERT_TRUE(o.send_gear);
  EXPECT_EQ(o.gear.gcmd, dbw::Gear::kReverse);
  EXPECT_NEAR(o.brake.pcmd, 3.0 * 818.33, 1e-9);  // a_cmd = 2 (-2 - 0) = -4 -> -3
  r.in.gear.msg.state = dbw::Gear::kReverse;
  r.speed(-1.0);
  o = r.step();  // along travel: v = 1, v_cmd = 2 -> a_cmd = 2: throttle
  EXPECT_FALSE(o.send_gear);
  EXPECT_DOUBLE_EQ(o.brake.pcmd, 0.0);
  EXPECT_GT(o.throttle.pcmd, 0.0);
  EXPECT_NEAR(o.diag.reference.accel_mps2, -2.0, 1e-12);  // reported in the vehicle's frame
}

TEST(TwistController, ResetForgetsEverything) {
  Rig r;
  r.speed(5.0);
  r.command(6.0);
  const double first = r.step().throttle.pcmd;
  r.step();
  r.ctl.reset();
  EXPECT_DOUBLE_EQ(r.step().throttle.pcmd, first);
  EXPECT_STREQ(r.ctl.name(), "baseline");
}

TEST(TwistController, NonPositiveParameterIsRejectedAtConstruction) {
  params::VehicleParams v;
  v.mass_kg = 0.0;
  EXPECT_THROW(TwistController{v}, params::ParamError);
  TwistParams p;
  p.period_s = -1.0;
  EXPECT_THROW((TwistController{params::VehicleParams{}, p}), params::ParamError);
}

}  // namespace
}  // namespace ulc::baseline
