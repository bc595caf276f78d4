#include "ulc/core/controller.hpp"

#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>

#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/command_intake.hpp"
#include "ulc/core/limits.hpp"
#include "ulc/params/yaml_fields.hpp"

namespace ulc::core {
namespace {

// ---------------------------------------------------------------------------------------------
// Construction-time validation: everything step() divides by or relies on.

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (ok) return;
  std::ostringstream s;
  s << field << " = " << value << " " << rule;
  throw params::ParamError(s.str());
}

void require_positive(const std::string& field, double value) {
  require(std::isfinite(value) && value > 0.0, field, value, "must be a finite number > 0");
}

void require_non_negative(const std::string& field, double value) {
  require(std::isfinite(value) && value >= 0.0, field, value, "must be a finite number >= 0");
}

void validate(const params::VehicleParams& v, const params::ControllerParams& p) {
  require_positive("vehicle.wheelbase_m", v.wheelbase_m);
  require_positive("vehicle.track_width_m", v.track_width_m);
  require_positive("vehicle.steering_ratio", v.steering_ratio);
  require_non_negative("vehicle.understeer_gradient_rad_per_mps2", v.understeer_gradient_rad_per_mps2);
  require_positive("vehicle.max_steering_wheel_angle_deg", v.max_steering_wheel_angle_deg);
  require_positive("vehicle.max_steering_wheel_rate_degps", v.max_steering_wheel_rate_degps);
  require_positive("vehicle.wheel_radius_m", v.wheel_radius_m);
  require_positive("vehicle.mass_kg", v.mass_kg);
  require_non_negative("vehicle.drag_area_m2", v.drag_area_m2);
  require_non_negative("vehicle.rolling_resistance", v.rolling_resistance);
  require_positive("vehicle.max_drive_torque_nm", v.max_drive_torque_nm);
  require_positive("vehicle.max_drive_power_w", v.max_drive_power_w);
  require_positive("vehicle.max_brake_torque_nm", v.max_brake_torque_nm);

  require_positive("controller.timing.period_s", p.timing.period_s);
  require(std::isfinite(p.timing.max_dt_s) && p.timing.max_dt_s >= p.timing.period_s,
          "controller.timing.max_dt_s", p.timing.max_dt_s, "must be >= timing.period_s");
  const params::TimeoutParams& t = p.timeouts;
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"command_s", t.command_s}, {"config_s", t.config_s},
        {"foreign_command_s", t.foreign_command_s}, {"steering_report_s", t.steering_report_s},
        {"wheel_speed_s", t.wheel_speed_s}, {"brake_info_s", t.brake_info_s},
        {"throttle_info_s", t.throttle_info_s}, {"brake_report_s", t.brake_report_s},
        {"throttle_report_s", t.throttle_report_s}, {"gear_report_s", t.gear_report_s},
        {"module_timeout_grace_s", t.module_timeout_grace_s}}) {
    require_positive(std::string("controller.timeouts.") + name, value);
  }

  const params::LinAccelTable& tab = p.defaults.lin_accel;
  require(tab.size >= 1 && tab.size <= params::LinAccelTable::kMaxPoints,
          "controller.defaults.lin_accel_table size", static_cast<double>(tab.size),
          "must be 1 to 16 points");
  for (std::size_t i = 0; i < tab.size; ++i) {
    const std::string at = "controller.defaults.lin_accel_table[" + std::to_string(i) + "]";
    require(std::isfinite(tab.speed_mps[i]) && (i == 0 || tab.speed_mps[i] > tab.speed_mps[i - 1]),
            at + " speed", tab.speed_mps[i], "must increase along the table");
    require(tab.accel_mps2[i] >= spec_range::kLinAccelMin_mps2 &&
                tab.accel_mps2[i] <= spec_range::kLinAccelMax_mps2,
            at + " accel", tab.accel_mps2[i], "is outside [0.3, 3] m/s^2");
  }
  require(config_field(p.defaults.lin_decel_mps2, 0.3, 6.0, 0.0).value == p.defaults.lin_decel_mps2,
          "controller.defaults.lin_decel_mps2", p.defaults.lin_decel_mps2, "is outside [0.3, 6] m/s^2");
  require(config_field(p.defaults.lat_accel_mps2, 1.0, 12.75, 0.0).value == p.defaults.lat_accel_mps2,
          "controller.defaults.lat_accel_mps2", p.defaults.lat_accel_mps2,
          "is outside [1, 12.75] m/s^2");
  require(config_field(p.defaults.ang_accel_radps2, 0.5, 5.1, 0.0).value == p.defaults.ang_accel_radps2,
          "controller.defaults.ang_accel_radps2", p.defaults.ang_accel_radps2,
          "is outside [0.5, 5.1] rad/s^2");

  require_positive("controller.speed_reference.jerk_mps3", p.speed_reference.jerk_mps3);
  require_positive("controller.speed_reference.approach_jerk_mps3", p.speed_reference.approach_jerk_mps3);
  require_positive("controller.tracking.loose_error_mps", p.tracking.loose_error_mps);
  require_non_negative("controller.tracking.tight_hold_s", p.tracking.tight_hold_s);
  require_non_negative("controller.tracking.saturation_s", p.tracking.saturation_s);

  const params::SpeedControlParams& sc = p.speed_control;
  require_non_negative("controller.speed_control.kp_per_s", sc.kp_per_s);
  require_non_negative("controller.speed_control.ki_per_s2", sc.ki_per_s2);
  require_non_negative("controller.speed_control.integral_limit_mps2", sc.integral_limit_mps2);
  require_positive("controller.speed_control.air_density_kgpm3", sc.air_density_kgpm3);
  require_non_negative("controller.speed_control.coast_band_n", sc.coast_band_n);
  require_positive("controller.speed_control.roll_speed_mps", sc.roll_speed_mps);
  require_non_negative("controller.speed_control.accel_filter_s", sc.accel_filter_s);
  require_positive("controller.speed_control.grade_filter_s", sc.grade_filter_s);
  require_positive("controller.speed_control.grade_min_speed_mps", sc.grade_min_speed_mps);
  require_non_negative("controller.speed_control.max_grade", sc.max_grade);

  const params::StandstillParams& ss = p.standstill;
  require_positive("controller.standstill.stop_speed_mps", ss.stop_speed_mps);
  require_positive("controller.standstill.hold_apply_rate_nmps", ss.hold_apply_rate_nmps);
  require_non_negative("controller.standstill.launch_release_s", ss.launch_release_s);
  require_positive("controller.standstill.rollback_speed_mps", ss.rollback_speed_mps);
  // The hold must keep the car on a 10 % grade, with a 20 % margin.
  const double grade_hold_nm =
      v.mass_kg * kGravity_mps2 * std::sin(std::atan(0.10)) * v.wheel_radius_m;
  std::ostringstream rule;
  rule << "is below " << 1.2 * grade_hold_nm << " N-m, 1.2 x the " << grade_hold_nm
       << " N-m that holds " << v.mass_kg << " kg on a 10 % grade";
  require(ss.hold_brake_torque_nm >= 1.2 * grade_hold_nm, "controller.standstill.hold_brake_torque_nm",
          ss.hold_brake_torque_nm, rule.str());
  require(ss.hold_brake_torque_nm <= v.max_brake_torque_nm,
          "controller.standstill.hold_brake_torque_nm", ss.hold_brake_torque_nm,
          "is above vehicle.max_brake_torque_nm");

  require_non_negative("controller.shift.brake_settle_s", p.shift.brake_settle_s);
  require_positive("controller.shift.shift_timeout_s", p.shift.shift_timeout_s);

  const params::SteeringParams& st = p.steering;
  require_positive("controller.steering.yaw_min_speed_mps", st.yaw_min_speed_mps);
  require_non_negative("controller.steering.yaw_feedback_ki_per_s", st.yaw_feedback_ki_per_s);
  require_non_negative("controller.steering.yaw_feedback_limit_1pm", st.yaw_feedback_limit_1pm);
  require_positive("controller.steering.yaw_feedback_min_speed_mps", st.yaw_feedback_min_speed_mps);
  require_non_negative("controller.steering.yaw_feedback_model_lag_s", st.yaw_feedback_model_lag_s);
  require_non_negative("controller.steering.lead_time_s", st.lead_time_s);
  require_non_negative("controller.steering.lat_accel_feedback_per_s", st.lat_accel_feedback_per_s);

  require_non_negative("controller.supervisor.clear_grace_s", p.supervisor.clear_grace_s);
}

const params::VehicleParams& validated(const params::VehicleParams& v,
                                       const params::ControllerParams& p) {
  validate(v, p);
  // Its one call, Controller's member initializer, copies the result while the argument lives.
  return v;  // NOLINT(bugprone-return-const-ref-from-parameter): the line above says why
}

// Builds make()'s result in slot itself: the returned prvalue initializes the object (C++17),
// where `slot = make()` would build a temporary and copy it (~100 instructions a step over
// the stages' results). For the step's result structs: plain data, nothing to destroy.
template <class T, class Make>
void build(T& slot, const Make& make) noexcept {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "a result struct is plain data");
  ::new (static_cast<void*>(&slot)) T(make());
}

bool is_stale(AxisReason r) noexcept {
  return r >= AxisReason::kStaleSteeringReport && r <= AxisReason::kStaleGearReport;
}

bool is_module_fault(AxisReason r) noexcept {
  return r >= AxisReason::kSteeringFault && r <= AxisReason::kThrottleModuleTimeout;
}

// What the grade and the load estimator both read: the car stands (BRAKE_INFO's STATNRY, fresh),
// and the longitudinal model's inputs (wheel speeds, brake and throttle reports) are fresh.
bool reported_stationary(const Inputs& in, const SupervisorResult& sup) noexcept {
  return sup.brake_info_fresh && in.brake_info.msg.statnry;
}

bool model_inputs_valid(const Measurements& meas, const SupervisorResult& sup) noexcept {
  return meas.speed.from_wheels && sup.brake_info_fresh && sup.throttle_info_fresh;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Controller::CommandChannel::Decision Controller::CommandChannel::decide(bool active, bool foreign,
                                                                        bool clear) noexcept {
  if (foreign) return {false, false};
  if (active) {
    started_ = true;
    return {true, true};
  }
  return {started_ || clear, false};
}

Controller::Controller(const params::VehicleParams& vehicle, const params::ControllerParams& params)
    : vehicle_(validated(vehicle, params)),
      params_(params),
      supervisor_(params_),
      estimator_(vehicle_, params_.speed_control),
      grade_(vehicle_, params_.speed_control),
      load_(vehicle_.mass_kg),
      gear_(params_.shift),
      tracking_(params_.tracking),
      speed_(vehicle_, params_),
      steering_(vehicle_, params_.steering),
      guard_bounds_({vehicle_.max_brake_torque_nm, params_.standstill.hold_brake_torque_nm,
              vehicle_.max_steering_wheel_angle_deg, vehicle_.max_steering_wheel_rate_degps}) {}

void Controller::reset() noexcept {
  supervisor_.reset();
  estimator_.reset();
  grade_.reset();
  load_.reset();
  gear_.reset();
  tracking_.reset();
  reference_.reset(0.0, 0.0);
  speed_.reset();
  steering_.engage(0.0, 0.0);
  steering_channel_ = CommandChannel{params_.supervisor.watchdog_counter};
  brake_channel_ = CommandChannel{params_.supervisor.watchdog_counter};
  throttle_channel_ = CommandChannel{params_.supervisor.watchdog_counter};
  s_ = State{};
  out_ = Outputs{};
}

const Outputs& Controller::step(const Inputs& in, std::int64_t now_ns) noexcept {
  Outputs& out = out_;
  Diagnostics& d = out.diag;
  LimitFlags& lim = d.limits;
  lim = LimitFlags{};
  build(d.time, [&] { return advance_time(now_ns); });
  const double dt = d.time.dt_s;
  build(d.supervisor, [&] { return supervisor_.update(in, now_ns, dt); });
  const SupervisorResult& sup = d.supervisor;
  build(d.measurements, [&] { return measure(in, sup, dt); });
  const Engagement engaged = engagement(sup, d.time);
  build(d.intake, [&] { return take_in(in, sup, lim); });
  build(d.gear, [&] { return select_gear(in, sup, d.intake, d.measurements, dt, lim); });
  build(d.grade, [&] { return estimate_grade(in, sup, d.measurements, d.gear, dt, lim); });
  build(d.load, [&] { return estimate_load(in, sup, d.measurements, d.grade, dt); });
  build(d.reference,
        [&] { return track_and_reference(sup, engaged, d.measurements, d.intake, d.gear, dt, lim); });
  build(d.speed, [&] {
    return control_speed(in, sup, engaged, d.measurements, d.intake, d.gear, d.grade, d.load,
                         d.reference, dt, lim);
  });
  build(d.steering,
        [&] { return control_steering(in, sup, engaged, d.measurements, d.intake, d.gear, dt, lim); });
  make_frames(in, d, out);
  build(d.guard, [&] { return guard(d.speed, out, lim); });
  supervisor_.sent(out.send_steering && out.steering.en, out.send_brake && out.brake.en,
                   out.send_throttle && out.throttle.en, now_ns);
  build(out.report, [&] { return make_report(in, d); });
  count(out);
  return out;
}

// --- 1. Time: dt from consecutive now_ns.
StepTiming Controller::advance_time(std::int64_t now_ns) noexcept {
  StepTiming t;
  t.dt_s = params_.timing.period_s;
  if (!s_.have_time) {
    t.step = TimeStep::kFirst;
  } else if (now_ns == s_.last_ns) {
    t.step = TimeStep::kRepeated;
    t.dt_s = 0.0;
  } else if (now_ns < s_.last_ns) {
    t.step = TimeStep::kBackwards;
    t.dt_s = 0.0;
  } else {
    // In uint64: now_ns > last_ns, so the difference fits, even where int64 would overflow.
    t.dt_s = static_cast<double>(static_cast<std::uint64_t>(now_ns) - static_cast<std::uint64_t>(s_.last_ns)) * 1e-9;
    t.step = TimeStep::kNominal;
    if (t.dt_s > params_.timing.max_dt_s) {
      t.step = TimeStep::kGap;
      t.dt_s = params_.timing.period_s;
    }
  }
  s_.have_time = true;
  s_.last_ns = now_ns;
  return t;
}

// --- 3. Measurements: speed, acceleration and yaw rate; the reported gear; BRKTRQA.
Measurements Controller::measure(const Inputs& in, const SupervisorResult& sup, double dt) noexcept {
  Measurements m;
  m.gear = sup.gear_report_fresh ? in.gear.msg.state : dbw::Gear::kNone;
  m.speed = estimator_.update(in.wheel_speed.msg, sup.wheel_speed_fresh, in.steering.msg,
                              sup.steering_report_fresh, m.gear, dt);
  if (sup.brake_info_fresh && in.brake_info.msg.brktrqa_valid) {
    s_.last_brake_actual_nm = in.brake_info.msg.brktrqa_nm;
  }
  m.brake_actual_nm = s_.last_brake_actual_nm;
  return m;
}

Controller::Engagement Controller::engagement(const SupervisorResult& sup,
                                              const StepTiming& time) const noexcept {
  const bool reanchor = time.step == TimeStep::kGap;
  return {sup.steering.active && (!s_.steering_active || reanchor),
          sup.pedals.active && (!s_.pedals_active || reanchor)};
}

// --- 4. Intake: LIN_VEL and the config, saturated and defaulted.
Intake Controller::take_in(const Inputs& in, const SupervisorResult& sup, LimitFlags& lim) const noexcept {
  const Limited lin_vel = sup.command_fresh && sup.command_valid
                              ? saturate_lin_vel(in.command.msg.lin_vel_mps)
                              : Limited{0.0, false};
  lim.set(Limit::kLinVelSaturated, lin_vel.acted);
  Intake r;
  r.lin_vel_mps = lin_vel.value;
  r.config = intake_config(in.config.msg, sup.config_fresh, params_.defaults, reference_.speed_mps(), lim);
  return r;
}

// --- 5. Gear: the target gated by the gear; shifts at standstill.
GearOutput Controller::select_gear(const Inputs& in, const SupervisorResult& sup, const Intake& intake,
                                   const Measurements& meas, double dt, LimitFlags& lim) noexcept {
  const GearOutput gm = gear_.update(
      {sup.shift.active, sup.command_fresh && in.command.msg.park, intake.lin_vel_mps, meas.gear, s_.held},
      dt);
  lim.set(Limit::kTargetGatedByGear, gm.gated);
  return gm;
}

// --- 5. Grade: g sin(theta) from the model's residual.
GradeEstimator::Result Controller::estimate_grade(const Inputs& in, const SupervisorResult& sup,
                                                  const Measurements& meas, const GearOutput& gear,
                                                  double dt, LimitFlags& lim) noexcept {
  s_.grade_before_mps2 = grade_.grade_accel_mps2();
  GradeEstimator::Input gi;
  gi.speed_mps = meas.speed.speed_mps;
  gi.accel_meas_mps2 = meas.speed.accel_mps2;
  gi.axle_torque_nm = in.throttle_info.msg.axltrq_nm;
  gi.brake_torque_nm = meas.brake_actual_nm;
  gi.direction = gear.direction;
  gi.in_gear = gear.drive_allowed;
  gi.stationary = reported_stationary(in, sup);
  gi.valid = model_inputs_valid(meas, sup);
  gi.accel_gain = load_.applied_gain();
  gi.extra_drag_kgpm = load_.extra_drag_kgpm();
  const GradeEstimator::Result grade = grade_.update(gi, dt);
  lim.set(Limit::kGradeClamp, grade.clamped);
  return grade;
}

// --- 5b. Effective mass and road load, from the settled pushes of the grade estimator's model.
LoadEstimator::Result Controller::estimate_load(const Inputs& in, const SupervisorResult& sup, const Measurements& meas,
                                                const GradeEstimator::Result& grade, double dt) noexcept {
  LoadEstimator::Input li;
  li.push_mps2 = grade.push_mps2;
  li.drag_per_mass = grade.drag_per_mass;
  li.accel_meas_mps2 = meas.speed.accel_mps2;
  li.speed_mps = meas.speed.speed_mps;
  li.torque_settled = grade.torque_settled;
  li.stationary = reported_stationary(in, sup);
  li.valid = model_inputs_valid(meas, sup);
  return load_.update(li, dt);
}

// --- 6. Tracking mode and speed reference.
Reference Controller::track_and_reference(const SupervisorResult& sup, const Engagement& engaged,
                                          const Measurements& meas, const Intake& intake,
                                          const GearOutput& gear, double dt, LimitFlags& lim) noexcept {
  const double v = meas.speed.speed_mps;
  Reference r;
  r.mode = tracking_.update(
      {sup.pedals.active, engaged.pedals, s_.saturated_against_error, reference_.speed_mps() - v}, dt);
  r.loose_reason = tracking_.reason();
  if (!sup.pedals.active || engaged.pedals) {
    reference_.reset(v, 0.0);
  } else if (r.mode == TrackingMode::kLoose && dt > 0.0 && r.loose_reason != LooseReason::kSaturated) {
    // Not for a cut against the error: the car is held to LIN_ACCEL / LIN_DECEL in closed loop
    // (AccelLimiter), so it cannot lunge, and re-anchoring would make a transient lag permanent.
    reference_.reset(v, reference_.accel_mps2());
  }
  if (sup.pedals.active) {
    r.acted = reference_.update(gear.target_mps,
                                {intake.config.lin_accel_mps2, intake.config.lin_decel_mps2,
                                 params_.speed_reference.jerk_mps3,
                                 params_.speed_reference.approach_jerk_mps3},
                                dt);
    lim.set(Limit::kSpeedRefAccel, r.acted.accel);
    lim.set(Limit::kSpeedRefDecel, r.acted.decel);
    lim.set(Limit::kSpeedRefJerk, r.acted.jerk);
  }
  r.speed_mps = reference_.speed_mps();
  r.accel_mps2 = reference_.accel_mps2();
  return r;
}

// --- 7. Speed control: brake and throttle.
SpeedControlOutput Controller::control_speed(const Inputs& in, const SupervisorResult& sup,
                                             const Engagement& engaged, const Measurements& meas,
                                             const Intake& intake, const GearOutput& gear,
                                             const GradeEstimator::Result& grade,
                                             const LoadEstimator::Result& load, const Reference& ref,
                                             double dt, LimitFlags& lim) noexcept {
  SpeedControlInput sci;
  sci.active = sup.pedals.active;
  sci.engaged = engaged.pedals;
  sci.target_mps = gear.target_mps;
  sci.speed_ref_mps = ref.speed_mps;
  sci.accel_ref_mps2 = ref.accel_mps2;
  sci.speed_mps = meas.speed.speed_mps;
  sci.axle_torque_nm = in.throttle_info.msg.axltrq_nm;
  sci.grade_accel_mps2 = grade.grade_accel_mps2;
  sci.grade_change_mps2 = grade.grade_accel_mps2 - s_.grade_before_mps2;
  sci.grade_known = grade.known;
  sci.accel_gain = load.applied_gain;
  sci.extra_drag_kgpm = load.extra_drag_kgpm;
  sci.direction = gear.direction;
  sci.drive_allowed = gear.drive_allowed;
  sci.brake_actual_nm = meas.brake_actual_nm;
  sci.lin_accel_mps2 = intake.config.lin_accel_mps2;
  sci.lin_decel_mps2 = intake.config.lin_decel_mps2;
  sci.accel_meas_mps2 = meas.speed.accel_mps2;
  sci.accel_meas_valid = meas.speed.from_wheels;
  const SpeedControlOutput sc = speed_.update(sci, dt);
  lim.set(Limit::kAccelCommandClamp, sc.accel_clamped);
  lim.set(Limit::kThrottleSaturated, sc.throttle_saturated);
  lim.set(Limit::kBrakeSaturated, sc.brake_saturated);
  lim.set(Limit::kAntiWindup, sc.anti_windup);
  s_.saturated_against_error = sc.saturated_against_error;
  s_.held = sc.state == LonState::kHolding && sc.hold_s >= params_.shift.brake_settle_s;
  return sc;
}

// --- 8. Steering: curvature within LAT_ACCEL and ANG_ACCEL, steering-wheel angle; MAX_ANG and
// MAX_RATE also while the axis is off (the report carries them).
SteeringOutput Controller::control_steering(const Inputs& in, const SupervisorResult& sup,
                                            const Engagement& engaged, const Measurements& meas,
                                            const Intake& intake, const GearOutput& gear, double dt,
                                            LimitFlags& lim) noexcept {
  const double v = meas.speed.speed_mps;
  const EffectiveConfig& cfg = intake.config;
  // Each branch's result is built where so lives (no temporary to copy).
  const auto steer = [&] {
    if (engaged.steering) steering_.engage(in.steering.msg.angle_deg, v);
    SteeringInput si;
    si.yaw_cmd = in.command.msg.yaw_cmd;
    si.curvature_mode = in.command.msg.curv;
    si.speed_mps = v;
    si.direction = gear.direction;
    si.yaw_rate_meas_radps = meas.speed.yaw_rate_radps;
    si.yaw_rate_valid = meas.speed.from_wheels;
    si.lat_accel_mps2 = cfg.lat_accel_mps2;
    si.ang_accel_radps2 = cfg.ang_accel_radps2;
    return steering_.update(si, dt);
  };
  const auto bounds_only = [&] {
    const SteeringBounds b = steering_.bounds(v, gear.direction, cfg.lat_accel_mps2, cfg.ang_accel_radps2);
    SteeringOutput off;
    off.curvature_max_1pm = b.curvature_max_1pm;
    off.max_ang_deg = b.max_ang_deg;
    off.max_rate_degps = b.max_rate_degps;
    return off;
  };
  const SteeringOutput so = sup.steering.active ? steer() : bounds_only();
  // No flag is set while the axis is off.
  lim.set(Limit::kCurvatureLatAccel, so.lat_limited);
  lim.set(Limit::kCurvatureAngAccel, so.ang_limited);
  lim.set(Limit::kSteeringAngleCap, so.angle_capped);
  lim.set(Limit::kSteeringRateCap, so.rate_capped);
  lim.set(Limit::kYawFeedbackClamp, so.feedback_clamped);
  return so;
}

// --- 9. Frames: which command frames go out, EN, COUNT, CLEAR.
void Controller::make_frames(const Inputs& in, const Diagnostics& d, Outputs& out) noexcept {
  const SupervisorResult& sup = d.supervisor;
  const bool clear = sup.clear_forward;
  const CommandChannel::Decision sd = steering_channel_.decide(
      sup.steering.active, sup.steering_preempted || sup.foreign_steering_present, clear);
  // Each pedal id is silent only while another sender uses that id: a foreign 0x060 releases
  // the pedals axis, but the throttle stream goes on with EN=0 and a live COUNT (and the other
  // way round), else the throttle module's watchdog would see its command stop (spec 7.1).
  const CommandChannel::Decision bd = brake_channel_.decide(
      sup.pedals.active, sup.brake_preempted || sup.foreign_brake_present, clear);
  const CommandChannel::Decision td = throttle_channel_.decide(
      sup.pedals.active, sup.throttle_preempted || sup.foreign_throttle_present, clear);

  // While silent on an id another sender uses, continue its COUNT (only fresh frames count).
  const double foreign_s = params_.timeouts.foreign_command_s;
  const auto fresh_foreign = [foreign_s](double age_s) { return age_s >= 0.0 && age_s <= foreign_s; };
  if (!sd.send && fresh_foreign(in.foreign.steering.age_s)) steering_channel_.follow(in.foreign.steering.msg.count);
  if (!bd.send && fresh_foreign(in.foreign.brake.age_s)) brake_channel_.follow(in.foreign.brake.msg.count);
  if (!td.send && fresh_foreign(in.foreign.throttle.age_s)) throttle_channel_.follow(in.foreign.throttle.msg.count);

  out.send_steering = sd.send;
  out.steering = dbw::SteeringCmd{};
  if (sd.send) {
    dbw::SteeringCmd& m = out.steering;
    m.cmd_type = dbw::SteerCmdType::kAngle;
    m.en = sd.enable;
    m.scmd = sd.enable ? d.steering.swa_deg : 0.0;
    m.svel_degps = d.steering.max_rate_degps;
    m.clear = clear;
    m.count = steering_channel_.next_count();
  }
  out.send_brake = bd.send;
  out.brake = dbw::BrakeCmd{};
  if (bd.send) {
    dbw::BrakeCmd& m = out.brake;
    m.cmd_type = dbw::BrakeCmdType::kTorque;
    m.en = bd.enable;
    m.pcmd = bd.enable ? d.speed.brake_torque_nm : 0.0;
    m.clear = clear;
    m.count = brake_channel_.next_count();
  }
  out.send_throttle = td.send;
  out.throttle = dbw::ThrottleCmd{};
  if (td.send) {
    dbw::ThrottleCmd& m = out.throttle;
    m.cmd_type = dbw::ThrottleCmdType::kPercent;
    m.en = td.enable;
    m.pcmd = td.enable ? d.speed.throttle_fraction : 0.0;
    m.clear = clear;
    m.count = throttle_channel_.next_count();
  }
  out.send_gear = d.gear.send || clear;
  out.gear = dbw::GearCmd{};
  if (out.send_gear) {
    out.gear.gcmd = d.gear.send ? d.gear.command : dbw::Gear::kNone;
    out.gear.clear = clear;
  }
}

// --- 10. Output guard: every enabled command within its physical and configured bounds.
GuardResult Controller::guard(const SpeedControlOutput& speed, Outputs& out, LimitFlags& lim) const noexcept {
  const GuardResult g = guard_frames(out.steering, out.send_steering, out.brake, out.send_brake, out.throttle,
                                     out.send_throttle, speed.state == LonState::kLaunching, guard_bounds_);
  lim.set(Limit::kOutputGuard, g.any());
  return g;
}

// --- 11. Report 0x078.
dbw::UlcReport Controller::make_report(const Inputs& in, const Diagnostics& d) noexcept {
  const SupervisorResult& sup = d.supervisor;
  dbw::UlcReport r;
  r.speed_ref_mps = d.reference.speed_mps;
  r.tmout = !sup.command_fresh;
  r.pedals = sup.pedals.active;
  r.mode = d.reference.mode == TrackingMode::kTight;
  r.speed_meas_mps = d.measurements.speed.speed_mps;
  r.override = sup.override_latched;
  r.steer = sup.steering.active;
  r.curv = in.command.msg.curv;
  r.accel_ref_mps2 = d.reference.accel_mps2;
  r.accel_meas_mps2 = d.measurements.speed.accel_mps2;
  // Rounded up to 0x078's steps: never below the SCMD and SVEL sent (steering_controller.hpp).
  r.max_ang_deg = round_up_to(d.steering.max_ang_deg, kMaxAngStep_deg);
  r.max_rate_degps = round_up_to(d.steering.max_rate_degps, kMaxRateStep_degps);
  r.pre_st = sup.steering.reason == AxisReason::kPreempted;
  r.pre_pd = sup.pedals.reason == AxisReason::kPreempted;
  return r;
}

// --- 12. Counters: events (transitions) and totals; the state the next step compares with.
void Controller::count(Outputs& out) noexcept {
  const Diagnostics& d = out.diag;
  const SupervisorResult& sup = d.supervisor;
  Counters& c = out.diag.counters;
  ++c.steps;
  if (sup.invalid_input) ++c.invalid_inputs;
  if (d.time.step != TimeStep::kNominal && d.time.step != TimeStep::kFirst) ++c.time_anomalies;
  if (d.gear.started) ++c.shifts_requested;
  if (d.gear.completed) ++c.shifts_completed;
  if (d.gear.timed_out) ++c.shifts_timed_out;
  if (d.reference.mode == TrackingMode::kLoose && s_.mode == TrackingMode::kTight) ++c.loose_entries;
  if (out.send_steering) ++c.steering_frames;
  if (out.send_brake) ++c.brake_frames;
  if (out.send_throttle) ++c.throttle_frames;
  if (out.send_gear) ++c.gear_frames;
  const bool pre_st = out.report.pre_st;
  const bool pre_pd = out.report.pre_pd;
  if (s_.command_fresh && !sup.command_fresh) ++c.command_timeouts;
  if (s_.config_fresh && !sup.config_fresh) ++c.config_timeouts;
  if (sup.override_latched_now) ++c.overrides_latched;
  if (sup.override_cleared_now) ++c.overrides_cleared;
  if (sup.clear_forward) ++c.clears_forwarded;
  if (pre_st && !s_.pre_st) ++c.steering_preemptions;
  if (pre_pd && !s_.pre_pd) ++c.pedal_preemptions;
  const auto count_reason = [&c](AxisReason now, AxisReason before) {
    if (now == before) return;
    if (is_stale(now)) ++c.stale_reports;
    if (is_module_fault(now)) ++c.module_faults;
  };
  count_reason(sup.steering.reason, s_.steering_reason);
  count_reason(sup.pedals.reason, s_.pedals_reason);
  count_reason(sup.shift.reason, s_.shift_reason);
  // Only the limits that acted: one increment per set bit.
  for (std::uint64_t acted = d.limits.bits; acted != 0; acted &= acted - 1) {
    ++c.limits[static_cast<std::size_t>(__builtin_ctzll(acted))];
  }
  s_.mode = d.reference.mode;
  s_.command_fresh = sup.command_fresh;
  s_.config_fresh = sup.config_fresh;
  s_.pre_st = pre_st;
  s_.pre_pd = pre_pd;
  s_.steering_active = sup.steering.active;
  s_.pedals_active = sup.pedals.active;
  s_.steering_reason = sup.steering.reason;
  s_.pedals_reason = sup.pedals.reason;
  s_.shift_reason = sup.shift.reason;
}

}  // namespace ulc::core
