// The controller's rules through its public step(): supervisor, frames, report, timing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/core/fixtures.hpp"

namespace ulc::core {
namespace {

using test::healthy;
using test::Stepper;

class ControllerTest : public ::testing::Test {
 protected:
  Controller ulc{test::pacifica(), test::shipped()};
  Stepper s{ulc};
};

// ---------------------------------------------------------------------------------------------
// Engagement and the command timeout.

TEST_F(ControllerTest, HealthyInputsEngageBothAxes) {
  Inputs in = healthy(10.0, 10.0);
  const Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  EXPECT_TRUE(o.diag.supervisor.pedals.active);
  EXPECT_TRUE(o.send_steering && o.steering.en);
  EXPECT_TRUE(o.send_brake && o.brake.en);
  EXPECT_TRUE(o.send_throttle && o.throttle.en);
  EXPECT_EQ(o.steering.cmd_type, dbw::SteerCmdType::kAngle);
  EXPECT_EQ(o.brake.cmd_type, dbw::BrakeCmdType::kTorque);
  EXPECT_EQ(o.throttle.cmd_type, dbw::ThrottleCmdType::kPercent);
  EXPECT_TRUE(o.report.steer);
  EXPECT_TRUE(o.report.pedals);
  EXPECT_FALSE(o.report.tmout);
}

TEST_F(ControllerTest, NothingIsSentBeforeTheFirstCommand) {
  Inputs in = healthy(0.0);
  in.command.age_s = kNeverReceived;
  const Outputs o = s.step(in);
  EXPECT_FALSE(o.send_steering || o.send_brake || o.send_throttle || o.send_gear);
  EXPECT_TRUE(o.report.tmout);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kCommandTimeout);
}

TEST_F(ControllerTest, CommandTimeoutReleasesBothAxesWithinOneCycle) {
  Inputs in = healthy(10.0, 10.0);
  s.steps(in, 10);
  in.command.age_s = 0.101;
  const Outputs o = s.step(in);
  EXPECT_TRUE(o.report.tmout);
  EXPECT_FALSE(o.report.steer);
  EXPECT_FALSE(o.report.pedals);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kCommandTimeout);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kCommandTimeout);
  // The streams go on, disabled: an intended release with a live COUNT.
  EXPECT_TRUE(o.send_steering && !o.steering.en);
  EXPECT_TRUE(o.send_brake && !o.brake.en);
  EXPECT_TRUE(o.send_throttle && !o.throttle.en);
  EXPECT_EQ(o.diag.counters.command_timeouts, 1u);
}

TEST_F(ControllerTest, CommandAtExactlyTheTimeoutIsStillFresh) {
  Inputs in = healthy(10.0, 10.0);
  in.command.age_s = 0.1;
  EXPECT_FALSE(s.step(in).report.tmout);
}

TEST_F(ControllerTest, NotRequestedAxesStayOff) {
  Inputs in = healthy(5.0, 5.0);
  in.command.msg.steer = false;
  const Outputs o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kNotRequested);
  EXPECT_FALSE(o.send_steering);
  EXPECT_TRUE(o.diag.supervisor.pedals.active);
}

TEST_F(ControllerTest, ConfigTimeoutRestoresTheDefaults) {
  Inputs in = healthy(10.0, 10.0);
  in.config.msg = {2.5, 5.0, 8.0, 3.0};
  Outputs o = s.step(in);
  EXPECT_DOUBLE_EQ(o.diag.intake.config.lat_accel_mps2, 8.0);
  in.config.age_s = 1.01;
  o = s.step(in);
  EXPECT_FALSE(o.diag.supervisor.config_fresh);
  EXPECT_DOUBLE_EQ(o.diag.intake.config.lin_decel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(o.diag.intake.config.lat_accel_mps2, 4.0);
  EXPECT_DOUBLE_EQ(o.diag.intake.config.ang_accel_radps2, 1.0);
  EXPECT_EQ(o.diag.counters.config_timeouts, 1u);
}

TEST_F(ControllerTest, LinVelIsSaturatedAndCounted) {
  Inputs in = healthy(10.0, 60.0);
  const Outputs o = s.step(in);
  EXPECT_DOUBLE_EQ(o.diag.intake.lin_vel_mps, 45.0);
  EXPECT_TRUE(o.diag.limits[Limit::kLinVelSaturated]);
  EXPECT_EQ(o.diag.counters.limits[static_cast<std::size_t>(Limit::kLinVelSaturated)], 1u);
}

// ---------------------------------------------------------------------------------------------
// Stale reports and faults.

TEST_F(ControllerTest, EachStaleReportDisablesTheAxisThatNeedsIt) {
  auto check = [&](auto member, AxisReason steer, AxisReason pedals, double age) {
    Controller c(test::pacifica(), test::shipped());
    Stepper st(c);
    Inputs in = healthy(5.0, 5.0);
    (in.*member).age_s = age;
    const Outputs o = st.step(in);
    EXPECT_EQ(o.diag.supervisor.steering.reason, steer) << to_string(o.diag.supervisor.steering.reason);
    EXPECT_EQ(o.diag.supervisor.pedals.reason, pedals) << to_string(o.diag.supervisor.pedals.reason);
  };
  check(&Inputs::steering, AxisReason::kStaleSteeringReport, AxisReason::kActive, 0.11);
  check(&Inputs::wheel_speed, AxisReason::kActive, AxisReason::kStaleWheelSpeed, 0.051);
  check(&Inputs::brake_info, AxisReason::kActive, AxisReason::kStaleBrakeInfo, 0.11);
  check(&Inputs::throttle_info, AxisReason::kActive, AxisReason::kStaleThrottleInfo, 0.051);
  check(&Inputs::brake, AxisReason::kActive, AxisReason::kStaleBrakeReport, 0.11);
  check(&Inputs::throttle, AxisReason::kActive, AxisReason::kStaleThrottleReport, 0.11);
  check(&Inputs::wheel_speed, AxisReason::kActive, AxisReason::kStaleWheelSpeed, std::nan(""));
}

TEST_F(ControllerTest, SteeringRunsOnTheSteeringReportSpeedWithoutWheelSpeeds) {
  Inputs in = healthy(20.0, 20.0);
  in.wheel_speed.age_s = kNeverReceived;
  in.command.msg.yaw_cmd = 0.1;
  const Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  EXPECT_NEAR(o.diag.measurements.speed.speed_mps, 20.0, 1e-9);
  EXPECT_NEAR(o.diag.steering.curvature_requested_1pm, 0.1 / 20.0, 1e-12);
}

TEST_F(ControllerTest, StaleGearReportDisablesShiftingAndDriving) {
  Inputs in = healthy(0.0, 3.0);
  in.command.msg.shift = true;
  in.gear.age_s = 0.2;
  const Outputs o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.shift.reason, AxisReason::kStaleGearReport);
  EXPECT_EQ(o.diag.gear.target_mps, 0.0);  // gear unknown: stop and hold
  EXPECT_TRUE(o.diag.limits[Limit::kTargetGatedByGear]);
}

TEST_F(ControllerTest, ModuleFaultsDisableTheirAxis) {
  {
    Inputs in = healthy(5.0, 5.0);
    in.steering.msg.fltcal = true;
    const Outputs o = s.step(in);
    EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kSteeringFault);
    EXPECT_TRUE(o.diag.supervisor.pedals.active);
  }
  for (int which = 0; which < 2; ++which) {
    Controller c(test::pacifica(), test::shipped());
    Stepper st(c);
    Inputs in = healthy(5.0, 5.0);
    (which == 0 ? in.brake.msg.flt1 : in.throttle.msg.fltwdc) = true;
    const Outputs o = st.step(in);
    EXPECT_EQ(o.diag.supervisor.pedals.reason, which == 0 ? AxisReason::kBrakeFault : AxisReason::kThrottleFault);
    EXPECT_TRUE(o.diag.supervisor.steering.active);
    EXPECT_EQ(o.diag.counters.module_faults, 1u);
  }
}

TEST_F(ControllerTest, WatchdogFaultFromThePedalsLeavesSteeringActive) {
  Inputs in = healthy(5.0, 5.0);
  in.steering.msg.fltwdc = in.brake.msg.fltwdc = in.throttle.msg.fltwdc = true;
  in.brake.msg.wdcsrc = in.throttle.msg.wdcsrc = 4;  // BRAKE_COUNTER
  Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kBrakeFault);
  in.brake.msg.wdcsrc = in.throttle.msg.wdcsrc = 12;  // STEERING_COUNTER
  o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kSteeringFault);
}

TEST_F(ControllerTest, ModuleTimeoutWhileSendingLatchesUntilTheRequestIsCleared) {
  Inputs in = healthy(5.0, 5.0);
  in.steering.msg.tmout = true;  // expected at first: nothing was sent before
  Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  o = s.steps(in, 10);  // 0.2 s of sending and the module still says TMOUT
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kSteeringModuleTimeout);
  in.steering.msg.tmout = false;
  EXPECT_EQ(s.step(in).diag.supervisor.steering.reason, AxisReason::kSteeringModuleTimeout);
  in.command.msg.steer = false;
  s.step(in);
  in.command.msg.steer = true;
  EXPECT_TRUE(s.step(in).diag.supervisor.steering.active);
}

TEST_F(ControllerTest, NonFiniteCommandReleasesAndIsCounted) {
  Inputs in = healthy(5.0, 5.0);
  in.command.msg.yaw_cmd = std::nan("");
  const Outputs o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kInvalidCommand);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kInvalidCommand);
  EXPECT_EQ(o.diag.counters.invalid_inputs, 1u);
}

// ---------------------------------------------------------------------------------------------
// Override and CLEAR.

TEST_F(ControllerTest, AnyModulesOverrideLatchesAndReleasesEveryAxis) {
  for (int which = 0; which < 4; ++which) {
    Controller c(test::pacifica(), test::shipped());
    Stepper st(c);
    Inputs in = healthy(5.0, 5.0);
    st.steps(in, 3);
    switch (which) {
      case 0: in.steering.msg.override = true; break;
      case 1: in.brake.msg.override = true; break;
      case 2: in.throttle.msg.override = true; break;
      default: in.gear.msg.override = true; break;
    }
    Outputs o = st.step(in);
    EXPECT_TRUE(o.report.override) << which;
    EXPECT_FALSE(o.steering.en || o.brake.en || o.throttle.en) << which;
    EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kOverride);
    EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kOverride);
    // The module lets go of its flag: the ULC's latch holds.
    (which == 0 ? in.steering.msg.override
                : which == 1 ? in.brake.msg.override
                             : which == 2 ? in.throttle.msg.override : in.gear.msg.override) = false;
    o = st.step(in);
    EXPECT_TRUE(o.report.override);
    EXPECT_EQ(o.diag.counters.overrides_latched, 1u);
  }
}

TEST_F(ControllerTest, ClearInANewFreshCommandClearsAndIsForwarded) {
  Inputs in = healthy(5.0, 5.0);
  s.steps(in, 3);
  in.brake.msg.override = true;
  s.step(in);
  in.command.msg.clear = true;  // the module still reports OVERRIDE: the grace ignores it
  const Outputs o = s.step(in);
  EXPECT_FALSE(o.report.override);
  EXPECT_TRUE(o.diag.supervisor.clear_forward);
  EXPECT_TRUE(o.send_steering && o.steering.clear);
  EXPECT_TRUE(o.send_brake && o.brake.clear);
  EXPECT_TRUE(o.send_throttle && o.throttle.clear);
  EXPECT_TRUE(o.send_gear && o.gear.clear);
  EXPECT_EQ(o.gear.gcmd, dbw::Gear::kNone);
  EXPECT_TRUE(o.steering.en && o.brake.en);
  EXPECT_EQ(o.diag.counters.overrides_cleared, 1u);
  // After the grace, a module that still says OVERRIDE latches again.
  in.command.msg.clear = false;
  const Outputs later = s.steps(in, 11);
  EXPECT_TRUE(later.report.override);
}

TEST_F(ControllerTest, ClearInARepeatedFrameDoesNothing) {
  Inputs in = healthy(5.0, 5.0);
  in.brake.msg.override = true;
  Outputs o = s.step(in);
  ASSERT_TRUE(o.report.override);
  in.brake.msg.override = false;
  in.command.msg.clear = true;
  // Same COUNT as the last step: not a new frame.
  o = ulc.step(in, s.now_ns() + test::kPeriodNs);
  EXPECT_TRUE(o.report.override);
  EXPECT_FALSE(o.diag.supervisor.clear_forward);
}

TEST_F(ControllerTest, ClearInATimedOutCommandDoesNothing) {
  Inputs in = healthy(5.0, 5.0);
  in.brake.msg.override = true;
  s.step(in);
  in.brake.msg.override = false;
  in.command.msg.clear = true;
  in.command.age_s = 0.2;
  EXPECT_TRUE(s.step(in).report.override);
}

// ---------------------------------------------------------------------------------------------
// Preemption.

TEST(ControllerWatchdogCounter, WithTheCounterOffCountIsHeldOnEveryId) {
  params::ControllerParams p = test::shipped();
  p.supervisor.watchdog_counter = false;
  Controller held{test::pacifica(), p};
  Stepper st{held};
  Inputs in = healthy(10.0, 10.0);
  for (int k = 0; k < 5; ++k) {
    const Outputs o = st.step(in);
    ASSERT_TRUE(o.send_steering && o.send_brake && o.send_throttle);
    EXPECT_EQ(o.steering.count, 0u);
    EXPECT_EQ(o.brake.count, 0u);
    EXPECT_EQ(o.throttle.count, 0u);
  }
}

TEST(ControllerWatchdogCounter, WithTheCounterOffASenderThatCountedArmsTheIdAndTheUlcCountsOn) {
  params::ControllerParams p = test::shipped();
  p.supervisor.watchdog_counter = false;
  Controller held{test::pacifica(), p};
  Stepper st{held};
  Inputs in = healthy(10.0, 10.0);
  st.steps(in, 3);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.age_s = 0.003;
  for (std::uint8_t c = 7; c < 10; ++c) {  // it increments COUNT: the module's counter is armed
    in.foreign.steering.msg.count = c;
    ++in.foreign.steering.count;
    EXPECT_FALSE(st.step(in).send_steering);
  }
  in.foreign.steering.age_s = 0.2;  // gone; the preemption ends 100 ms after its last frame
  Outputs o = st.step(in);
  for (int k = 0; k < 10 && !o.send_steering; ++k) o = st.step(in);
  ASSERT_TRUE(o.send_steering);
  EXPECT_EQ(o.steering.count, 10u);
  EXPECT_EQ(st.step(in).steering.count, 11u);
}

TEST_F(ControllerTest, AForeignUlcReportRefusesEveryAxisUntilItHasBeenGoneForOneSecond) {
  Inputs in = healthy(10.0, 10.0);
  in.command.msg.shift = true;
  s.steps(in, 5);
  ASSERT_TRUE(s.step(in).diag.supervisor.steering.active);
  in.foreign.ulc_report.age_s = 0.005;  // another ULC's 0x078
  in.foreign.ulc_report.count = 1;
  Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.foreign_ulc_present);
  for (const AxisStatus& a : {o.diag.supervisor.steering, o.diag.supervisor.pedals, o.diag.supervisor.shift}) {
    EXPECT_FALSE(a.active);
    EXPECT_EQ(a.reason, AxisReason::kForeignUlc);
  }
  EXPECT_STREQ(to_string(AxisReason::kForeignUlc), "foreign ULC on the bus");
  EXPECT_FALSE(o.report.steer);
  EXPECT_FALSE(o.report.pedals);
  EXPECT_TRUE(o.send_steering && !o.steering.en);  // an intended release, EN = 0
  // It falls silent: still refused until its last frame is foreign_ulc_s (1 s) old.
  in.foreign.ulc_report.age_s = 0.99;
  o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kForeignUlc);
  in.foreign.ulc_report.age_s = 1.01;
  o = s.step(in);
  EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  EXPECT_TRUE(o.diag.supervisor.pedals.active);
}

TEST_F(ControllerTest, AModuleEnabledByNothingOnTheBusIsAnotherUlcAndRefusesEveryAxis) {
  // A firmware ULC drives its own module internally: 0x065 reports EN=1 although neither this
  // ULC nor any sender on the bus sent EN=1 on 0x064.
  Inputs in = healthy(10.0, 10.0);
  in.command.msg.steer = false;  // the stack asks for pedals only: the ULC never enables 0x064
  ASSERT_TRUE(s.steps(in, 3).diag.supervisor.pedals.active);
  in.steering.msg.en = true;
  Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.foreign_ulc_present);
  EXPECT_EQ(o.diag.supervisor.foreign_ulc_id, dbw::id::kSteeringReport);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kForeignUlc);
  EXPECT_TRUE(o.send_brake && !o.brake.en);  // released with EN = 0
  EXPECT_FALSE(o.report.pedals);
  // The module lets go: still refused until that report is foreign_ulc_s (1 s) old.
  in.steering.msg.en = false;
  o = s.steps(in, 49);
  EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kForeignUlc);
  o = s.step(in);
  EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present);
  EXPECT_EQ(o.diag.supervisor.foreign_ulc_id, 0u);
  EXPECT_TRUE(o.diag.supervisor.pedals.active);
}

TEST_F(ControllerTest, AModuleStillEnabledShortlyAfterTheUlcsLastEnabledFrameIsNoOtherUlc) {
  // The module's report lags the command, and a lost EN=0 frame leaves the module enabled until
  // its 100 ms timeout: module_enable_s (0.15 s) after the ULC's last EN=1 frame is explained.
  Inputs in = healthy(10.0, 10.0);
  in.steering.age_s = 0.0;  // each report received in the step that reads it
  s.steps(in, 3);
  in.steering.msg.en = true;
  in.brake.msg.enabled = true;
  in.throttle.msg.enabled = true;
  ASSERT_FALSE(s.step(in).diag.supervisor.foreign_ulc_present);  // enabled by this ULC
  in.command.msg.steer = false;  // the ULC releases steering: EN = 0 from now on
  for (int k = 0; k < 7; ++k) {  // up to 140 ms: within the window
    const Outputs o = s.step(in);
    EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present) << "step " << k;
    EXPECT_TRUE(o.diag.supervisor.pedals.active);
  }
  s.step(in);  // 160 ms after the last EN=1 on 0x064: > module_enable_s
  const Outputs late = s.step(in);
  EXPECT_TRUE(late.diag.supervisor.foreign_ulc_present);
  EXPECT_EQ(late.diag.supervisor.foreign_ulc_id, dbw::id::kSteeringReport);
  EXPECT_EQ(late.diag.supervisor.pedals.reason, AxisReason::kForeignUlc);
}

TEST_F(ControllerTest, AnUnexplainedEnableOnEitherPedalReportIsAnotherUlc) {
  for (const bool brake : {true, false}) {
    SCOPED_TRACE(brake ? "0x061" : "0x063");
    Controller c(test::pacifica(), test::shipped());
    Stepper st(c);
    Inputs in = healthy(10.0, 10.0);
    in.command.msg.pedals = false;  // steering only: the ULC never enables the pedals
    ASSERT_TRUE(st.steps(in, 3).diag.supervisor.steering.active);
    (brake ? in.brake.msg.enabled : in.throttle.msg.enabled) = true;
    const Outputs o = st.step(in);
    EXPECT_EQ(o.diag.supervisor.foreign_ulc_id, brake ? dbw::id::kBrakeReport : dbw::id::kThrottleReport);
    EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kForeignUlc);
  }
}

TEST_F(ControllerTest, AModuleEnabledByAForeignSenderOnItsIdIsPreemptionNotAnotherUlc) {
  Inputs in = healthy(10.0, 10.0);
  s.steps(in, 3);
  in.foreign.steering.msg.en = true;  // another sender enables 0x064; the module follows it
  in.foreign.steering.age_s = 0.005;
  in.steering.msg.en = true;
  Outputs o = s.step(in);
  EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kPreempted);
  EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present);
  // It stops without EN=0: the module stays enabled up to its 100 ms timeout, then reports.
  for (int k = 0; k < 6; ++k) {
    in.foreign.steering.age_s += 0.02;
    o = s.step(in);
    EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present) << "step " << k;
  }
}

TEST_F(ControllerTest, AClockJumpIsNotTakenForAModuleEnabledWithoutTheUlc) {
  Controller c(test::pacifica(), test::shipped());
  Inputs in = healthy(10.0, 10.0);
  std::int64_t now = 1'000'000'000;
  for (int k = 0; k < 5; ++k, now += 20'000'000) {
    in.command.count = static_cast<std::uint32_t>(k + 1);
    c.step(in, now);
    // The modules follow the ULC's EN=1 frames.
    in.steering.msg.en = true;
    in.brake.msg.enabled = true;
    in.throttle.msg.enabled = true;
  }
  for (const std::int64_t jump : {std::int64_t{1'000'000'000}, std::int64_t{-1'000'000'000}}) {
    now += jump;
    in.command.count += 1;
    const Outputs o = c.step(in, now);
    EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present) << "jump " << jump;
    now += 20'000'000;
  }
}

TEST_F(ControllerTest, ClockJumpsAcrossTheWholeInt64RangeAreJumpsNotOverflows) {
  // A library caller may pass any timestamp: from the lowest to the highest and back, the
  // time since the last step does not fit in int64; it saturates and counts as a jump.
  Controller c(test::pacifica(), test::shipped());
  Inputs in = healthy(10.0, 10.0);
  const std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  const std::int64_t hi = std::numeric_limits<std::int64_t>::max();
  std::uint32_t n = 1;
  for (const std::int64_t now : {lo, hi, lo, hi}) {
    in.command.count = ++n;
    const Outputs o = c.step(in, now);
    EXPECT_FALSE(o.diag.supervisor.foreign_ulc_present) << now;
    in.steering.msg.en = true;  // the modules follow the ULC's EN=1 frames
    in.brake.msg.enabled = true;
    in.throttle.msg.enabled = true;
  }
}

TEST_F(ControllerTest, ForeignSteeringPreemptsWithinOneCycleAndRecoversAfterSilence) {
  Inputs in = healthy(10.0, 10.0);
  s.steps(in, 5);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.age_s = 0.003;
  Outputs o = s.step(in);
  EXPECT_TRUE(o.report.pre_st);
  EXPECT_FALSE(o.report.pre_pd);
  EXPECT_FALSE(o.send_steering);
  EXPECT_FALSE(o.report.steer);
  EXPECT_TRUE(o.diag.supervisor.pedals.active);
  EXPECT_EQ(o.diag.counters.steering_preemptions, 1u);
  // The other sender stops; its last frame ages. Preempted until 100 ms after it.
  for (int k = 1; k <= 4; ++k) {
    in.foreign.steering.age_s = 0.003 + 0.02 * k;  // up to 0.083 s
    o = s.step(in);
    EXPECT_TRUE(o.report.pre_st) << k;
    EXPECT_FALSE(o.send_steering) << k;
  }
  in.foreign.steering.age_s = 0.103;
  o = s.step(in);
  EXPECT_FALSE(o.report.pre_st);
  EXPECT_TRUE(o.send_steering && o.steering.en);
}

TEST_F(ControllerTest, ForeignSenderThatDisablesEndsThePreemptionAtOnce) {
  Inputs in = healthy(10.0, 10.0);
  s.step(in);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.age_s = 0.0;
  EXPECT_TRUE(s.step(in).report.pre_st);
  in.foreign.steering.msg.en = false;  // it lets go but keeps sending, every 20 ms
  for (int i = 0; i < 10; ++i) {
    const Outputs o = s.step(in);
    EXPECT_FALSE(o.report.pre_st) << i;
    EXPECT_FALSE(o.send_steering) << "silent while another sender is on 0x064";
    EXPECT_EQ(o.diag.supervisor.steering.reason, AxisReason::kForeignSender);
  }
}

TEST_F(ControllerTest, AfterTheOtherSendersDisablingFrameTheIdIsFreeOnceSilentForTheReleaseTime) {
  // foreign_release_s = 0.05: an EN=0 frame 0.04 s old may still be followed by another (the
  // sender's period is 20 ms); at 0.06 s it has gone quiet and the ULC takes the id back, 40 ms
  // before the module's 100 ms command timeout would latch FLTWDC (spec 7.1).
  Inputs in = healthy(10.0, 10.0);
  s.step(in);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.age_s = 0.0;
  s.step(in);
  in.foreign.steering.msg.en = false;
  in.foreign.steering.age_s = 0.04;
  EXPECT_FALSE(s.step(in).send_steering);
  in.foreign.steering.age_s = 0.06;
  const Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.supervisor.steering.active);
  EXPECT_TRUE(o.send_steering && o.steering.en);
}

TEST_F(ControllerTest, AnEnabledForeignFrameStillPreemptsForTheFullCommandTimeout) {
  // A sender that vanished while enabled did not say it let go: 0.1 s, as before.
  Inputs in = healthy(10.0, 10.0);
  s.step(in);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.age_s = 0.06;
  EXPECT_TRUE(s.step(in).report.pre_st);
  in.foreign.steering.age_s = 0.099;
  EXPECT_TRUE(s.step(in).report.pre_st);
}

TEST_F(ControllerTest, AForeignPedalSenderSilencesOnlyItsOwnIdTheOtherPedalSendsEnZero) {
  // Spec 7.1: once the pedals have been active, a stream that stops is a command timeout for
  // its module (and an unintended disable with the counter armed). A foreign 0x060 (0x062)
  // releases the pedals axis, but the other pedal's stream goes on with EN=0, COUNT +1.
  for (const bool brake : {true, false}) {
    SCOPED_TRACE(brake ? "foreign 0x060" : "foreign 0x062");
    Controller c(test::pacifica(), test::shipped());
    Stepper st(c);
    Inputs in = healthy(10.0, 10.0);
    const Outputs before = st.step(in);
    ASSERT_TRUE(before.brake.en && before.throttle.en);
    (brake ? in.foreign.brake.msg.en : in.foreign.throttle.msg.en) = true;
    (brake ? in.foreign.brake.age_s : in.foreign.throttle.age_s) = 0.01;
    for (int k = 1; k <= 4; ++k) {
      const Outputs o = st.step(in);
      EXPECT_TRUE(o.report.pre_pd);
      EXPECT_EQ(o.diag.supervisor.pedals.reason, AxisReason::kPreempted);
      EXPECT_EQ(o.diag.supervisor.brake_preempted, brake);
      EXPECT_EQ(o.diag.supervisor.throttle_preempted, !brake);
      EXPECT_FALSE(o.report.pedals);
      EXPECT_TRUE(o.report.steer);
      EXPECT_TRUE(o.send_steering && o.steering.en);
      // The preempted id is silent; the other keeps its stream, disabled, counting on.
      EXPECT_EQ(o.send_brake, !brake);
      EXPECT_EQ(o.send_throttle, brake);
      if (brake) {
        EXPECT_FALSE(o.throttle.en);
        EXPECT_EQ(o.throttle.pcmd, 0.0);
        EXPECT_EQ(o.throttle.count, static_cast<std::uint8_t>(before.throttle.count + k));
      } else {
        EXPECT_FALSE(o.brake.en);
        EXPECT_EQ(o.brake.pcmd, 0.0);
        EXPECT_EQ(o.brake.count, static_cast<std::uint8_t>(before.brake.count + k));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Watchdog COUNT.

TEST_F(ControllerTest, CountIncrementsByOnePerFramePerMessageAndWraps) {
  Inputs in = healthy(5.0, 5.0);
  Outputs o = s.step(in);
  EXPECT_EQ(o.steering.count, 0);
  EXPECT_EQ(o.brake.count, 0);
  EXPECT_EQ(o.throttle.count, 0);
  for (int i = 1; i < 300; ++i) {
    o = s.step(in);
    EXPECT_EQ(o.steering.count, static_cast<std::uint8_t>(i));
    EXPECT_EQ(o.throttle.count, static_cast<std::uint8_t>(i));
  }
  EXPECT_EQ(o.diag.counters.steering_frames, 300u);
}

TEST_F(ControllerTest, CountContinuesTheOtherSendersCountAfterAPreemption) {
  // The module checks one COUNT sequence per id (spec 7.1): after another sender's frames the
  // ULC's first frame must continue theirs, or the module latches FLTWDC.
  Inputs in = healthy(5.0, 5.0);
  s.steps(in, 3);
  in.foreign.steering.msg.en = true;
  in.foreign.steering.msg.count = 200;
  in.foreign.steering.age_s = 0.0;
  EXPECT_FALSE(s.step(in).send_steering);
  in.foreign.steering.msg.en = false;  // its last frame, COUNT 201
  in.foreign.steering.msg.count = 201;
  Outputs back;
  for (int i = 0; i < 10 && !back.send_steering; ++i) {
    back = s.step(in);
    in.foreign.steering.age_s += 0.02;
  }
  ASSERT_TRUE(back.send_steering);
  EXPECT_EQ(back.steering.count, 202);
  EXPECT_EQ(s.step(in).steering.count, 203);
}

TEST_F(ControllerTest, CountIgnoresAStaleForeignFrame) {
  Inputs in = healthy(5.0, 5.0);
  const Outputs first = s.step(in);
  in.foreign.steering.msg.count = 99;
  in.foreign.steering.age_s = 0.5;  // long gone: not another sender on the bus now
  EXPECT_EQ(s.step(in).steering.count, static_cast<std::uint8_t>(first.steering.count + 1));
}

// ---------------------------------------------------------------------------------------------
// Gear.

TEST_F(ControllerTest, ReverseRequestStopsHoldsThenShifts) {
  Inputs in = healthy(0.0, -2.0);
  in.command.msg.shift = true;
  Outputs o = s.step(in);
  EXPECT_EQ(o.diag.speed.state, LonState::kHolding);
  EXPECT_EQ(o.diag.gear.pending, dbw::Gear::kReverse);
  EXPECT_EQ(o.diag.gear.target_mps, 0.0);
  EXPECT_FALSE(o.send_gear) << "waits for the brake to settle";
  o = s.steps(in, 11);
  EXPECT_TRUE(o.send_gear);
  EXPECT_EQ(o.gear.gcmd, dbw::Gear::kReverse);
  in.gear.msg.state = dbw::Gear::kReverse;
  o = s.step(in);
  EXPECT_FALSE(o.send_gear);
  EXPECT_EQ(o.diag.gear.target_mps, -2.0);
  EXPECT_EQ(o.diag.counters.shifts_completed, 1u);
}

TEST_F(ControllerTest, ParkNeedsTheParkBitToShift) {
  Inputs in = healthy(0.0, 2.0);
  in.command.msg.shift = true;
  in.gear.msg.state = dbw::Gear::kPark;
  // 40 steps: long enough for the hold to settle and be held for brake_settle_s.
  Outputs o = s.steps(in, 40);
  EXPECT_FALSE(o.send_gear);
  in.command.msg.park = true;
  o = s.step(in);
  EXPECT_TRUE(o.send_gear);
  EXPECT_EQ(o.gear.gcmd, dbw::Gear::kDrive);
}

// ---------------------------------------------------------------------------------------------
// Time.

TEST_F(ControllerTest, DtComesFromConsecutiveTimestamps) {
  Inputs in = healthy(5.0, 5.0);
  Outputs o = ulc.step(in, 1'000'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kFirst);
  EXPECT_DOUBLE_EQ(o.diag.time.dt_s, 0.02);
  o = ulc.step(in, 1'025'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kNominal);
  EXPECT_NEAR(o.diag.time.dt_s, 0.025, 1e-12);
  o = ulc.step(in, 1'025'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kRepeated);
  EXPECT_EQ(o.diag.time.dt_s, 0.0);
  o = ulc.step(in, 1'000'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kBackwards);
  EXPECT_EQ(o.diag.time.dt_s, 0.0);
  o = ulc.step(in, 3'000'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kGap);
  EXPECT_DOUBLE_EQ(o.diag.time.dt_s, 0.02);
  EXPECT_EQ(o.diag.reference.mode, TrackingMode::kLoose);
  EXPECT_EQ(o.diag.reference.loose_reason, LooseReason::kEngaging);
  EXPECT_EQ(o.diag.counters.time_anomalies, 3u);
}

TEST_F(ControllerTest, RepeatedTimestampMovesNoReference) {
  Inputs in = healthy(5.0, 20.0);
  ulc.step(in, 1'000'000'000);
  const Outputs a = ulc.step(in, 1'020'000'000);
  const Outputs b = ulc.step(in, 1'020'000'000);
  EXPECT_EQ(a.diag.reference.speed_mps, b.diag.reference.speed_mps);
  EXPECT_EQ(a.diag.steering.swa_deg, b.diag.steering.swa_deg);
}

TEST_F(ControllerTest, ResetForgetsEverything) {
  Inputs in = healthy(5.0, 5.0);
  s.steps(in, 50);
  ulc.reset();
  const Outputs o = ulc.step(in, 5'000'000'000);
  EXPECT_EQ(o.diag.time.step, TimeStep::kFirst);
  EXPECT_EQ(o.steering.count, 0);
  EXPECT_EQ(o.diag.counters.steps, 1u);
}

// ---------------------------------------------------------------------------------------------
// Report and tracking.

TEST_F(ControllerTest, ReportCarriesTheState) {
  Inputs in = healthy(20.0, 20.0);
  in.command.msg.curv = true;
  in.command.msg.yaw_cmd = 0.001;
  in.config.msg = {0.0, 0.0, 2.0, 1.0};
  const Outputs o = s.steps(in, 30);
  const dbw::UlcReport& r = o.report;
  EXPECT_NEAR(r.speed_ref_mps, 20.0, 1e-9);
  EXPECT_NEAR(r.speed_meas_mps, 20.0, 1e-9);
  EXPECT_TRUE(r.curv);
  EXPECT_TRUE(r.mode);
  // The bounds in force, 20.832 deg and 208.33 deg/s (test_parts.cpp), rounded up to 0x078's
  // steps: MAX_ANG 5 deg/LSB -> 25 deg (raw 5), MAX_RATE 8 deg/s/LSB -> 216 deg/s (raw 27).
  EXPECT_NEAR(o.diag.steering.max_ang_deg, 20.832, 1e-3);
  EXPECT_EQ(r.max_ang_deg, 25.0);
  EXPECT_NEAR(o.steering.svel_degps, 208.33, 0.01);  // SVEL sent: the bound itself
  EXPECT_EQ(r.max_rate_degps, 216.0);
  EXPECT_FALSE(r.override || r.tmout || r.pre_st || r.pre_pd);
  EXPECT_EQ(r.accel_ref_mps2, 0.0);
}

TEST_F(ControllerTest, LooseModeReanchorsTheReferenceToTheCar) {
  Inputs in = healthy(10.0, 10.0);
  s.steps(in, 40);
  ASSERT_EQ(s.step(in).diag.reference.mode, TrackingMode::kTight);
  // The car is suddenly 3 m/s slower than the reference (a hill, a tow): loose, re-anchored.
  in = healthy(7.0, 10.0);
  const Outputs o = s.step(in);
  EXPECT_EQ(o.diag.reference.mode, TrackingMode::kLoose);
  EXPECT_EQ(o.diag.reference.loose_reason, LooseReason::kSpeedError);
  EXPECT_NEAR(o.report.speed_ref_mps, 7.0, 0.05);
}

// ---------------------------------------------------------------------------------------------
// Construction.

std::string construction_error(const params::VehicleParams& v, const params::ControllerParams& p) {
  try {
    Controller c(v, p);
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerConstruction, ShippedParametersAreAccepted) {
  EXPECT_EQ(construction_error(test::pacifica(), test::shipped()), "");
  EXPECT_STREQ(Controller(test::pacifica(), test::shipped()).name(), "ulc");
}

TEST(ControllerConstruction, HoldTorqueTooWeakForATenPercentGradeIsRejected) {
  params::ControllerParams p = test::shipped();
  p.standstill.hold_brake_torque_nm = 900.0;
  const std::string e = construction_error(test::pacifica(), p);
  EXPECT_NE(e.find("controller.standstill.hold_brake_torque_nm = 900 is below 9"), std::string::npos) << e;
  EXPECT_NE(e.find("on a 10 % grade"), std::string::npos) << e;
}

TEST(ControllerConstruction, NonPositiveDivisorIsRejectedByName) {
  params::VehicleParams v = test::pacifica();
  v.wheel_radius_m = 0.0;
  EXPECT_EQ(construction_error(v, test::shipped()),
            "vehicle.wheel_radius_m = 0 must be a finite number > 0");
  params::ControllerParams p = test::shipped();
  p.defaults.lin_accel.accel_mps2[1] = 4.0;
  EXPECT_EQ(construction_error(test::pacifica(), p),
            "controller.defaults.lin_accel_table[1] accel = 4 is outside [0.3, 3] m/s^2");
}

}  // namespace
}  // namespace ulc::core
