// The fault injector, the driver script and the set-up checks.

#include <gtest/gtest.h>

#include "harness.hpp"

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary
namespace id = dbw::id;

std::size_t count_in(const Recorder& rec, std::uint32_t report, std::int64_t from, std::int64_t until) {
  std::size_t n = 0;
  for (const std::int64_t t : rec.times(report)) n += (t >= from && t < until) ? 1 : 0;
  return n;
}

TEST(FaultInjector, DropFromCarLosesOnlyThatReportInTheWindow) {
  Bench b;
  b.car.faults().drop(id::kSteeringReport, Link::kFromCar, {1 * kSec, 2 * kSec});
  b.run_until(3 * kSec);
  EXPECT_EQ(count_in(b.rec, id::kSteeringReport, 1 * kSec, 2 * kSec), 0u);
  EXPECT_EQ(count_in(b.rec, id::kSteeringReport, 2 * kSec, 3 * kSec), 50u);
  EXPECT_EQ(count_in(b.rec, id::kWheelSpeedReport, 1 * kSec, 2 * kSec), 100u);
  EXPECT_EQ(b.car.faults().counters().dropped, 50u);
}

TEST(FaultInjector, DropEveryNthLosesOneInN) {
  Bench b;
  b.car.faults().drop(id::kWheelSpeedReport, Link::kFromCar, {}, 4);
  b.run_until(1 * kSec);
  EXPECT_EQ(b.rec.times(id::kWheelSpeedReport).size(), 75u);
}

TEST(FaultInjector, DelayShiftsFramesLaterInOrder) {
  Bench b;
  b.car.faults().delay(id::kWheelSpeedReport, Link::kFromCar, {}, 5 * kMs);
  b.run_until(200 * kMs);
  const auto t = b.rec.times(id::kWheelSpeedReport);
  ASSERT_EQ(t.size(), 20u);  // sent at 2, 12, ..., 192 ms, received at 7, 17, ..., 197 ms
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i], static_cast<std::int64_t>(7 + 10 * i) * kMs);
  }
}

TEST(FaultInjector, DelayedCommandsTakeEffectLater) {
  Bench b;
  b.car.faults().delay(id::kSteeringCmd, Link::kToCar, {}, 60 * kMs);
  b.steering = {angle_cmd(0.0), true, 0};
  b.run_until(59 * kMs);
  EXPECT_FALSE(b.car.truth().steering.enabled);
  b.run_until(62 * kMs);
  EXPECT_TRUE(b.car.truth().steering.enabled);
}

TEST(FaultInjector, CorruptedEnBitKeepsSteeringDisabled) {
  Bench b;
  b.car.faults().corrupt(id::kSteeringCmd, Link::kToCar, {}, 2, 0x01);  // byte 2 bit 0 is EN
  b.steering = {angle_cmd(10.0), true, 0};
  b.run_until(1 * kSec);
  EXPECT_FALSE(b.car.truth().steering.enabled);
  EXPECT_GT(b.car.faults().counters().corrupted, 0u);
}

TEST(FaultInjector, CorruptedReportReachesTheCallerCorrupted) {
  Bench b;
  b.car.faults().corrupt(id::kVersion, Link::kFromCar, {}, 0, 0xFF);
  b.run_until(1 * kSec);
  EXPECT_EQ(b.rec.last<dbw::Version>(id::kVersion).module, 0x03 ^ 0xFF);
}

TEST(FaultInjector, CorruptedGearCommandIsRejectedAndCounted) {
  Bench b;
  b.car.faults().corrupt(id::kGearCmd, Link::kToCar, {}, 0, 0x02);  // GCMD 4 (D) becomes 6: undefined
  dbw::GearCmd c;
  c.gcmd = dbw::Gear::kDrive;
  b.send(c);
  b.run_until(100 * kMs);
  EXPECT_EQ(b.car.counters().frames_rejected, 1u);
  EXPECT_EQ(b.rec.last<dbw::GearReport>(id::kGearReport).cmd, dbw::Gear::kNone);  // never half-used
}

TEST(FaultInjector, CutBusLosesEverythingBothWays) {
  Bench b;
  b.steering = {angle_cmd(0.0), true, 0};
  b.car.faults().cut_bus({1 * kSec, 1500 * kMs});
  b.run_until(1400 * kMs);
  EXPECT_EQ(count_in(b.rec, id::kWheelSpeedReport, 1 * kSec, 1500 * kMs), 0u);
  EXPECT_TRUE(b.car.truth().steering.timed_out);  // the commands did not arrive either
  b.run_until(2 * kSec);
  EXPECT_TRUE(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).en);
}

TEST(FaultInjector, StalledReportIsNotTransmitted) {
  Bench b;
  b.car.faults().stall_report(id::kThrottleInfoReport, {0, 1 * kSec});
  b.run_until(2 * kSec);
  EXPECT_EQ(count_in(b.rec, id::kThrottleInfoReport, 0, 1 * kSec), 0u);
  EXPECT_EQ(count_in(b.rec, id::kThrottleInfoReport, 1 * kSec, 2 * kSec), 100u);
  EXPECT_EQ(b.car.faults().counters().stalled, 100u);
}

TEST(FaultInjector, AFirmwareUlcSendsAUlcReportEvery20MsInItsWindow) {
  Bench b;
  EXPECT_FALSE(b.car.faults().firmware_ulc_active(0));
  b.car.faults().firmware_ulc({1 * kSec, 2 * kSec});
  b.run_until(3 * kSec);
  EXPECT_EQ(count_in(b.rec, id::kUlcReport, 0, 1 * kSec), 0u);
  EXPECT_EQ(count_in(b.rec, id::kUlcReport, 1 * kSec, 2 * kSec), 50u);
  EXPECT_EQ(count_in(b.rec, id::kUlcReport, 2 * kSec, 3 * kSec), 0u);
  EXPECT_EQ(b.car.faults().counters().firmware_ulc_reports, 50u);
}

TEST(FaultInjector, ASilentFirmwareUlcEnablesTheSteeringModuleAndSendsNoUlcReport) {
  Bench b;
  b.car.faults().firmware_ulc({1 * kSec, 2 * kSec}, /*reports=*/false);
  EXPECT_FALSE(b.car.faults().firmware_ulc_active(1 * kSec));
  EXPECT_TRUE(b.car.faults().firmware_ulc_steering(1 * kSec));
  b.run_until(1 * kSec + 500'000'000);
  EXPECT_TRUE(b.car.truth().steering.enabled);
  b.run_until(3 * kSec);
  EXPECT_EQ(count_in(b.rec, id::kUlcReport, 0, 3 * kSec), 0u);
  EXPECT_FALSE(b.car.truth().steering.enabled);  // its window ended: the module's timeout
}

TEST(FaultInjector, ModuleFaultsAreReportedAndBlockEnabling) {
  Bench b;
  b.brake = {brake_torque_cmd(300.0), true, 0};
  b.throttle = {throttle_percent_cmd(0.0), true, 0};
  b.car.faults().module_fault(Module::kBrake, ModuleFault::kFlt1, {});
  b.car.faults().module_fault(Module::kThrottle, ModuleFault::kFltPwr, {});
  b.car.faults().module_fault(Module::kGear, ModuleFault::kFltBus, {});
  b.run_until(500 * kMs);
  const auto brake = b.rec.last<dbw::BrakeReport>(id::kBrakeReport);
  EXPECT_TRUE(brake.flt1);
  EXPECT_FALSE(brake.enabled);
  const auto throttle = b.rec.last<dbw::ThrottleReport>(id::kThrottleReport);
  EXPECT_TRUE(throttle.fltpwr);
  EXPECT_FALSE(throttle.enabled);
  const auto gear = b.rec.last<dbw::GearReport>(id::kGearReport);
  EXPECT_TRUE(gear.fltbus);
  EXPECT_FALSE(gear.ready);
}

TEST(FaultInjector, RulesAModuleCannotHaveAreRefused) {
  FaultInjector f;
  EXPECT_THROW(f.module_fault(Module::kGear, ModuleFault::kFlt1, {}), std::invalid_argument);
  EXPECT_THROW(f.module_fault(Module::kBrake, ModuleFault::kFltCal, {}), std::invalid_argument);
  EXPECT_THROW(f.module_fault(Module::kSteering, ModuleFault::kFltBus, {}), std::invalid_argument);
  EXPECT_THROW(f.corrupt(id::kSteeringCmd, Link::kToCar, {}, 8, 1), std::invalid_argument);
  EXPECT_THROW(f.drop(id::kSteeringCmd, Link::kToCar, {}, 0), std::invalid_argument);
  EXPECT_THROW(f.drop(id::kSteeringCmd, Link::kToCar, {10, 5}), std::invalid_argument);
}

TEST(FaultInjector, HoldsAtMostKMaxRules) {
  FaultInjector f;
  for (std::size_t i = 0; i < FaultInjector::kMaxRules; ++i) f.cut_bus({});
  EXPECT_THROW(f.cut_bus({}), std::length_error);
}

// --- Driver script -----------------------------------------------------------------------------

TEST(Driver, InputsRampLinearlyAndHold) {
  Driver d;
  d.brake_pedal(100 * kMs, 0.4, 100 * kMs);
  EXPECT_EQ(d.inputs_at(99 * kMs).brake_pedal, 0.0);
  EXPECT_DOUBLE_EQ(d.inputs_at(150 * kMs).brake_pedal, 0.2);
  EXPECT_DOUBLE_EQ(d.inputs_at(5 * kSec).brake_pedal, 0.4);
}

TEST(Driver, GrabWheelRampsHoldsAndLetsGo) {
  Driver d;
  d.grab_wheel(1 * kSec, -5.0, 200 * kMs, 50 * kMs);
  EXPECT_DOUBLE_EQ(d.inputs_at(1025 * kMs).steering_torque_nm, -2.5);
  EXPECT_DOUBLE_EQ(d.inputs_at(1100 * kMs).steering_torque_nm, -5.0);
  EXPECT_DOUBLE_EQ(d.inputs_at(1275 * kMs).steering_torque_nm, -2.5);
  EXPECT_DOUBLE_EQ(d.inputs_at(1300 * kMs).steering_torque_nm, 0.0);
}

TEST(Driver, OutOfOrderOrOutOfRangeInputsAreRefused) {
  Driver d;
  d.throttle_pedal(2 * kSec, 0.1);
  EXPECT_THROW(d.throttle_pedal(1 * kSec, 0.2), std::invalid_argument);
  EXPECT_THROW(d.brake_pedal(0, 1.5), std::invalid_argument);
  EXPECT_THROW(d.steering_torque(0, 25.0), std::invalid_argument);
}

// --- Set-up ------------------------------------------------------------------------------------

TEST(VirtualPacifica, AMovingCarCannotBeParked) {
  VirtualPacifica car(vehicle_params(), sim_params(), 1);
  EXPECT_THROW(car.reset(InitialState{0, 0, 0, 3.0, 0.0, dbw::Gear::kPark}), std::invalid_argument);
}

TEST(VirtualPacifica, SteeringDelayLongerThanTheDelayLineIsRefused) {
  params::SimParams p = sim_params();
  p.steering.delay_s = 2.0;
  EXPECT_THROW(VirtualPacifica(vehicle_params(), p, 1), std::invalid_argument);
}

TEST(VirtualPacifica, AdvanceToThePastDoesNothing) {
  Bench b;
  b.run_until(100 * kMs);
  const std::size_t n = b.rec.frames.size();
  b.car.advance_to(50 * kMs, b.rec);
  EXPECT_EQ(b.car.now_ns(), 100 * kMs);
  EXPECT_EQ(b.rec.frames.size(), n);
}

TEST(VirtualPacifica, FullReceiveQueueCountsTheOverflow) {
  Bench b;
  for (std::size_t i = 0; i < VirtualPacifica::kQueueCapacity + 3; ++i) {
    b.car.receive(frame_of(1 * kSec, angle_cmd(0.0)));
  }
  EXPECT_EQ(b.car.counters().rx_overflow, 3u);
}

TEST(VirtualPacifica, ScenarioStartsWhereItIsPlaced) {
  Bench b;
  b.car.reset(InitialState{10.0, -5.0, 1.0, 0.0, 30.0, dbw::Gear::kNeutral});
  EXPECT_EQ(b.car.truth().x_m, 10.0);
  EXPECT_EQ(b.car.truth().y_m, -5.0);
  EXPECT_EQ(b.car.truth().yaw_rad, 1.0);
  EXPECT_EQ(b.car.truth().steering_wheel_angle_deg, 30.0);
  EXPECT_EQ(b.car.truth().gear, dbw::Gear::kNeutral);
}

TEST(VirtualPacifica, SetGradeRollsTheCar) {
  Bench b;
  b.car.reset(InitialState{0, 0, 0, 0.0, 0.0, dbw::Gear::kNeutral});
  b.car.set_grade(0.05);
  b.run_until(2 * kSec);
  EXPECT_LT(b.car.truth().speed_mps, -0.1);
  EXPECT_EQ(b.car.truth().grade, 0.05);
}

}  // namespace
}  // namespace ulc::sim
