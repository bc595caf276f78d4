// Randomized property tests: whatever the sender, the driver and the fault injector do, the
// car keeps its physical and protocol invariants. Seeded, so a failure reproduces.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "harness.hpp"

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary
namespace id = dbw::id;

bool finite(const Truth& t) {
  for (const double v : {t.x_m, t.y_m, t.yaw_rad, t.speed_mps, t.accel_mps2, t.yaw_rate_radps,
                         t.lat_accel_mps2, t.steering_wheel_angle_deg, t.steering_wheel_rate_degps,
                         t.axle_torque_nm, t.brake_torque_nm}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

class RandomScenario : public ::testing::TestWithParam<unsigned> {};

TEST_P(RandomScenario, KeepsPhysicalAndProtocolInvariants) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto chance = [&](double p) { return unit(rng) < p; };
  const auto between = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };

  Bench b(sim_params(), GetParam());
  const dbw::Gear start[] = {dbw::Gear::kPark, dbw::Gear::kDrive, dbw::Gear::kNeutral, dbw::Gear::kReverse};
  const dbw::Gear g = start[rng() % 4];
  b.car.reset(InitialState{0, 0, 0, g == dbw::Gear::kPark ? 0.0 : between(-2.0, 15.0), between(-200, 200), g});
  b.car.set_grade(between(-0.1, 0.1));

  // A driver who sometimes intervenes and a bus that sometimes misbehaves.
  Driver& d = b.car.driver();
  for (std::int64_t t = 500 * kMs; t < 8 * kSec; t += 500 * kMs) {
    if (chance(0.2)) d.steering_torque(t, between(-8.0, 8.0), 100 * kMs);
    if (chance(0.15)) d.brake_pedal(t, between(0.0, 0.6));
    if (chance(0.1)) d.throttle_pedal(t, between(0.0, 0.4));
    if (chance(0.05)) d.shift(t, static_cast<dbw::Gear>(1 + rng() % 5));
    if (chance(0.05)) d.press_ok(t);
  }
  FaultInjector& f = b.car.faults();
  if (chance(0.5)) f.drop(id::kSteeringCmd, Link::kToCar, {2 * kSec, 2 * kSec + 100 * kMs * static_cast<std::int64_t>(rng() % 4)});
  if (chance(0.3)) f.cut_bus({4 * kSec, 4 * kSec + 200 * kMs});
  if (chance(0.3)) f.stall_report(id::kBrakeReport, {5 * kSec, 5500 * kMs});
  if (chance(0.3)) f.module_fault(Module::kThrottle, ModuleFault::kFlt2, {3 * kSec, 3500 * kMs});
  if (chance(0.3)) f.delay(id::kBrakeCmd, Link::kToCar, {}, 15 * kMs);

  b.steering.active = b.brake.active = b.throttle.active = true;
  b.steering.count_step = static_cast<int>(rng() % 2);
  b.brake.count_step = static_cast<int>(rng() % 2);
  b.throttle.count_step = static_cast<int>(rng() % 2);
  const double max_angle = vehicle_params().max_steering_wheel_angle_deg;
  const double max_rate = vehicle_params().max_steering_wheel_rate_degps;

  for (std::int64_t t = 0; t < 8 * kSec; t += 20 * kMs) {
    // A sender that changes its mind now and then.
    if (chance(0.05)) {
      b.steering.msg = angle_cmd(between(-700.0, 700.0), chance(0.9));
      b.steering.msg.cmd_type = chance(0.2) ? dbw::SteerCmdType::kTorque : dbw::SteerCmdType::kAngle;
      if (b.steering.msg.cmd_type == dbw::SteerCmdType::kTorque) b.steering.msg.scmd = between(-5.0, 5.0);
      b.steering.msg.svel_degps = between(2.0, 500.0);
      b.steering.msg.clear = chance(0.2);
      b.steering.msg.ignore = chance(0.1);
      b.steering.msg.quiet = chance(0.1);
    }
    if (chance(0.05)) {
      b.brake.msg = brake_torque_cmd(between(0.0, 4000.0), chance(0.9));
      b.brake.msg.clear = chance(0.2);
    }
    if (chance(0.05)) {
      b.throttle.msg = throttle_percent_cmd(between(0.0, 0.5), chance(0.9));
      b.throttle.msg.clear = chance(0.2);
    }
    if (chance(0.02)) b.steering.active = !b.steering.active;
    if (chance(0.02)) {
      dbw::GearCmd gc;
      gc.gcmd = static_cast<dbw::Gear>(rng() % 6);
      gc.clear = chance(0.3);
      b.send(gc);
    }
    b.run_until(t + 20 * kMs);

    const Truth& tr = b.car.truth();
    ASSERT_TRUE(finite(tr)) << "t = " << tr.t_ns;
    ASSERT_LE(std::abs(tr.steering_wheel_angle_deg), max_angle);
    ASSERT_LE(std::abs(tr.steering_wheel_rate_degps), max_rate + 1e-6);
    if (tr.gear == dbw::Gear::kPark) {
      ASSERT_EQ(tr.speed_mps, 0.0) << "t = " << tr.t_ns;
    }
    if (tr.stationary) {
      ASSERT_EQ(tr.speed_mps, 0.0);
    }
    ASSERT_GE(tr.brake_torque_nm, 0.0);
    ASSERT_LE(tr.brake_torque_demand_nm, vehicle_params().max_brake_torque_nm);
    for (const ModuleTruth* m : {&tr.steering, &tr.brake, &tr.throttle}) {
      if (m->enabled) {
        ASSERT_FALSE(m->override_latched);
        ASSERT_FALSE(m->timed_out);
        ASSERT_FALSE(m->flt1 || m->flt2 || m->fltpwr || m->fltcal);
      }
    }
    if (tr.watchdog_fault) {
      ASSERT_FALSE(tr.brake.enabled);
      ASSERT_FALSE(tr.throttle.enabled);
    }
    if (tr.watchdog_braking) {
      ASSERT_GE(tr.brake_torque_demand_nm, 925.0);
    }
  }
  // Every frame the car sent decodes (no corrupt rule on the way out here).
  for (const TimedFrame& fr : b.rec.frames) {
    ASSERT_NE(dbw::find_descriptor(fr.frame.id), nullptr);
  }
  b.rec.all<dbw::SteeringReport>(id::kSteeringReport);
  b.rec.all<dbw::BrakeReport>(id::kBrakeReport);
  b.rec.all<dbw::GearReport>(id::kGearReport);
  b.rec.all<dbw::BrakeInfoReport>(id::kBrakeInfoReport);
  b.rec.all<dbw::License>(id::kLicense);
  EXPECT_EQ(b.car.counters().encode_failures, 0u);
  EXPECT_EQ(b.car.counters().frames_rejected, 0u);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomScenario, ::testing::Range(1u, 17u));

}  // namespace
}  // namespace ulc::sim
