// Property: no input, however strange (+-1e300, DBL_MAX, NaN, inf, denormals, huge or negative
// ages, time jumping to the int64 limits, undefined enum values), makes Controller::step()
// produce a non-finite field, a command beyond its bound, or a frame the codec refuses
// (issue 10, defect 2). Random inputs, fixed seeds: a failure names the seed and the step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"

namespace ulc::core {
namespace {

class Absurd {
 public:
  explicit Absurd(std::uint32_t seed) : rng_(seed) {}

  bool coin(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  /// A value in [lo, hi] most of the time, otherwise one of the absurd ones.
  double value(double lo, double hi) {
    if (!coin(0.15)) return uniform(lo, hi);
    static constexpr double kPool[] = {
        1e300, -1e300, std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(),
        -std::numeric_limits<double>::denorm_min(), 1e-300, -0.0, 1e9, -1e9, 12282.0, 12285.0};
    return kPool[std::uniform_int_distribution<std::size_t>(0, std::size(kPool) - 1)(rng_)];
  }
  /// An age: fresh most of the time, else stale or absurd.
  double age() { return coin(0.8) ? uniform(0.0, 0.04) : value(-1.0, 5.0); }
  std::uint32_t count() { return std::uniform_int_distribution<std::uint32_t>(0, 300)(rng_); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng_)); }

  Inputs inputs() {
    Inputs in;
    dbw::UlcCmd& c = in.command.msg;
    c.lin_vel_mps = value(-10.0, 30.0);
    c.yaw_cmd = value(-0.5, 0.5);
    c.curv = coin(0.2);
    c.steer = coin(0.9);
    c.pedals = coin(0.9);
    c.shift = coin(0.5);
    c.park = coin(0.3);
    c.clear = coin(0.05);
    in.command.age_s = age();
    in.command.count = count();
    dbw::UlcCfg& g = in.config.msg;
    g.lin_accel_mps2 = value(0.0, 4.0);
    g.lin_decel_mps2 = value(0.0, 7.0);
    g.lat_accel_mps2 = value(0.0, 13.0);
    g.ang_accel_radps2 = value(0.0, 6.0);
    in.config.age_s = age();
    in.steering.msg.angle_deg = value(-600.0, 600.0);
    in.steering.msg.speed_kph = value(0.0, 120.0);
    in.steering.msg.torque_nm = value(-8.0, 8.0);
    in.steering.msg.override = coin(0.02);
    in.steering.msg.tmout = coin(0.02);
    in.steering.age_s = age();
    const double w = value(-30.0, 90.0);
    in.wheel_speed.msg = {value(w - 1, w + 1), value(w - 1, w + 1), value(w - 1, w + 1), value(w - 1, w + 1)};
    in.wheel_speed.age_s = age();
    in.brake_info.msg.brktrqa_nm = value(0.0, 12282.0);
    in.brake_info.msg.brktrqa_valid = coin(0.95);
    in.brake_info.msg.statnry = coin(0.3);
    in.brake_info.age_s = age();
    in.throttle_info.msg.axltrq_nm = value(-2000.0, 6000.0);
    in.throttle_info.age_s = age();
    in.brake.msg.override = coin(0.02);
    in.brake.age_s = age();
    in.throttle.age_s = age();
    in.gear.msg.state = coin(0.02) ? static_cast<dbw::Gear>(byte())
                                    : static_cast<dbw::Gear>(std::uniform_int_distribution<int>(0, 5)(rng_));
    in.gear.age_s = age();
    in.foreign.steering.msg.en = coin(0.5);
    in.foreign.steering.msg.count = byte();
    in.foreign.steering.age_s = coin(0.05) ? age() : kNeverReceived;
    in.foreign.brake.msg.en = coin(0.5);
    in.foreign.brake.age_s = coin(0.03) ? age() : kNeverReceived;
    return in;
  }

  std::int64_t next_time(std::int64_t now_ns) {
    if (coin(0.002)) return std::numeric_limits<std::int64_t>::max();
    if (coin(0.002)) return std::numeric_limits<std::int64_t>::min();
    if (coin(0.01)) return std::uniform_int_distribution<std::int64_t>(-(std::int64_t{1} << 62), std::int64_t{1} << 62)(rng_);
    if (now_ns > std::numeric_limits<std::int64_t>::max() - 20'000'000) return 0;
    return now_ns + 20'000'000;
  }

 private:
  std::mt19937 rng_;
};

bool all_finite(const Outputs& o) {
  const Diagnostics& d = o.diag;
  for (double x :
       {o.steering.scmd, o.steering.svel_degps, o.brake.pcmd, o.throttle.pcmd, o.report.speed_ref_mps,
        o.report.speed_meas_mps, o.report.accel_ref_mps2, o.report.accel_meas_mps2, o.report.max_ang_deg,
        o.report.max_rate_degps, d.time.dt_s, d.measurements.speed.speed_mps, d.measurements.speed.accel_mps2,
        d.measurements.speed.yaw_rate_radps, d.measurements.brake_actual_nm, d.intake.lin_vel_mps,
        d.intake.config.lin_accel_mps2, d.intake.config.lin_decel_mps2, d.intake.config.lat_accel_mps2,
        d.intake.config.ang_accel_radps2, d.gear.target_mps, d.grade.grade_accel_mps2, d.reference.speed_mps,
        d.reference.accel_mps2, d.speed.throttle_fraction, d.speed.brake_torque_nm, d.speed.speed_error_mps,
        d.speed.feedback_mps2, d.speed.integrator_mps2, d.speed.wheel_force_n, d.speed.drive_torque_nm,
        d.speed.drive_torque_max_nm, d.steering.curvature_requested_1pm, d.steering.curvature_max_1pm,
        d.steering.curvature_limited_1pm, d.steering.curvature_ramped_1pm, d.steering.curvature_feedback_1pm,
        d.steering.curvature_cmd_1pm, d.steering.swa_deg, d.steering.max_ang_deg, d.steering.max_rate_degps}) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

class AbsurdInputs : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(AbsurdInputs, EveryFieldFiniteEveryCommandBoundedEveryFrameEncodes) {
  const std::string root = ULC_SOURCE_DIR;
  const params::VehicleParams vehicle = params::load_vehicle_file(root + "/params/pacifica.yaml");
  Controller ulc(vehicle, params::load_controller_file(root + "/params/controller.yaml"));
  bridge::OutputEncoder encoder;
  Absurd gen(GetParam());
  std::int64_t now_ns = 1'000'000'000;
  for (int i = 0; i < 40'000; ++i) {
    const Inputs in = gen.inputs();
    now_ns = gen.next_time(now_ns);
    const Outputs o = ulc.step(in, now_ns);
    ASSERT_TRUE(all_finite(o)) << "seed " << GetParam() << " step " << i;
    if (o.send_brake && o.brake.en) {
      ASSERT_GE(o.brake.pcmd, 0.0);
      ASSERT_LE(o.brake.pcmd, vehicle.max_brake_torque_nm) << "seed " << GetParam() << " step " << i;
    }
    if (o.send_throttle && o.throttle.en) {
      ASSERT_GE(o.throttle.pcmd, 0.0);
      ASSERT_LE(o.throttle.pcmd, 1.0);
    }
    if (o.send_brake && o.brake.en && o.send_throttle && o.throttle.en && o.brake.pcmd > 0.0 &&
        o.throttle.pcmd > 0.0) {
      ASSERT_EQ(o.diag.speed.state, LonState::kLaunching) << "seed " << GetParam() << " step " << i;
    }
    if (o.send_steering) {
      ASSERT_LE(std::fabs(o.steering.scmd), vehicle.max_steering_wheel_angle_deg);
      ASSERT_LE(o.steering.svel_degps, vehicle.max_steering_wheel_rate_degps);
    }
    encoder.encode(o);
    const char* field = encoder.counters().last_refused.field;
    ASSERT_EQ(encoder.counters().refused, 0U)
        << "seed " << GetParam() << " step " << i << ": " << (field != nullptr ? field : "?");
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, AbsurdInputs, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace ulc::core
