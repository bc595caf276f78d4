#pragma once
// A telemetry message with a distinct value in every field, for round-trip tests.

#include <cstdint>
#include <limits>

#include "ulc_lcm/telemetry_t.hpp"

namespace ulc::test {

inline ulc_lcm::telemetry_t sample_telemetry(std::int64_t cycle) {
  ulc_lcm::telemetry_t m{};
  m.utime = 1'000'000 + cycle * 20'000;
  m.cycle = cycle;
  m.command.cmd_age_s = 0.012;
  m.command.cmd_frames = cycle + 1;
  m.command.lin_vel_mps = 12.5;
  m.command.yaw_cmd = -0.125;
  m.command.steer = true;
  m.command.pedals = true;
  m.command.cfg_age_s = std::numeric_limits<double>::infinity();
  m.limits.lat_accel_mps2 = 4.0;
  m.limits.max_ang_deg = 185.0;
  m.references.speed_ref_mps = 11.75;
  m.references.curvature_cmd_1pm = 0.01;
  m.measurements.speed_mps = 11.5;
  m.measurements.gear = "drive";
  m.outputs.steering_sent = true;
  m.outputs.steering_scmd_deg = -42.5;
  m.outputs.steering_count = static_cast<std::int16_t>(cycle & 0xFF);
  m.outputs.gear_cmd = "none";
  m.modes.tracking = "tight";
  m.modes.steering_reason = "active";
  m.modes.pedals_reason = "stale wheel speed 0x06A";
  m.diagnostics.n_limits = 2;
  m.diagnostics.limit_name = {"LIN_ACCEL saturated", "curvature LAT_ACCEL limit"};
  m.diagnostics.limit_acted = {1, 0};
  m.diagnostics.limit_cycles = {cycle, 3};
  m.diagnostics.time_step = "nominal";
  m.timing.period_ns = 20'000'123;
  m.timing.step_ns = 4'321;
  m.bus.frames_received = 4'500 * cycle;
  m.bus.frames_rejected = 1;
  return m;
}

}  // namespace ulc::test
