// Seeded randomized properties of the whole controller (ruckig style, next to the exact
// tests): random commands, configs, vehicle states, message ages, faults, overrides, foreign
// senders and timestamps, 100,000+ cycles per seed. Every cycle:
//   - no NaN or infinity anywhere in the outputs;
//   - every command within the limits in force (steering angle <= MAX_ANG <= 550 deg, SVEL =
//     MAX_RATE <= 500 deg/s, steering change <= SVEL dt unless the angle bound itself moved,
//     throttle in [0, 1], brake in [0, max], |ACCEL_REF| and the SPEED_REF slope within
//     LIN_ACCEL / LIN_DECEL);
//   - no enabled actuator command while timed out, overridden, preempted or otherwise not
//     active;
//   - the watchdog COUNT of every message goes up by exactly one per frame sent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "tests/core/fixtures.hpp"
#include "ulc/dbw/codec.hpp"

namespace ulc::core {
namespace {

bool finite_outputs(const Outputs& o) {
  const Diagnostics& diag = o.diag;
  for (double x : {o.steering.scmd, o.steering.svel_degps, o.brake.pcmd, o.throttle.pcmd,
                   o.report.speed_ref_mps, o.report.speed_meas_mps, o.report.accel_ref_mps2,
                   o.report.accel_meas_mps2, o.report.max_ang_deg, o.report.max_rate_degps,
                   diag.time.dt_s, diag.intake.config.lin_accel_mps2, diag.intake.config.lin_decel_mps2, diag.intake.config.lat_accel_mps2, diag.intake.config.ang_accel_radps2,
                   diag.gear.target_mps, diag.speed.speed_error_mps, diag.speed.feedback_mps2, diag.speed.integrator_mps2,
                   diag.grade.grade_accel_mps2, diag.speed.wheel_force_n, diag.speed.drive_torque_nm, diag.speed.drive_torque_max_nm,
                   diag.speed.throttle_fraction, diag.speed.brake_torque_nm, diag.measurements.speed.yaw_rate_radps,
                   diag.steering.curvature_requested_1pm, diag.steering.curvature_max_1pm, diag.steering.curvature_limited_1pm,
                   diag.steering.curvature_ramped_1pm, diag.steering.curvature_feedback_1pm, diag.steering.curvature_cmd_1pm,
                   diag.steering.swa_deg}) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

class Random {
 public:
  explicit Random(std::uint32_t seed) : g_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(g_); }

 private:
  std::mt19937 g_;
};

/// A fresh-ish age: usually well inside every limit, sometimes beyond, rarely never.
double age(Random& r, double limit_s) {
  if (r.chance(0.9)) return r.uniform(0.0, 0.5 * limit_s);
  if (r.chance(0.1)) return kNeverReceived;
  return r.uniform(0.0, 3.0 * limit_s);
}

void run_properties(std::uint32_t seed, int cycles) {
  const params::VehicleParams vehicle = test::pacifica();
  const params::ControllerParams params = test::shipped();
  const params::TimeoutParams& t = params.timeouts;
  Controller ulc(vehicle, params);
  Random r(seed);

  Inputs in = test::healthy(0.0, 0.0);
  double speed = 0.0;
  std::int64_t now_ns = 1'000'000'000;
  bool have_prev = false;
  Outputs prev;
  // The COUNT each of 0x064, 0x060, 0x062 must carry next: its last + 1, or, after a step in
  // which it was silent with another sender's frame fresh on the id, that frame's COUNT + 1.
  std::uint8_t next_count[3] = {0, 0, 0};
  double last_enabled_swa = 0.0;
  bool last_steer_enabled = false;
  int enabled_steps = 0;
  int preempted_steps = 0;
  int overridden_steps = 0;

  for (int k = 0; k < cycles; ++k) {
    // --- A new random world, changing a little each cycle and a lot now and then.
    if (r.chance(0.02)) in.command.msg.lin_vel_mps = r.uniform(-10.0, 50.0);
    if (r.chance(0.02)) {
      in.command.msg.curv = r.chance(0.3);
      in.command.msg.yaw_cmd = in.command.msg.curv ? r.uniform(-0.2, 0.2) : r.uniform(-1.0, 1.0);
    }
    if (r.chance(0.01)) in.command.msg.steer = r.chance(0.9);
    if (r.chance(0.01)) in.command.msg.pedals = r.chance(0.9);
    if (r.chance(0.01)) in.command.msg.shift = r.chance(0.5);
    if (r.chance(0.01)) in.command.msg.park = r.chance(0.5);
    in.command.msg.clear = r.chance(0.01);
    if (r.chance(0.97)) ++in.command.count;
    in.command.age_s = age(r, t.command_s);
    if (r.chance(0.01)) {
      in.config.msg = {r.chance(0.2) ? 0.0 : r.uniform(0.0, 6.375), r.chance(0.2) ? 0.0 : r.uniform(0.0, 6.375),
                       r.chance(0.2) ? 0.0 : r.uniform(0.0, 12.75), r.chance(0.2) ? 0.0 : r.uniform(0.0, 5.1)};
    }
    in.config.age_s = age(r, t.config_s);

    speed = std::clamp(speed + r.uniform(-0.15, 0.15), -8.0, 45.0);
    if (r.chance(0.002)) speed = 0.0;
    const double yaw_rate = r.uniform(-0.5, 0.5);
    const double w = speed / vehicle.wheel_radius_m;
    const double dw = yaw_rate * vehicle.track_width_m / 2.0 / vehicle.wheel_radius_m;
    in.wheel_speed.msg = {w - dw, w + dw, w - dw, w + dw};
    in.wheel_speed.age_s = age(r, t.wheel_speed_s);
    in.steering.msg.speed_kph = std::fabs(speed) * 3.6;
    in.steering.msg.angle_deg = r.uniform(-550.0, 550.0);
    in.steering.age_s = age(r, t.steering_report_s);
    in.brake_info.msg.brktrqa_nm = r.uniform(0.0, 3000.0);
    in.brake_info.age_s = age(r, t.brake_info_s);
    in.throttle_info.msg.axltrq_nm = r.uniform(-500.0, 4000.0);
    in.throttle_info.age_s = age(r, t.throttle_info_s);
    in.brake.age_s = age(r, t.brake_report_s);
    in.throttle.age_s = age(r, t.throttle_report_s);
    in.gear.age_s = age(r, t.gear_report_s);
    if (r.chance(0.005)) {
      const dbw::Gear gears[] = {dbw::Gear::kPark, dbw::Gear::kReverse, dbw::Gear::kNeutral,
                                 dbw::Gear::kDrive, dbw::Gear::kLow};
      in.gear.msg.state = gears[r.pick(5)];
    }
    in.steering.msg.override = r.chance(0.002);
    in.brake.msg.override = r.chance(0.001);
    in.throttle.msg.override = r.chance(0.001);
    in.gear.msg.override = r.chance(0.0005);
    in.steering.msg.flt1 = r.chance(0.002);
    in.steering.msg.tmout = r.chance(0.01);
    in.brake.msg.fltpwr = r.chance(0.001);
    in.throttle.msg.flt2 = r.chance(0.001);
    in.gear.msg.fltbus = r.chance(0.001);
    for (auto* f : {&in.foreign.steering.age_s, &in.foreign.brake.age_s, &in.foreign.throttle.age_s}) {
      if (r.chance(0.005)) *f = r.uniform(0.0, 0.3);
      else if (r.chance(0.05)) *f = kNeverReceived;
    }
    in.foreign.steering.msg.en = r.chance(0.5);
    in.foreign.brake.msg.en = r.chance(0.5);
    in.foreign.throttle.msg.en = r.chance(0.5);
    in.foreign.steering.msg.count = static_cast<std::uint8_t>(r.pick(256));
    in.foreign.brake.msg.count = static_cast<std::uint8_t>(r.pick(256));
    in.foreign.throttle.msg.count = static_cast<std::uint8_t>(r.pick(256));

    // --- Time: mostly 20 ms, sometimes jittered, repeated, backwards or a gap.
    const int tk = r.pick(1000);
    if (tk < 950) now_ns += 20'000'000;
    else if (tk < 980) now_ns += static_cast<std::int64_t>(r.uniform(1e6, 9e7));
    else if (tk < 990) now_ns += 0;
    else if (tk < 995) now_ns -= 5'000'000;
    else now_ns += 500'000'000;

    const Outputs o = ulc.step(in, now_ns);
    const Diagnostics& diag = o.diag;
    SCOPED_TRACE("seed " + std::to_string(seed) + " cycle " + std::to_string(k));

    // --- No NaN.
    ASSERT_TRUE(finite_outputs(o));

    // --- Within the limits in force.
    ASSERT_LE(o.report.max_ang_deg, vehicle.max_steering_wheel_angle_deg);
    ASSERT_LE(o.report.max_rate_degps, kSteeringRateCap_degps);
    ASSERT_GE(o.report.max_rate_degps, 0.0);
    ASSERT_GE(diag.intake.config.lin_accel_mps2, 0.3);
    ASSERT_LE(diag.intake.config.lin_accel_mps2, 3.0);
    ASSERT_GE(diag.intake.config.lin_decel_mps2, 0.3);
    ASSERT_LE(diag.intake.config.lin_decel_mps2, 6.0);
    ASSERT_GE(diag.intake.config.lat_accel_mps2, 1.0);
    ASSERT_LE(diag.intake.config.lat_accel_mps2, 12.75);
    ASSERT_GE(diag.intake.config.ang_accel_radps2, 0.5);
    ASSERT_LE(diag.intake.config.ang_accel_radps2, 5.1);
    ASSERT_GE(diag.intake.lin_vel_mps, -7.0);
    ASSERT_LE(diag.intake.lin_vel_mps, 45.0);
    ASSERT_LE(std::fabs(o.report.accel_ref_mps2),
              std::max(diag.intake.config.lin_accel_mps2, diag.intake.config.lin_decel_mps2) + 1e-9);
    if (o.send_steering && o.steering.en) {
      ASSERT_EQ(o.steering.cmd_type, dbw::SteerCmdType::kAngle);
      ASSERT_LE(std::fabs(o.steering.scmd), o.report.max_ang_deg + 1e-9);
      ASSERT_LE(o.steering.svel_degps, o.report.max_rate_degps);
      // On the wire too: 0x078's MAX_ANG and MAX_RATE (5 deg and 8 deg/s steps) never below
      // the SCMD (0.1 deg) and SVEL (2 deg/s) of the 0x064 sent with them.
      CanFrame report_frame;
      CanFrame steering_frame;
      ASSERT_TRUE(dbw::encode(o.report, report_frame).ok());
      ASSERT_TRUE(dbw::encode(o.steering, steering_frame).ok());
      dbw::UlcReport wire_report;
      dbw::SteeringCmd wire_steering;
      ASSERT_TRUE(dbw::decode(report_frame, wire_report).ok());
      ASSERT_TRUE(dbw::decode(steering_frame, wire_steering).ok());
      ASSERT_LE(std::fabs(wire_steering.scmd), wire_report.max_ang_deg);
      ASSERT_LE(wire_steering.svel_degps, wire_report.max_rate_degps);
      const bool bound_moved = diag.limits[Limit::kCurvatureLatAccel] || diag.limits[Limit::kSteeringAngleCap];
      // From the last command, or from the measured angle on engagement: no step.
      const double from = last_steer_enabled ? last_enabled_swa
                                             : std::clamp(in.steering.msg.angle_deg, -550.0, 550.0);
      if (!bound_moved && (diag.time.step == TimeStep::kNominal || !last_steer_enabled)) {
        ASSERT_LE(std::fabs(o.steering.scmd - from), o.steering.svel_degps * diag.time.dt_s + 1e-9);
      }
    }
    if (o.send_throttle) {
      ASSERT_GE(o.throttle.pcmd, 0.0);
      ASSERT_LE(o.throttle.pcmd, 1.0);
      ASSERT_EQ(o.throttle.cmd_type, dbw::ThrottleCmdType::kPercent);
    }
    if (o.send_brake) {
      ASSERT_GE(o.brake.pcmd, 0.0);
      ASSERT_LE(o.brake.pcmd, vehicle.max_brake_torque_nm);
      ASSERT_EQ(o.brake.cmd_type, dbw::BrakeCmdType::kTorque);
    }
    if (have_prev && prev.diag.supervisor.pedals.active && diag.supervisor.pedals.active && prev.diag.reference.mode == TrackingMode::kTight &&
        diag.reference.mode == TrackingMode::kTight && diag.time.step == TimeStep::kNominal) {
      const double a_max = std::max({diag.intake.config.lin_accel_mps2, diag.intake.config.lin_decel_mps2, prev.diag.intake.config.lin_accel_mps2,
                                     prev.diag.intake.config.lin_decel_mps2});
      const double settle = params.speed_reference.jerk_mps3 * diag.time.dt_s * diag.time.dt_s;
      ASSERT_LE(std::fabs(diag.reference.speed_mps - prev.diag.reference.speed_mps), a_max * diag.time.dt_s + settle + 1e-9);
    }

    // --- No enabled command unless the axis is active, and never when timed out, overridden
    //     or preempted.
    const bool steer_on = o.send_steering && o.steering.en;
    const bool pedals_on = (o.send_brake && o.brake.en) || (o.send_throttle && o.throttle.en);
    ASSERT_EQ(steer_on, diag.supervisor.steering.active);
    ASSERT_EQ(pedals_on, diag.supervisor.pedals.active);
    ASSERT_EQ(o.report.steer, steer_on);
    ASSERT_EQ(o.report.pedals, pedals_on);
    if (o.report.tmout || o.report.override) {
      ASSERT_FALSE(steer_on || pedals_on || (o.send_gear && o.gear.gcmd != dbw::Gear::kNone));
    }
    if (diag.supervisor.steering_preempted || o.report.pre_st) {
      ASSERT_FALSE(o.send_steering);
    }
    if (diag.supervisor.pedals_preempted || o.report.pre_pd) {
      ASSERT_FALSE(pedals_on);
    }
    // Only the id another sender uses falls silent; the other pedal keeps its stream (EN=0).
    if (diag.supervisor.brake_preempted) {
      ASSERT_FALSE(o.send_brake);
    }
    if (diag.supervisor.throttle_preempted) {
      ASSERT_FALSE(o.send_throttle);
    }
    if (o.send_gear && o.gear.gcmd != dbw::Gear::kNone) {
      ASSERT_TRUE(diag.supervisor.shift.active);
      ASSERT_EQ(diag.speed.state, LonState::kHolding);
    }

    // --- COUNT: +1 per frame sent, per message, continuing another sender's sequence.
    const bool sent[3] = {o.send_steering, o.send_brake, o.send_throttle};
    const std::uint8_t count[3] = {o.steering.count, o.brake.count, o.throttle.count};
    const Stamped<dbw::SteeringCmd>& fs = in.foreign.steering;
    const double foreign_age[3] = {fs.age_s, in.foreign.brake.age_s, in.foreign.throttle.age_s};
    const std::uint8_t foreign_count[3] = {fs.msg.count, in.foreign.brake.msg.count, in.foreign.throttle.msg.count};
    for (int m = 0; m < 3; ++m) {
      if (sent[m]) {
        ASSERT_EQ(count[m], next_count[m]) << "message " << m;
        next_count[m] = static_cast<std::uint8_t>(count[m] + 1);
      } else if (foreign_age[m] >= 0.0 && foreign_age[m] <= t.foreign_command_s) {
        next_count[m] = static_cast<std::uint8_t>(foreign_count[m] + 1);
      }
    }

    enabled_steps += steer_on && pedals_on;
    preempted_steps += o.report.pre_st || o.report.pre_pd;
    overridden_steps += o.report.override;
    last_steer_enabled = steer_on;
    last_enabled_swa = o.steering.scmd;
    prev = o;
    have_prev = true;
  }
  // The random world must have visited the interesting states, or the test proves little.
  EXPECT_GT(enabled_steps, cycles / 20);
  EXPECT_GT(preempted_steps, 100);
  EXPECT_GT(overridden_steps, 100);
}

TEST(ControllerProperties, HoldForAHundredThousandRandomCyclesSeed1) { run_properties(1, 100'000); }
TEST(ControllerProperties, HoldForAHundredThousandRandomCyclesSeed2) { run_properties(2, 100'000); }
TEST(ControllerProperties, HoldForAHundredThousandRandomCyclesSeed3) { run_properties(3, 100'000); }

}  // namespace
}  // namespace ulc::core
