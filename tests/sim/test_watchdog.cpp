// Watchdog counter faults and their actions (spec section 7), through CAN frames.

#include <gtest/gtest.h>

#include "harness.hpp"

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary
namespace id = dbw::id;

/// A car out of park (in Drive at rest) with a steering stream that uses the counter.
Bench counting_steering_in_drive(const params::SimParams& p = quiet_sim_params()) {
  Bench b(p);
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kDrive});
  b.steering = {angle_cmd(0.0), true, 1};
  return b;
}

TEST(Watchdog, CountThatStopsIncrementingRaisesFltwdc) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  ASSERT_FALSE(b.car.truth().watchdog_fault);
  b.steering.count_step = 0;  // stuck
  b.run_until(600 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kSteeringCounter);
  EXPECT_TRUE(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).fltwdc);
  const auto brake = b.rec.last<dbw::BrakeReport>(id::kBrakeReport);
  EXPECT_TRUE(brake.fltwdc);
  EXPECT_EQ(brake.wdcsrc, 12);  // STEERING_COUNTER
  EXPECT_TRUE(b.rec.last<dbw::ThrottleReport>(id::kThrottleReport).fltwdc);
  EXPECT_TRUE(b.car.truth().airbag_lights_flashing);
}

TEST(Watchdog, CountJumpOf4Faults) {
  Bench b = counting_steering_in_drive();
  // Three frames lost (at 520, 540, 560 ms): the frame at 580 ms jumps the count by 4.
  b.car.faults().drop(id::kSteeringCmd, Link::kToCar, {510 * kMs, 570 * kMs});
  b.run_until(600 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kSteeringCounter);
}

TEST(Watchdog, CountJumpOf3DoesNotFault) {
  Bench b = counting_steering_in_drive();
  // Two frames lost (at 520, 540 ms): a jump of 3 is tolerated.
  b.car.faults().drop(id::kSteeringCmd, Link::kToCar, {510 * kMs, 550 * kMs});
  b.run_until(1000 * kMs);
  EXPECT_EQ(b.car.faults().counters().dropped, 2u);
  EXPECT_FALSE(b.car.truth().watchdog_fault);
  EXPECT_TRUE(b.car.truth().steering.enabled);
}

TEST(Watchdog, CounterThatIsNeverIncrementedIsNotInUse) {
  Bench b(quiet_sim_params());
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kDrive});
  b.steering = {angle_cmd(0.0), true, 0};
  b.run_until(2000 * kMs);
  EXPECT_FALSE(b.car.truth().watchdog_fault);
  EXPECT_TRUE(b.car.truth().steering.enabled);
}

TEST(Watchdog, FaultOnlyWhenOutOfParkOrMoving) {
  {
    Bench b(quiet_sim_params());  // Park, at rest
    b.steering = {angle_cmd(0.0), true, 1};
    b.run_until(500 * kMs);
    b.steering.count_step = 0;
    b.run_until(1000 * kMs);
    EXPECT_FALSE(b.car.truth().watchdog_fault);
  }
  {
    Bench b(quiet_sim_params());  // Neutral, rolling: moving counts
    b.car.reset(InitialState{0, 0, 0, 5.0, 0.0, dbw::Gear::kNeutral});
    b.steering = {angle_cmd(0.0), true, 1};
    b.run_until(500 * kMs);
    b.steering.count_step = 0;
    b.run_until(600 * kMs);
    EXPECT_TRUE(b.car.truth().watchdog_fault);
  }
}

TEST(Watchdog, FaultBrakesWith925NmAndAlertsForOneSecond) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  b.steering.count_step = 0;  // the frame at 520 ms still counts up, the one at 540 ms does not
  b.run_until(560 * kMs);
  ASSERT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_TRUE(b.car.truth().watchdog_braking);
  EXPECT_TRUE(b.car.truth().chime);
  EXPECT_DOUBLE_EQ(b.car.truth().brake_torque_demand_nm, 925.0);
  b.run_until(2000 * kMs);
  EXPECT_NEAR(b.car.truth().brake_torque_nm, 925.0, 0.01);  // 12 brake lags later
  EXPECT_FALSE(b.car.truth().chime);  // the alert lasts one second
  EXPECT_TRUE(b.car.truth().stationary);  // 925 N-m holds the creeping car
  const auto brake = b.rec.last<dbw::BrakeReport>(id::kBrakeReport);
  EXPECT_TRUE(brake.wdcbrk);
  EXPECT_NEAR(b.rec.last<dbw::BrakeInfoReport>(id::kBrakeInfoReport).brktrqr_nm, 925.0, 1.5);
}

TEST(Watchdog, FaultBrakingConfigurable) {
  params::SimParams p = quiet_sim_params();
  p.modules.watchdog_brake_torque_nm = 1500.0;
  Bench b = counting_steering_in_drive(p);
  b.run_until(500 * kMs);
  b.steering.count_step = 0;
  b.run_until(600 * kMs);
  EXPECT_DOUBLE_EQ(b.car.truth().brake_torque_demand_nm, 1500.0);
}

TEST(Watchdog, FaultBrakingLastsUntilTheDriverActsOnAPedalNotTheWheel) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  b.steering.count_step = 0;
  b.car.driver().grab_wheel(1000 * kMs, 6.0, 200 * kMs);
  b.car.driver().throttle_pedal(2000 * kMs, 0.2);
  b.run_until(1500 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_braking);  // the steering wheel does not end it
  b.run_until(2100 * kMs);
  EXPECT_FALSE(b.car.truth().watchdog_braking);
  EXPECT_TRUE(b.car.truth().watchdog_fault);  // still latched: braking ended, fault did not
  EXPECT_FALSE(b.rec.last<dbw::BrakeReport>(id::kBrakeReport).wdcbrk);
}

TEST(Watchdog, AllCommandsIgnoredUntilTheOkButtonIsPressed) {
  Bench b = counting_steering_in_drive();
  b.brake = {brake_torque_cmd(400.0), true, 1};
  b.throttle = {throttle_percent_cmd(0.0), true, 1};
  b.run_until(500 * kMs);
  ASSERT_TRUE(b.car.truth().brake.enabled);
  b.steering.count_step = 0;
  b.run_until(700 * kMs);
  b.steering.count_step = 1;  // the sender recovers, but the fault stays latched
  b.run_until(3000 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_FALSE(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).en);
  EXPECT_FALSE(b.rec.last<dbw::BrakeReport>(id::kBrakeReport).enabled);
  EXPECT_FALSE(b.rec.last<dbw::ThrottleReport>(id::kThrottleReport).enabled);
  b.car.driver().press_ok(3000 * kMs);
  b.run_until(3050 * kMs);
  EXPECT_TRUE(b.rec.last<dbw::MiscReport>(id::kMiscReport).ldok);  // the button, held 100 ms
  b.run_until(3200 * kMs);
  EXPECT_FALSE(b.car.truth().watchdog_fault);
  EXPECT_FALSE(b.rec.last<dbw::MiscReport>(id::kMiscReport).ldok);
  EXPECT_TRUE(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).en);
  EXPECT_TRUE(b.rec.last<dbw::BrakeReport>(id::kBrakeReport).enabled);
  EXPECT_TRUE(b.rec.last<dbw::ThrottleReport>(id::kThrottleReport).enabled);
  EXPECT_FALSE(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).fltwdc);
}

TEST(Watchdog, SteeringKeepsRespondingOnABrakeCausedFault) {
  Bench b(quiet_sim_params());
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kDrive});
  b.steering = {angle_cmd(0.0), true, 0};
  b.brake = {brake_torque_cmd(400.0), true, 1};
  b.run_until(500 * kMs);
  b.brake.count_step = 0;
  b.run_until(600 * kMs);
  ASSERT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kBrakeCounter);
  EXPECT_EQ(b.rec.last<dbw::BrakeReport>(id::kBrakeReport).wdcsrc, 4);  // BRAKE_COUNTER
  EXPECT_FALSE(b.car.truth().brake.enabled);
  b.steering.msg.scmd = 45.0;
  b.run_until(1600 * kMs);
  EXPECT_TRUE(b.car.truth().steering.enabled);
  EXPECT_NEAR(b.car.truth().steering_wheel_angle_deg, 45.0, 1e-3);
}

TEST(Watchdog, SteeringKeepsRespondingOnAThrottleCausedFault) {
  Bench b(quiet_sim_params());
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kDrive});
  b.steering = {angle_cmd(0.0), true, 0};
  b.throttle = {throttle_percent_cmd(0.0), true, 1};
  b.run_until(500 * kMs);
  b.throttle.count_step = 7;  // jumps by 7
  b.run_until(600 * kMs);
  ASSERT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kThrottleCounter);
  EXPECT_EQ(b.rec.last<dbw::ThrottleReport>(id::kThrottleReport).wdcsrc, 8);  // THROTTLE_COUNTER
  EXPECT_FALSE(b.car.truth().throttle.enabled);
  b.steering.msg.scmd = -30.0;
  b.run_until(1600 * kMs);
  EXPECT_TRUE(b.car.truth().steering.enabled);
  EXPECT_NEAR(b.car.truth().steering_wheel_angle_deg, -30.0, 1e-3);
}

TEST(Watchdog, GearCommandsRejectedWithFault) {
  Bench b = counting_steering_in_drive();
  b.brake = {brake_torque_cmd(1500.0), true, 0};
  b.run_until(500 * kMs);
  b.steering.count_step = 0;
  b.run_until(1000 * kMs);
  ASSERT_TRUE(b.car.truth().watchdog_fault);
  dbw::GearCmd c;
  c.gcmd = dbw::Gear::kNeutral;
  b.send(c);
  b.run_until(1100 * kMs);
  EXPECT_EQ(b.rec.last<dbw::GearReport>(id::kGearReport).reject, dbw::GearReject::kFault);
  EXPECT_FALSE(b.rec.last<dbw::GearReport>(id::kGearReport).ready);
  EXPECT_EQ(b.car.truth().gear, dbw::Gear::kDrive);
}

TEST(Watchdog, SteeringCausedFaultStopsSteering) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  b.steering.count_step = 0;
  b.steering.msg.scmd = 45.0;
  b.run_until(1500 * kMs);
  EXPECT_FALSE(b.car.truth().steering.enabled);
  EXPECT_EQ(b.car.truth().steering_wheel_angle_deg, 0.0);
}

TEST(Watchdog, CommandTimeoutOnACountingStreamFaults) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  b.steering.active = false;
  b.run_until(700 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kSteeringCommand);
}

TEST(Watchdog, StalledReportFaults) {
  Bench b = counting_steering_in_drive();
  b.car.faults().stall_report(id::kBrakeReport, {500 * kMs, 1000 * kMs});
  b.run_until(584 * kMs);  // 0x061 last went out at 483 ms: 100 ms at the step of 583 ms
  EXPECT_FALSE(b.car.truth().watchdog_fault);
  b.run_until(585 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kBrakeReport);
  EXPECT_TRUE(b.car.truth().steering.enabled);  // a brake source: steering carries on
}

TEST(Watchdog, UnintendedDisengageFaults) {
  Bench b = counting_steering_in_drive();
  b.car.driver().grab_wheel(500 * kMs, 6.0, 100 * kMs);
  b.run_until(700 * kMs);
  EXPECT_TRUE(b.car.truth().watchdog_fault);
  EXPECT_EQ(b.car.truth().watchdog_source, WatchdogSource::kSteeringDisabled);
}

TEST(Watchdog, UnintendedDisengageFaultCanBeTurnedOff) {
  params::SimParams p = quiet_sim_params();
  p.modules.watchdog_fault_on_disengage = false;
  Bench b = counting_steering_in_drive(p);
  b.car.driver().grab_wheel(500 * kMs, 6.0, 100 * kMs);
  b.run_until(1000 * kMs);
  EXPECT_TRUE(b.car.truth().steering.override_latched);
  EXPECT_FALSE(b.car.truth().watchdog_fault);
}

TEST(Watchdog, PowerCycleClearsTheFault) {
  Bench b = counting_steering_in_drive();
  b.run_until(500 * kMs);
  b.steering.count_step = 0;
  b.run_until(600 * kMs);
  ASSERT_TRUE(b.car.truth().watchdog_fault);
  b.car.power_cycle();
  b.steering.count_step = 1;
  b.run_until(800 * kMs);
  EXPECT_FALSE(b.car.truth().watchdog_fault);
  EXPECT_TRUE(b.car.truth().steering.enabled);
}

}  // namespace
}  // namespace ulc::sim
