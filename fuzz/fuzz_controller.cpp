// Fuzzes Controller::step over random input sequences. Each step of the input says how far time
// moves (nominal, repeated, backwards, a gap or any amount) and, for every message the
// controller reads, whether a new frame arrived (its payload decoded by the dbw codec, so only
// what the wire can say) or the message stopped. Some steps also overwrite one number with any
// double at all, as a library caller could pass. After every step the outputs must hold:
//   - every number in the commands, the report and the diagnostics is finite;
//   - brake and throttle are never both pushing (both enabled with a non-zero command), but in
//     the launch handover, where the hold may be at most the hold torque (output_guard.hpp);
//   - every command is within its bound: brake torque in [0, max_brake_torque_nm], throttle
//     in [0, 1], |steering-wheel angle| <= max_steering_wheel_angle_deg, SVEL in [2, 500] deg/s;
//   - nothing is enabled while TMOUT or OVERRIDE forbid it, and no preempted axis is enabled;
//   - the OutputEncoder refuses no command frame the step produced.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/params/load.hpp"

namespace {

using namespace ulc;

constexpr std::int64_t kPeriodNs = 20'000'000;
constexpr int kMaxSteps = 400;

[[noreturn]] void fail(const char* what, int step) {
  std::fprintf(stderr, "invariant broken at step %d: %s\n", step, what);
  std::abort();
}

/// A new frame of Msg from 8 fuzzed bytes, or the previous value when the codec refuses it.
template <class Msg>
void arrive_or_age(FuzzedDataProvider& in, core::Stamped<Msg>& s, double dt_s) {
  const std::uint8_t what = in.ConsumeIntegral<std::uint8_t>();
  if (what < 64) {  // a new frame
    const dbw::MessageDescriptor& d = dbw::descriptor_of<Msg>();
    CanFrame f;
    f.id = d.id;
    f.len = d.length;
    for (std::size_t i = 0; i < d.length; ++i) f.data[i] = in.ConsumeIntegral<std::uint8_t>();
    Msg m;
    if (dbw::decode(f, m).ok()) {
      s.msg = m;
      s.age_s = static_cast<double>(what % 21) * 1e-3;  // 0..20 ms old
      ++s.count;
      return;
    }
  } else if (what == 255) {  // never (again) received
    s.age_s = core::kNeverReceived;
    return;
  }
  if (dt_s > 0.0) s.age_s += dt_s;
}

/// The numbers a library caller fills in: one may be overwritten with any double.
double* number(core::Inputs& in, std::uint8_t which) {
  switch (which % 16) {
    case 0: return &in.command.msg.lin_vel_mps;
    case 1: return &in.command.msg.yaw_cmd;
    case 2: return &in.config.msg.lin_accel_mps2;
    case 3: return &in.config.msg.lin_decel_mps2;
    case 4: return &in.config.msg.lat_accel_mps2;
    case 5: return &in.config.msg.ang_accel_radps2;
    case 6: return &in.steering.msg.angle_deg;
    case 7: return &in.steering.msg.speed_kph;
    case 8: return &in.wheel_speed.msg.fl_radps;
    case 9: return &in.wheel_speed.msg.rl_radps;
    case 10: return &in.wheel_speed.msg.rr_radps;
    case 11: return &in.brake_info.msg.brktrqa_nm;
    case 12: return &in.brake_info.msg.brkprsr_bar;
    case 13: return &in.throttle_info.msg.axltrq_nm;
    case 14: return &in.brake.msg.pi;
    default: return &in.command.age_s;
  }
}

void check(const core::Outputs& out, const core::Controller& c, const bridge::CycleFrames& frames,
           std::uint64_t refused_before, std::uint64_t refused_after, int step) {
  const params::VehicleParams& v = c.vehicle();
  const core::Diagnostics& d = out.diag;
  const double numbers[] = {
      out.steering.scmd, out.steering.svel_degps, out.brake.pcmd, out.throttle.pcmd,
      out.report.speed_ref_mps, out.report.speed_meas_mps, out.report.accel_ref_mps2,
      out.report.accel_meas_mps2, out.report.max_ang_deg, out.report.max_rate_degps,
      d.time.dt_s, d.intake.config.lin_accel_mps2, d.intake.config.lin_decel_mps2, d.intake.config.lat_accel_mps2, d.intake.config.ang_accel_radps2,
      d.intake.lin_vel_mps, d.gear.target_mps, d.reference.speed_mps, d.reference.accel_mps2, d.measurements.speed.speed_mps,
      d.measurements.speed.accel_mps2, d.speed.speed_error_mps, d.speed.feedback_mps2, d.speed.integrator_mps2,
      d.grade.grade_accel_mps2, d.speed.wheel_force_n, d.speed.drive_torque_nm, d.speed.drive_torque_max_nm,
      d.speed.throttle_fraction, d.speed.brake_torque_nm, d.measurements.speed.yaw_rate_radps, d.steering.curvature_requested_1pm,
      d.steering.curvature_max_1pm, d.steering.curvature_limited_1pm, d.steering.curvature_ramped_1pm,
      d.steering.curvature_feedback_1pm, d.steering.curvature_cmd_1pm, d.steering.swa_deg, d.steering.max_ang_deg,
      d.steering.max_rate_degps};
  for (const double x : numbers) {
    if (!std::isfinite(x)) fail("every output number is finite", step);
  }
  const bool steer_en = out.send_steering && out.steering.en;
  const bool brake_en = out.send_brake && out.brake.en;
  const bool throttle_en = out.send_throttle && out.throttle.en;
  // Both pedals push only in the launch handover, the hold at most the hold torque
  // (ulc/core/output_guard.hpp, "pedals").
  if (brake_en && throttle_en && out.brake.pcmd > 0.0 && out.throttle.pcmd > 0.0 &&
      (d.speed.state != core::LonState::kLaunching ||
       out.brake.pcmd > c.params().standstill.hold_brake_torque_nm)) {
    fail("brake and throttle never both push, but in the launch handover up to the hold torque", step);
  }
  if (out.send_brake && (out.brake.pcmd < 0.0 || out.brake.pcmd > v.max_brake_torque_nm)) {
    fail("brake torque within [0, max_brake_torque_nm]", step);
  }
  if (out.send_throttle && (out.throttle.pcmd < 0.0 || out.throttle.pcmd > 1.0)) {
    fail("throttle within [0, 1]", step);
  }
  if (out.send_steering) {
    if (std::fabs(out.steering.scmd) > v.max_steering_wheel_angle_deg) {
      fail("|steering-wheel angle| <= max_steering_wheel_angle_deg", step);
    }
    if (out.steering.svel_degps < 2.0 || out.steering.svel_degps > 500.0) {
      fail("SVEL within [2, 500] deg/s", step);
    }
  }
  const bool any_en = steer_en || brake_en || throttle_en;
  if (!d.supervisor.command_fresh && any_en) fail("nothing enabled while TMOUT", step);
  if (d.supervisor.override_latched && any_en) fail("nothing enabled while OVERRIDE", step);
  if (d.supervisor.steering_preempted && steer_en) fail("steering not enabled while preempted", step);
  if (d.supervisor.pedals_preempted && (brake_en || throttle_en)) {
    fail("pedals not enabled while preempted", step);
  }
  if (out.report.tmout != !d.supervisor.command_fresh) fail("the report's TMOUT is the supervisor's", step);
  if (refused_after != refused_before) fail("the encoder refuses no frame of the step", step);
  if (frames.count == 0) fail("the report goes out every step", step);
}

core::Controller& controller() {
  static const std::unique_ptr<core::Controller> c = [] {
    const std::string dir = std::string(ULC_SOURCE_DIR) + "/params/";
    return std::make_unique<core::Controller>(params::load_vehicle_file(dir + "pacifica.yaml"),
                                              params::load_controller_file(dir + "controller.yaml"));
  }();
  return *c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  core::Controller& c = controller();
  c.reset();
  bridge::OutputEncoder encoder;
  FuzzedDataProvider in(data, size);
  core::Inputs inputs;
  std::int64_t now_ns = 1'000'000'000;
  for (int step = 0; step < kMaxSteps && in.remaining_bytes() > 0; ++step) {
    const std::uint8_t time = in.ConsumeIntegral<std::uint8_t>();
    std::int64_t dt_ns = kPeriodNs;
    if (time >= 240) {
      switch (time) {
        case 240: dt_ns = 0; break;                       // repeated
        case 241: dt_ns = -kPeriodNs; break;              // backwards
        case 242: dt_ns = 5'000'000'000; break;           // a 5 s gap
        case 243: dt_ns = -3'600'000'000'000; break;      // an hour back
        default: dt_ns = in.ConsumeIntegralInRange<std::int64_t>(-kPeriodNs, 10 * kPeriodNs);
      }
    }
    now_ns += dt_ns;
    const double dt_s = static_cast<double>(dt_ns) * 1e-9;
    arrive_or_age(in, inputs.command, dt_s);
    arrive_or_age(in, inputs.config, dt_s);
    arrive_or_age(in, inputs.steering, dt_s);
    arrive_or_age(in, inputs.wheel_speed, dt_s);
    arrive_or_age(in, inputs.brake_info, dt_s);
    arrive_or_age(in, inputs.throttle_info, dt_s);
    arrive_or_age(in, inputs.brake, dt_s);
    arrive_or_age(in, inputs.throttle, dt_s);
    arrive_or_age(in, inputs.gear, dt_s);
    arrive_or_age(in, inputs.foreign.steering, dt_s);
    arrive_or_age(in, inputs.foreign.brake, dt_s);
    arrive_or_age(in, inputs.foreign.throttle, dt_s);
    const std::uint8_t raw = in.ConsumeIntegral<std::uint8_t>();
    if (raw >= 248) {  // a library caller's number: any bit pattern at all
      const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      std::memcpy(number(inputs, raw), &bits, sizeof bits);
    }
    const core::Outputs out = c.step(inputs, now_ns);
    const std::uint64_t refused_before = encoder.counters().refused;
    const bridge::CycleFrames frames = encoder.encode(out);
    check(out, c, frames, refused_before, encoder.counters().refused, step);
  }
  return 0;
}
