#include "apps/ulc_node/telemetry_builder.hpp"

#include <string>

#include "ulc/version.hpp"

namespace ulc::node {

namespace {

constexpr std::size_t kTextCapacity = 64;  // longer than every to_string() text

const char* gear_name(dbw::Gear g) {
  switch (g) {
    case dbw::Gear::kNone: return "none";
    case dbw::Gear::kPark: return "park";
    case dbw::Gear::kReverse: return "reverse";
    case dbw::Gear::kNeutral: return "neutral";
    case dbw::Gear::kDrive: return "drive";
    case dbw::Gear::kLow: return "low";
  }
  return "undefined";
}

void reserve(std::string& s) { s.reserve(kTextCapacity); }

/// LCM's `boolean` is an int8_t in C++: 1 for true, 0 for false.
constexpr std::int8_t lcm_bool(bool b) { return b ? 1 : 0; }

}  // namespace

TelemetryBuilder::TelemetryBuilder() {
  msg_.ulc_version = ULC_VERSION;
  auto& d = msg_.diagnostics;
  d.n_limits = static_cast<std::int16_t>(core::kLimitCount);
  d.limit_name.resize(core::kLimitCount);
  d.limit_acted.resize(core::kLimitCount);
  d.limit_cycles.resize(core::kLimitCount);
  for (std::size_t i = 0; i < core::kLimitCount; ++i) {
    d.limit_name[i] = core::to_string(static_cast<core::Limit>(i));
  }
  for (std::string* s : {&msg_.command.source, &msg_.measurements.gear,
                         &msg_.speed_control.lon_state, &msg_.outputs.gear_cmd,
                         &msg_.modes.steering_reason, &msg_.modes.pedals_reason,
                         &msg_.modes.shift_reason, &msg_.modes.tracking, &msg_.modes.loose_reason,
                         &msg_.modes.gear_target, &d.time_step}) {
    reserve(*s);
  }
}

const ulc_lcm::telemetry_t& TelemetryBuilder::build(std::int64_t now_ns, std::int64_t cycle,
                                                    const core::Inputs& in,
                                                    const core::Outputs& out,
                                                    const CycleTiming& timing,
                                                    const BusCounts& bus,
                                                    const CommandCounts& commands) noexcept {
  const core::Diagnostics& dg = out.diag;
  ulc_lcm::telemetry_t& m = msg_;
  m.utime = now_ns / 1000;
  m.cycle = cycle;

  auto& c = m.command;
  c.source = to_string(commands.source);
  c.cmd_age_s = in.command.age_s;
  c.cmd_frames = in.command.count;
  c.lin_vel_mps = in.command.msg.lin_vel_mps;
  c.yaw_cmd = in.command.msg.yaw_cmd;
  c.curv = lcm_bool(in.command.msg.curv);
  c.park = lcm_bool(in.command.msg.park);
  c.shift = lcm_bool(in.command.msg.shift);
  c.steer = lcm_bool(in.command.msg.steer);
  c.pedals = lcm_bool(in.command.msg.pedals);
  c.clear = lcm_bool(in.command.msg.clear);
  c.cfg_age_s = in.config.age_s;
  c.cfg_frames = in.config.count;
  c.cfg_lin_accel_mps2 = in.config.msg.lin_accel_mps2;
  c.cfg_lin_decel_mps2 = in.config.msg.lin_decel_mps2;
  c.cfg_lat_accel_mps2 = in.config.msg.lat_accel_mps2;
  c.cfg_ang_accel_radps2 = in.config.msg.ang_accel_radps2;
  c.can_cmd_ignored = static_cast<std::int64_t>(commands.can_cmd_ignored);
  c.can_cfg_ignored = static_cast<std::int64_t>(commands.can_cfg_ignored);
  c.lcm_cmd_received = static_cast<std::int64_t>(commands.lcm_cmd.received);
  c.lcm_cmd_rejected = static_cast<std::int64_t>(commands.lcm_cmd.rejected);
  c.lcm_cmd_ignored = static_cast<std::int64_t>(commands.lcm_cmd.ignored);
  c.lcm_cfg_received = static_cast<std::int64_t>(commands.lcm_cfg.received);
  c.lcm_cfg_rejected = static_cast<std::int64_t>(commands.lcm_cfg.rejected);
  c.lcm_cfg_ignored = static_cast<std::int64_t>(commands.lcm_cfg.ignored);

  auto& l = m.limits;
  l.lin_accel_mps2 = dg.intake.config.lin_accel_mps2;
  l.lin_decel_mps2 = dg.intake.config.lin_decel_mps2;
  l.lat_accel_mps2 = dg.intake.config.lat_accel_mps2;
  l.ang_accel_radps2 = dg.intake.config.ang_accel_radps2;
  l.curvature_max_1pm = dg.steering.curvature_max_1pm;
  l.max_ang_deg = dg.steering.max_ang_deg;
  l.max_rate_degps = dg.steering.max_rate_degps;

  auto& r = m.references;
  r.lin_vel_mps = dg.intake.lin_vel_mps;
  r.speed_target_mps = dg.gear.target_mps;
  r.speed_ref_mps = dg.reference.speed_mps;
  r.accel_ref_mps2 = dg.reference.accel_mps2;
  r.curvature_requested_1pm = dg.steering.curvature_requested_1pm;
  r.curvature_limited_1pm = dg.steering.curvature_limited_1pm;
  r.curvature_ramped_1pm = dg.steering.curvature_ramped_1pm;
  r.curvature_feedback_1pm = dg.steering.curvature_feedback_1pm;
  r.curvature_cmd_1pm = dg.steering.curvature_cmd_1pm;
  r.steering_wheel_angle_deg = dg.steering.swa_deg;

  auto& ms = m.measurements;
  ms.speed_mps = dg.measurements.speed.speed_mps;
  ms.accel_mps2 = dg.measurements.speed.accel_mps2;
  ms.yaw_rate_radps = dg.measurements.speed.yaw_rate_radps;
  ms.steering_wheel_angle_deg = in.steering.msg.angle_deg;
  ms.steering_column_torque_nm = in.steering.msg.torque_nm;
  ms.wheel_speed_fl_radps = in.wheel_speed.msg.fl_radps;
  ms.wheel_speed_fr_radps = in.wheel_speed.msg.fr_radps;
  ms.wheel_speed_rl_radps = in.wheel_speed.msg.rl_radps;
  ms.wheel_speed_rr_radps = in.wheel_speed.msg.rr_radps;
  ms.gear = gear_name(dg.measurements.gear);
  ms.steering_enabled = lcm_bool(in.steering.msg.en);
  ms.brake_enabled = lcm_bool(in.brake.msg.enabled);
  ms.throttle_enabled = lcm_bool(in.throttle.msg.enabled);
  ms.steering_override = lcm_bool(in.steering.msg.override);
  ms.brake_override = lcm_bool(in.brake.msg.override);
  ms.throttle_override = lcm_bool(in.throttle.msg.override);
  ms.gear_override = lcm_bool(in.gear.msg.override);
  ms.steering_report_age_s = in.steering.age_s;
  ms.wheel_speed_age_s = in.wheel_speed.age_s;
  ms.brake_info_age_s = in.brake_info.age_s;
  ms.throttle_info_age_s = in.throttle_info.age_s;
  ms.brake_report_age_s = in.brake.age_s;
  ms.throttle_report_age_s = in.throttle.age_s;
  ms.gear_report_age_s = in.gear.age_s;

  auto& sc = m.speed_control;
  sc.lon_state = core::to_string(dg.speed.state);
  sc.braking = lcm_bool(dg.speed.braking);
  sc.coasting = lcm_bool(dg.speed.coasting);
  sc.speed_error_mps = dg.speed.speed_error_mps;
  sc.accel_feedback_mps2 = dg.speed.feedback_mps2;
  sc.integrator_mps2 = dg.speed.integrator_mps2;
  sc.grade_accel_mps2 = dg.grade.grade_accel_mps2;
  sc.grade_known = lcm_bool(dg.grade.known);
  sc.accel_gain = dg.load.accel_gain;
  sc.accel_gain_sigma = dg.load.gain_sigma;
  sc.accel_gain_applied = dg.load.applied_gain;
  sc.effective_mass_kg = dg.load.mass_kg;
  sc.extra_drag_kgpm = dg.load.extra_drag_kgpm;
  sc.load_learning = lcm_bool(dg.load.learning);
  sc.accel_trim_up_mps2 = dg.speed.accel_trim_up_mps2;
  sc.accel_trim_down_mps2 = dg.speed.accel_trim_down_mps2;
  sc.accel_cut_share = dg.speed.accel_cut_share;
  sc.wheel_force_n = dg.speed.wheel_force_n;
  sc.drive_torque_nm = dg.speed.drive_torque_nm;
  sc.drive_torque_max_nm = dg.speed.drive_torque_max_nm;

  auto& o = m.outputs;
  o.steering_sent = lcm_bool(out.send_steering);
  o.steering_en = lcm_bool(out.steering.en);
  o.steering_scmd_deg = out.steering.scmd;
  o.steering_svel_degps = out.steering.svel_degps;
  o.steering_clear = lcm_bool(out.steering.clear);
  o.steering_count = out.steering.count;
  o.brake_sent = lcm_bool(out.send_brake);
  o.brake_en = lcm_bool(out.brake.en);
  o.brake_torque_nm = out.brake.pcmd;
  o.brake_clear = lcm_bool(out.brake.clear);
  o.brake_count = out.brake.count;
  o.throttle_sent = lcm_bool(out.send_throttle);
  o.throttle_en = lcm_bool(out.throttle.en);
  o.throttle_fraction = out.throttle.pcmd;
  o.throttle_clear = lcm_bool(out.throttle.clear);
  o.throttle_count = out.throttle.count;
  o.gear_sent = lcm_bool(out.send_gear);
  o.gear_cmd = gear_name(out.gear.gcmd);

  const dbw::UlcReport& rep = out.report;
  auto& rp = m.report;
  rp.speed_ref_mps = rep.speed_ref_mps;
  rp.speed_meas_mps = rep.speed_meas_mps;
  rp.accel_ref_mps2 = rep.accel_ref_mps2;
  rp.accel_meas_mps2 = rep.accel_meas_mps2;
  rp.max_ang_deg = rep.max_ang_deg;
  rp.max_rate_degps = rep.max_rate_degps;
  rp.tmout = lcm_bool(rep.tmout);
  rp.pedals = lcm_bool(rep.pedals);
  rp.mode = lcm_bool(rep.mode);
  rp.override = lcm_bool(rep.override);
  rp.steer = lcm_bool(rep.steer);
  rp.curv = lcm_bool(rep.curv);
  rp.pre_st = lcm_bool(rep.pre_st);
  rp.pre_pd = lcm_bool(rep.pre_pd);

  auto& md = m.modes;
  md.steering_active = lcm_bool(dg.supervisor.steering.active);
  md.steering_reason = core::to_string(dg.supervisor.steering.reason);
  md.pedals_active = lcm_bool(dg.supervisor.pedals.active);
  md.pedals_reason = core::to_string(dg.supervisor.pedals.reason);
  md.shift_active = lcm_bool(dg.supervisor.shift.active);
  md.shift_reason = core::to_string(dg.supervisor.shift.reason);
  md.tracking = core::to_string(dg.reference.mode);
  md.loose_reason = core::to_string(dg.reference.loose_reason);
  md.command_timed_out = lcm_bool(!dg.supervisor.command_fresh);
  md.config_timed_out = lcm_bool(!dg.supervisor.config_fresh);
  md.override_latched = lcm_bool(dg.supervisor.override_latched);
  md.clear_forwarded = lcm_bool(dg.supervisor.clear_forward);
  md.steering_preempted = lcm_bool(dg.supervisor.steering_preempted);
  md.pedals_preempted = lcm_bool(dg.supervisor.pedals_preempted);
  md.gear_target = gear_name(dg.gear.pending);

  auto& d = m.diagnostics;
  const core::Counters& k = dg.counters;
  d.dt_s = dg.time.dt_s;
  d.time_step = core::to_string(dg.time.step);
  for (std::size_t i = 0; i < core::kLimitCount; ++i) {
    d.limit_acted[i] = lcm_bool(dg.limits[static_cast<core::Limit>(i)]);
    d.limit_cycles[i] = static_cast<std::int64_t>(k.limits[i]);
  }
  d.command_timeouts = k.command_timeouts;
  d.config_timeouts = k.config_timeouts;
  d.overrides_latched = k.overrides_latched;
  d.overrides_cleared = k.overrides_cleared;
  d.steering_preemptions = k.steering_preemptions;
  d.pedal_preemptions = k.pedal_preemptions;
  d.loose_entries = k.loose_entries;
  d.module_faults = k.module_faults;
  d.stale_reports = k.stale_reports;
  d.invalid_inputs = k.invalid_inputs;
  d.time_anomalies = k.time_anomalies;
  d.shifts_requested = k.shifts_requested;
  d.shifts_completed = k.shifts_completed;
  d.shifts_timed_out = k.shifts_timed_out;

  auto& t = m.timing;
  t.period_ns = timing.period_ns;
  t.lateness_ns = timing.lateness_ns;
  t.step_ns = timing.step_ns;
  t.cycle_ns = timing.cycle_ns;
  t.overruns = timing.overruns;

  auto& b = m.bus;
  b.frames_received = static_cast<std::int64_t>(bus.frames_received);
  b.frames_used = static_cast<std::int64_t>(bus.frames_used);
  b.frames_rejected = static_cast<std::int64_t>(bus.frames_rejected);
  b.frames_sent = static_cast<std::int64_t>(bus.frames_sent);
  b.tx_queue_full = static_cast<std::int64_t>(bus.tx_queue_full);
  b.tx_failed = static_cast<std::int64_t>(bus.tx_failed);
  b.rx_dropped = static_cast<std::int64_t>(bus.rx_dropped);
  b.error_frames = static_cast<std::int64_t>(bus.error_frames);
  return m;
}

}  // namespace ulc::node
