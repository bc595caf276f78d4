// DBW module rules (spec sections 5 and 7), checked through CAN frames as the controller sees them.

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "harness.hpp"
#include "ulc/sim/modules.hpp"

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary
namespace id = dbw::id;

dbw::SteeringReport steering_report(const Bench& b) { return b.rec.last<dbw::SteeringReport>(id::kSteeringReport); }
dbw::BrakeReport brake_report(const Bench& b) { return b.rec.last<dbw::BrakeReport>(id::kBrakeReport); }
dbw::ThrottleReport throttle_report(const Bench& b) { return b.rec.last<dbw::ThrottleReport>(id::kThrottleReport); }
dbw::GearReport gear_report(const Bench& b) { return b.rec.last<dbw::GearReport>(id::kGearReport); }

// --- Steering (spec 5) -------------------------------------------------------------------------

TEST(SteeringModule, PowersUpDisabled) {
  Bench b;
  b.run_until(500 * kMs);
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_FALSE(r.en);
  EXPECT_FALSE(r.override);
  EXPECT_FALSE(r.tmout);
  EXPECT_FALSE(r.fltwdc);
}

TEST(SteeringModule, EnEnablesAndTheWheelFollowsScmd) {
  Bench b;
  b.steering = {angle_cmd(90.0), true, 0};
  b.run_until(1500 * kMs);
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_TRUE(r.en);
  EXPECT_NEAR(b.car.truth().steering_wheel_angle_deg, 90.0, 1e-3);
  EXPECT_DOUBLE_EQ(r.angle_deg, 90.0);
  EXPECT_DOUBLE_EQ(r.cmd, 90.0);
  EXPECT_FALSE(r.tmode);
}

TEST(SteeringModule, ScmdIgnoredWithoutEn) {
  Bench b;
  b.steering = {angle_cmd(90.0, /*en=*/false), true, 0};
  b.run_until(1000 * kMs);
  EXPECT_FALSE(steering_report(b).en);
  EXPECT_EQ(b.car.truth().steering_wheel_angle_deg, 0.0);
}

TEST(SteeringModule, DisablesAndSetsTmoutAfter100msWithoutCommand) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.run_until(1000 * kMs);  // last command at 1000 ms
  b.steering.active = false;
  b.car.advance_to(1101 * kMs, b.rec);  // steps up to 1100 ms: 100 ms since the command
  EXPECT_TRUE(b.car.truth().steering.enabled);
  b.car.advance_to(1102 * kMs, b.rec);  // step at 1101 ms: more than 100 ms
  EXPECT_FALSE(b.car.truth().steering.enabled);
  EXPECT_TRUE(b.car.truth().steering.timed_out);
  b.run_until(1200 * kMs);
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_FALSE(r.en);
  EXPECT_TRUE(r.tmout);
}

TEST(SteeringModule, FreshCommandClearsTmoutAndEnablesAgain) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.run_until(1000 * kMs);
  b.steering.active = false;
  b.run_until(1500 * kMs);
  ASSERT_TRUE(steering_report(b).tmout);
  b.steering.active = true;
  b.run_until(1600 * kMs);
  EXPECT_FALSE(steering_report(b).tmout);
  EXPECT_TRUE(steering_report(b).en);
}

TEST(SteeringModule, DriverTorqueAbove3p5NmLatchesOverrideAndDisables) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().steering_torque(1000 * kMs, 3.6);
  b.car.driver().steering_torque(1200 * kMs, 0.0);
  b.run_until(1100 * kMs);
  EXPECT_TRUE(b.car.truth().steering.override_latched);
  EXPECT_FALSE(b.car.truth().steering.enabled);
  b.run_until(2000 * kMs);  // driver let go, commands with EN=1 keep coming: still latched
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_TRUE(r.override);
  EXPECT_FALSE(r.en);
}

TEST(SteeringModule, DriverTorqueOf3p4NmDoesNotOverride) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().steering_torque(500 * kMs, -3.4);
  b.run_until(1500 * kMs);
  EXPECT_FALSE(steering_report(b).override);
  EXPECT_TRUE(steering_report(b).en);
}

TEST(SteeringModule, OverrideTorqueIsConfigurable) {
  params::SimParams p = quiet_sim_params();
  p.modules.steer_override_torque_nm = 5.0;
  Bench b(p);
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().steering_torque(500 * kMs, 4.5);
  b.run_until(1000 * kMs);
  EXPECT_TRUE(steering_report(b).en);
  b.car.driver().steering_torque(1000 * kMs, 5.1);
  b.run_until(1100 * kMs);
  EXPECT_TRUE(steering_report(b).override);
}

TEST(SteeringModule, ClearClearsOverride) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().grab_wheel(500 * kMs, 5.0, 100 * kMs);
  b.run_until(1000 * kMs);
  ASSERT_TRUE(steering_report(b).override);
  b.steering.msg.clear = true;
  b.run_until(1100 * kMs);
  EXPECT_FALSE(steering_report(b).override);
  EXPECT_TRUE(steering_report(b).en);
}

TEST(SteeringModule, EnRisingEdgeClearsOverride) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().grab_wheel(500 * kMs, 5.0, 100 * kMs);
  b.run_until(1000 * kMs);
  ASSERT_TRUE(steering_report(b).override);
  b.steering.msg.en = false;
  b.run_until(1040 * kMs);
  b.steering.msg.en = true;
  b.run_until(1100 * kMs);
  EXPECT_FALSE(steering_report(b).override);
  EXPECT_TRUE(steering_report(b).en);
}

TEST(SteeringModule, IgnoreIgnoresTheDriver) {
  Bench b;
  b.steering = {angle_cmd(30.0), true, 0};
  b.steering.msg.ignore = true;
  b.car.driver().steering_torque(1000 * kMs, 6.0);
  b.run_until(2000 * kMs);
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_TRUE(r.en);
  EXPECT_FALSE(r.override);
  EXPECT_NEAR(b.car.truth().steering_wheel_angle_deg, 30.0, 1e-3);
  EXPECT_DOUBLE_EQ(r.torque_nm, 6.0);  // the column still measures the driver
}

TEST(SteeringModule, UnintendedDisengageChimesForOneSecond) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.driver().grab_wheel(1000 * kMs, 5.0, 100 * kMs);
  b.run_until(1100 * kMs);
  EXPECT_TRUE(b.car.truth().chime);
  b.run_until(2050 * kMs);
  EXPECT_FALSE(b.car.truth().chime);
}

TEST(SteeringModule, QuietSilencesTheOverrideChime) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.steering.msg.quiet = true;
  b.car.driver().grab_wheel(1000 * kMs, 5.0, 100 * kMs);
  b.run_until(1100 * kMs);
  EXPECT_TRUE(steering_report(b).override);
  EXPECT_FALSE(b.car.truth().chime);
}

TEST(SteeringModule, CommandedDisableDoesNotChime) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.run_until(1000 * kMs);
  b.steering.msg.en = false;
  b.run_until(1100 * kMs);
  EXPECT_FALSE(steering_report(b).en);
  EXPECT_FALSE(b.car.truth().chime);
}

TEST(SteeringModule, TorqueModeTurnsTheWheelWithTheCommandedTorque) {
  Bench b;
  dbw::SteeringCmd c = angle_cmd(0.0);
  c.cmd_type = dbw::SteerCmdType::kTorque;
  c.scmd = 2.0;  // N-m, left
  b.steering = {c, true, 0};
  b.run_until(1000 * kMs);
  const dbw::SteeringReport r = steering_report(b);
  EXPECT_TRUE(r.en);
  EXPECT_TRUE(r.tmode);
  EXPECT_DOUBLE_EQ(r.cmd, 2.0);
  EXPECT_GT(b.car.truth().steering_wheel_angle_deg, 10.0);
  EXPECT_NEAR(b.car.truth().steering_wheel_rate_degps,
              2.0 * quiet_sim_params().steering.manual_rate_degps_per_nm, 1e-9);
}

TEST(SteeringModule, SvelLimitsTheWheelRate) {
  Bench b;
  dbw::SteeringCmd c = angle_cmd(200.0);
  c.svel_degps = 100.0;
  b.steering = {c, true, 0};
  double max_rate = 0.0;
  for (int ms = 1; ms <= 3000; ++ms) {
    b.run_until(ms * kMs);
    max_rate = std::max(max_rate, std::abs(b.car.truth().steering_wheel_rate_degps));
  }
  EXPECT_LE(max_rate, 100.0 + 1e-9);
  EXPECT_NEAR(b.car.truth().steering_wheel_angle_deg, 200.0, 0.5);
}

TEST(SteeringModule, WheelStopsAt550Degrees) {
  Bench b;
  b.car.driver().steering_torque(0, 20.0);
  b.run_until(5000 * kMs);
  EXPECT_EQ(b.car.truth().steering_wheel_angle_deg, 550.0);
  EXPECT_DOUBLE_EQ(steering_report(b).angle_deg, 550.0);
}

TEST(SteeringModule, ModuleFaultDisablesAndIsReported) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.faults().module_fault(Module::kSteering, ModuleFault::kFltCal, {1000 * kMs, 1500 * kMs});
  b.run_until(1200 * kMs);
  EXPECT_FALSE(steering_report(b).en);
  EXPECT_TRUE(steering_report(b).fltcal);
  b.run_until(1600 * kMs);
  EXPECT_TRUE(steering_report(b).en);
  EXPECT_FALSE(steering_report(b).fltcal);
}

TEST(SteeringModule, MalformedCommandIsRejectedAndCounted) {
  Bench b;
  TimedFrame f = frame_of(0, angle_cmd(45.0));
  f.frame.len = 3;  // shorter than the message
  b.car.receive(f);
  b.run_until(100 * kMs);
  EXPECT_EQ(b.car.counters().frames_rejected, 1u);
  EXPECT_EQ(b.car.counters().frames_applied, 0u);
  EXPECT_FALSE(b.car.truth().steering.enabled);
}

TEST(SteeringModule, FramesForOthersAreIgnoredAndCounted) {
  Bench b;
  dbw::UlcCmd ulc;
  b.car.receive(frame_of(0, ulc));
  b.run_until(100 * kMs);
  EXPECT_EQ(b.car.counters().frames_ignored, 1u);
}

// --- Brake and throttle ------------------------------------------------------------------------

TEST(BrakeModule, PowersUpDisabled) {
  Bench b;
  b.run_until(500 * kMs);
  EXPECT_FALSE(brake_report(b).enabled);
  EXPECT_FALSE(brake_report(b).tmout);
}

TEST(BrakeModule, EnEnablesAndAppliesTheCommandedTorque) {
  Bench b;
  b.brake = {brake_torque_cmd(2000.0), true, 0};
  b.run_until(2000 * kMs);
  EXPECT_TRUE(brake_report(b).enabled);
  EXPECT_DOUBLE_EQ(b.car.truth().brake_torque_demand_nm, 2000.0);
  EXPECT_NEAR(b.car.truth().brake_torque_nm, 2000.0, 1e-3);
  const auto info = b.rec.last<dbw::BrakeInfoReport>(id::kBrakeInfoReport);
  EXPECT_NEAR(info.brktrqr_nm, 2000.0, 1.5);  // 3 N-m resolution
  EXPECT_NEAR(info.brktrqa_nm, 2000.0, 1.5);
  EXPECT_NEAR(info.brkprsr_bar, 2000.0 / quiet_sim_params().longitudinal.brake_nm_per_bar, 0.05);
  EXPECT_TRUE(info.statnry);
}

TEST(BrakeModule, DisablesAndSetsTmoutAfter100msWithoutCommand) {
  Bench b;
  b.brake = {brake_torque_cmd(500.0), true, 0};
  b.run_until(1000 * kMs);
  b.brake.active = false;
  b.car.advance_to(1101 * kMs, b.rec);
  EXPECT_TRUE(b.car.truth().brake.enabled);
  b.car.advance_to(1102 * kMs, b.rec);
  EXPECT_FALSE(b.car.truth().brake.enabled);
  b.run_until(1200 * kMs);
  EXPECT_TRUE(brake_report(b).tmout);
  EXPECT_EQ(b.car.truth().brake_torque_demand_nm, 0.0);
}

TEST(BrakeModule, DriverPedalLatchesOverrideAndDisables) {
  Bench b;
  b.brake = {brake_torque_cmd(500.0), true, 0};
  b.car.driver().brake_pedal(1000 * kMs, 0.3);
  b.car.driver().brake_pedal(1300 * kMs, 0.0);
  b.run_until(1200 * kMs);
  EXPECT_TRUE(brake_report(b).override);
  EXPECT_TRUE(brake_report(b).driver);
  EXPECT_FALSE(brake_report(b).enabled);
  b.run_until(2000 * kMs);
  EXPECT_TRUE(brake_report(b).override);
  EXPECT_FALSE(brake_report(b).driver);
  b.brake.msg.clear = true;
  b.run_until(2100 * kMs);
  EXPECT_FALSE(brake_report(b).override);
  EXPECT_TRUE(brake_report(b).enabled);
}

TEST(BrakeModule, IgnoreIgnoresThePedalButTheDriversBrakingStillAdds) {
  Bench b;
  b.brake = {brake_torque_cmd(500.0), true, 0};
  b.brake.msg.ignore = true;
  b.car.driver().brake_pedal(1000 * kMs, 0.5);
  b.run_until(1500 * kMs);
  EXPECT_TRUE(brake_report(b).enabled);
  EXPECT_FALSE(brake_report(b).override);
  EXPECT_DOUBLE_EQ(b.car.truth().brake_torque_demand_nm, 0.5 * vehicle_params().max_brake_torque_nm);
}

TEST(ThrottleModule, EnEnablesAndDrivesTheCar) {
  Bench b;
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kDrive});
  b.throttle = {throttle_percent_cmd(0.3), true, 0};
  b.run_until(3000 * kMs);
  EXPECT_TRUE(throttle_report(b).enabled);
  EXPECT_NEAR(b.car.truth().accelerator, 0.3, 1e-4);  // 1/65535 resolution
  EXPECT_GT(b.car.truth().speed_mps, 3.0);
  const auto info = b.rec.last<dbw::ThrottleInfoReport>(id::kThrottleInfoReport);
  EXPECT_NEAR(info.apedpc_pct, 30.0, 0.2);
  EXPECT_NEAR(throttle_report(b).po, 0.15 + 0.65 * 0.3, 1e-4);
}

TEST(ThrottleModule, PedalCommandUsesThePedalPositionRange) {
  Bench b;
  dbw::ThrottleCmd c = throttle_percent_cmd(0.475);  // half way between 0.15 and 0.80
  c.cmd_type = dbw::ThrottleCmdType::kPedal;
  b.throttle = {c, true, 0};
  b.run_until(200 * kMs);
  EXPECT_NEAR(b.car.truth().accelerator, 0.5, 1e-4);
}

TEST(ThrottleModule, DisablesAndSetsTmoutAfter100msWithoutCommand) {
  Bench b;
  b.throttle = {throttle_percent_cmd(0.2), true, 0};
  b.run_until(1000 * kMs);
  b.throttle.active = false;
  b.car.advance_to(1101 * kMs, b.rec);
  EXPECT_TRUE(b.car.truth().throttle.enabled);
  b.car.advance_to(1102 * kMs, b.rec);
  EXPECT_FALSE(b.car.truth().throttle.enabled);
  EXPECT_EQ(b.car.truth().accelerator, 0.0);
  b.run_until(1200 * kMs);
  EXPECT_TRUE(throttle_report(b).tmout);
}

TEST(ThrottleModule, DriverPedalLatchesOverrideUntilEnRisingEdge) {
  Bench b;
  b.throttle = {throttle_percent_cmd(0.2), true, 0};
  b.car.driver().throttle_pedal(1000 * kMs, 0.4);
  b.car.driver().throttle_pedal(1200 * kMs, 0.0);
  b.run_until(1100 * kMs);
  EXPECT_TRUE(throttle_report(b).override);
  EXPECT_FALSE(throttle_report(b).enabled);
  EXPECT_DOUBLE_EQ(b.car.truth().accelerator, 0.4);  // the driver has the pedal
  b.run_until(1500 * kMs);
  b.throttle.msg.en = false;
  b.run_until(1540 * kMs);
  b.throttle.msg.en = true;
  b.run_until(1600 * kMs);
  EXPECT_FALSE(throttle_report(b).override);
  EXPECT_TRUE(throttle_report(b).enabled);
}

TEST(ThrottleModule, IgnoreIgnoresThePedal) {
  Bench b;
  b.throttle = {throttle_percent_cmd(0.2), true, 0};
  b.throttle.msg.ignore = true;
  b.car.driver().throttle_pedal(500 * kMs, 0.6);
  b.run_until(1000 * kMs);
  EXPECT_TRUE(throttle_report(b).enabled);
  EXPECT_FALSE(throttle_report(b).override);
  EXPECT_NEAR(b.car.truth().accelerator, 0.2, 1e-4);
}

// --- Gear --------------------------------------------------------------------------------------

dbw::GearCmd gear_cmd(dbw::Gear g, bool clear = false) {
  dbw::GearCmd c;
  c.gcmd = g;
  c.clear = clear;
  return c;
}

TEST(GearModule, PowersUpInPark) {
  Bench b;
  b.run_until(100 * kMs);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kPark);
  EXPECT_TRUE(gear_report(b).ready);
}

TEST(GearModule, ShiftsAtStandstillWithTheBrakeApplied) {
  Bench b;
  b.brake = {brake_torque_cmd(1500.0), true, 0};
  b.run_until(1000 * kMs);
  b.send(gear_cmd(dbw::Gear::kDrive));
  b.run_until(1100 * kMs);
  EXPECT_EQ(gear_report(b).reject, dbw::GearReject::kNone);
  EXPECT_EQ(gear_report(b).cmd, dbw::Gear::kDrive);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kPark);  // shifting takes shift_duration_s
  b.run_until(1600 * kMs);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kDrive);
  EXPECT_EQ(b.car.truth().gear, dbw::Gear::kDrive);
}

TEST(GearModule, RejectsWithoutTheBrake) {
  Bench b;
  b.run_until(500 * kMs);
  b.send(gear_cmd(dbw::Gear::kDrive));
  b.run_until(1500 * kMs);
  EXPECT_EQ(gear_report(b).reject, dbw::GearReject::kVehicle);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kPark);
}

TEST(GearModule, RejectsWhileMoving) {
  Bench b;
  b.car.reset(InitialState{0, 0, 0, 5.0, 0.0, dbw::Gear::kDrive});
  b.brake = {brake_torque_cmd(1000.0), true, 0};
  b.run_until(500 * kMs);
  ASSERT_GT(b.car.truth().speed_mps, 1.0);
  b.send(gear_cmd(dbw::Gear::kPark));
  b.run_until(600 * kMs);
  EXPECT_EQ(gear_report(b).reject, dbw::GearReject::kVehicle);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kDrive);
}

TEST(GearModule, RejectsAnotherGearWhileShifting) {
  Bench b;
  b.brake = {brake_torque_cmd(1500.0), true, 0};
  b.run_until(1000 * kMs);
  b.send(gear_cmd(dbw::Gear::kDrive));
  b.run_until(1100 * kMs);
  b.send(gear_cmd(dbw::Gear::kReverse));
  b.run_until(1200 * kMs);
  EXPECT_EQ(gear_report(b).reject, dbw::GearReject::kShiftInProgress);
  b.run_until(2000 * kMs);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kDrive);
}

TEST(GearModule, DriverShiftLatchesOverrideUntilClear) {
  Bench b;
  b.car.driver().brake_pedal(0, 0.3);
  b.car.driver().shift(1000 * kMs, dbw::Gear::kReverse);
  b.run_until(2000 * kMs);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kReverse);
  EXPECT_TRUE(gear_report(b).override);
  b.send(gear_cmd(dbw::Gear::kDrive));
  b.run_until(2100 * kMs);
  EXPECT_EQ(gear_report(b).reject, dbw::GearReject::kOverride);
  b.send(gear_cmd(dbw::Gear::kDrive, /*clear=*/true));
  b.run_until(3000 * kMs);
  EXPECT_FALSE(gear_report(b).override);
  EXPECT_EQ(gear_report(b).state, dbw::Gear::kDrive);
}

// --- Turn signal (spec 4.3, 4.4) ---------------------------------------------------------------

void send_turn(Bench& b, dbw::TurnSignal s, std::int64_t until_ns) {
  dbw::TurnSignalCmd c;
  c.trncmd = s;
  while (b.car.now_ns() < until_ns) {
    b.send(c);
    b.run_for(50 * kMs);
  }
}

TEST(TurnSignal, CommandSetsTrnstat) {
  Bench b;
  send_turn(b, dbw::TurnSignal::kLeft, 500 * kMs);
  EXPECT_EQ(b.rec.last<dbw::MiscReport>(id::kMiscReport).trnstat, dbw::TurnSignal::kLeft);
}

TEST(TurnSignal, ReturnsToNoneAfter200msWithoutCommand) {
  Bench b;
  send_turn(b, dbw::TurnSignal::kRight, 500 * kMs);
  b.run_for(150 * kMs);
  EXPECT_EQ(b.car.truth().turn_signal, dbw::TurnSignal::kRight);
  b.run_for(100 * kMs);
  EXPECT_EQ(b.car.truth().turn_signal, dbw::TurnSignal::kNone);
}

TEST(TurnSignal, RejectedSilentlyWhileAnyOverrideIsLatched) {
  Bench b;
  b.car.driver().brake_pedal(0, 0.3);  // latches the brake override
  send_turn(b, dbw::TurnSignal::kLeft, 500 * kMs);
  ASSERT_TRUE(brake_report(b).override);
  EXPECT_EQ(b.rec.last<dbw::MiscReport>(id::kMiscReport).trnstat, dbw::TurnSignal::kNone);
}

// Spec 4.1: CMD_TYPE says what PCMD is. The module turns each into a brake torque demand:
// pedal and percent are a fraction of the maximum, torque and torque-RQ N-m, decel m/s^2 (the
// car's mass times the wheel radius per m/s^2); none asks for nothing. Every demand is cut to
// the vehicle's maximum brake torque.
TEST(BrakeModule, EachCommandTypeGivesItsTorqueDemandCutToTheMaximum) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sim = quiet_sim_params();
  const struct {
    dbw::BrakeCmdType type;
    double pcmd;
    double want_nm;
  } cases[] = {
      {dbw::BrakeCmdType::kPedal, 0.25, 0.25 * v.max_brake_torque_nm},
      {dbw::BrakeCmdType::kPercent, 0.5, 0.5 * v.max_brake_torque_nm},
      {dbw::BrakeCmdType::kTorqueRq, 1500.0, 1500.0},
      {dbw::BrakeCmdType::kTorque, 12282.0, v.max_brake_torque_nm},
      {dbw::BrakeCmdType::kDecel, 2.0, 2.0 * sim.longitudinal.mass_kg * v.wheel_radius_m},
      {dbw::BrakeCmdType::kNone, 0.5, 0.0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(static_cast<int>(c.type));
    Bench b;
    dbw::BrakeCmd cmd = brake_torque_cmd(c.pcmd);
    cmd.cmd_type = c.type;
    b.brake = {cmd, true, 0};
    b.run_until(500 * kMs);
    EXPECT_NEAR(b.car.truth().brake_torque_demand_nm, c.want_nm, 1e-3 * c.want_nm + 1e-6);
  }
}

TEST(ThrottleModule, CommandTypeNoneAsksForNoThrottle) {
  Bench b;
  dbw::ThrottleCmd c = throttle_percent_cmd(0.5);
  c.cmd_type = dbw::ThrottleCmdType::kNone;
  b.throttle = {c, true, 0};
  b.run_until(500 * kMs);
  EXPECT_EQ(b.car.truth().accelerator, 0.0);
}

TEST(VirtualPacificaSetUp, AnIdentityOfTheWrongLengthAndAMovingStartInParkAreRefused) {
  params::SimParams sim = quiet_sim_params();
  sim.identity.vin = "SHORT";
  EXPECT_THROW(VirtualPacifica(vehicle_params(), sim, 1), std::invalid_argument);
  sim = quiet_sim_params();
  sim.identity.build_date = "2018";
  EXPECT_THROW(VirtualPacifica(vehicle_params(), sim, 1), std::invalid_argument);
  Bench b;
  InitialState moving;
  moving.speed_mps = 3.0;
  moving.gear = dbw::Gear::kPark;
  EXPECT_THROW(b.car.reset(moving), std::invalid_argument);
}

// --- CommandGate, directly ---------------------------------------------------------------------

// update() skips its work when its inputs are the last update's and nothing came between: a
// command, a change of the driver or the fault, or the timeout in between must each still act.
TEST(CommandGate, EveryChangeBetweenTwoUpdatesWithTheSameInputsStillActs) {
  constexpr std::int64_t ms = 1'000'000;
  CommandGate g;
  g.command(0, GateCommand{true, false, false}, false);
  EXPECT_FALSE(g.update(0, false, false).unintended);
  EXPECT_TRUE(g.enabled());
  EXPECT_FALSE(g.update(1 * ms, false, false).unintended);
  EXPECT_TRUE(g.enabled());
  EXPECT_TRUE(g.update(2 * ms, true, false).unintended);  // the driver overrides
  EXPECT_TRUE(g.override_latched());
  g.update(3 * ms, false, false);  // and lets go: the override stays latched
  EXPECT_TRUE(g.override_latched());
  EXPECT_FALSE(g.enabled());
  g.command(4 * ms, GateCommand{true, true, false}, false);  // CLEAR, the same inputs as at 3 ms
  EXPECT_FALSE(g.update(4 * ms, false, false).unintended);
  EXPECT_FALSE(g.override_latched());
  EXPECT_TRUE(g.enabled());
  EXPECT_TRUE(g.update(5 * ms, false, true).unintended);  // a fault blocks
  EXPECT_FALSE(g.enabled());
  EXPECT_FALSE(g.update(6 * ms, false, false).unintended);  // and goes
  EXPECT_TRUE(g.enabled());
  EXPECT_FALSE(g.update(104 * ms, false, false).timed_out);  // 100 ms since the command: fresh
  const GateEvents ev = g.update(105 * ms, false, false);   // more than 100 ms: timed out
  EXPECT_TRUE(ev.timed_out);
  EXPECT_TRUE(ev.unintended);
  EXPECT_TRUE(g.timed_out());
  EXPECT_FALSE(g.enabled());
}

}  // namespace
}  // namespace ulc::sim
