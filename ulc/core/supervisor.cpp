#include "ulc/core/supervisor.hpp"

#include <cmath>
#include <limits>

namespace ulc::core {
namespace {

bool fresh(double age_s, double limit_s) noexcept { return age_s >= 0.0 && age_s <= limit_s; }

// Inside [lo, hi]; false for NaN.
bool within(double v, double lo, double hi) noexcept { return v >= lo && v <= hi; }

// The physical ranges of the report values the core reads: what their wire fields can carry.
bool plausible_angle(const dbw::SteeringReport& r) noexcept { return within(r.angle_deg, -3276.8, 3276.7); }
bool plausible_speed(const dbw::SteeringReport& r) noexcept { return within(r.speed_kph, 0.0, 655.35); }
bool plausible(const dbw::WheelSpeedReport& r) noexcept {
  constexpr double lo = -327.68;
  constexpr double hi = 327.67;
  return within(r.fl_radps, lo, hi) && within(r.fr_radps, lo, hi) && within(r.rl_radps, lo, hi) &&
         within(r.rr_radps, lo, hi);
}
bool plausible(const dbw::BrakeInfoReport& r) noexcept { return within(r.brktrqa_nm, 0.0, 12282.0); }
bool plausible(const dbw::ThrottleInfoReport& r) noexcept { return within(r.axltrq_nm, -25600.0, 25598.4375); }

// now + d without signed overflow (saturating at the int64 limits).
std::int64_t add_ns(std::int64_t now_ns, std::int64_t d_ns) noexcept {
  if (d_ns > 0 && now_ns > std::numeric_limits<std::int64_t>::max() - d_ns) return std::numeric_limits<std::int64_t>::max();
  if (d_ns < 0 && now_ns < std::numeric_limits<std::int64_t>::min() - d_ns) return std::numeric_limits<std::int64_t>::min();
  return now_ns + d_ns;
}

// Sums of 20 ms steps are not exact in binary: 10 steps are 0.2 s, not 0.19999999999999998.
constexpr double kTimeEps_s = 1e-9;

// llround(s * 1e9): rounded half away from zero, by the exact split into the truncated integer
// and the fraction (both exact in a double), which costs a few instructions instead of libm's
// llround (~130, three times a step while the modules report EN=1). Beyond +-2^62 ns (146
// years: no window or age of the controller is that long) it saturates, and NaN reads as the
// longest time.
std::int64_t seconds_to_ns(double s) noexcept {
  constexpr double kLimit_ns = static_cast<double>(std::int64_t{1} << 62);
  const double ns = s * 1e9;
  const double bounded = ns < kLimit_ns ? (ns > -kLimit_ns ? ns : -kLimit_ns) : kLimit_ns;
  auto whole = static_cast<std::int64_t>(bounded);  // toward zero
  const double fraction = bounded - static_cast<double>(whole);
  if (fraction >= 0.5) ++whole;
  if (fraction <= -0.5) --whole;
  return whole;
}

// One foreign id: extends its preemption window while its latest frame is enabled and fresh;
// a fresh disabling frame (EN=0) ends the window when it was received (the sender let go).
// Returns whether the id is occupied: its latest frame is younger than foreign_command_s
// (enabled) or foreign_release_s (disabled: the sender may still be there, sending EN=0).
template <class Cmd>
bool track_foreign(const Stamped<Cmd>& f, const params::TimeoutParams& t, std::int64_t foreign_command_ns,
                   std::int64_t now_ns, Supervisor::ForeignWindow& w) noexcept {
  if (!fresh(f.age_s, t.foreign_command_s)) return false;
  const std::int64_t received_ns = add_ns(now_ns, -seconds_to_ns(f.age_s));
  if (f.msg.en) {
    const std::int64_t until = add_ns(received_ns, foreign_command_ns);
    if (!w.seen || until > w.until_ns) w.until_ns = until;
    if (!w.seen || received_ns > w.enabled_ns) w.enabled_ns = received_ns;
    w.seen = true;
    return true;
  }
  if (w.seen && received_ns < w.until_ns) w.until_ns = received_ns;
  return fresh(f.age_s, t.foreign_release_s);
}

bool active(const Supervisor::ForeignWindow& w, std::int64_t now_ns) noexcept {
  return w.seen && now_ns < w.until_ns;
}

// a - b without signed overflow (saturating at the int64 limits).
std::int64_t diff_ns(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t d = 0;
  if (__builtin_sub_overflow(a, b, &d)) {
    return a < b ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
  }
  return d;
}

// A fresh report with EN=1 received at report_ns is explained when an EN=1 frame on its id, this
// ULC's (sent, at sent_ns) or a foreign sender's (w), is at most window_ns older than it.
bool enable_explained(std::int64_t report_ns, bool sent, std::int64_t sent_ns,
                      const Supervisor::ForeignWindow& w, std::int64_t window_ns) noexcept {
  const std::int64_t oldest = add_ns(report_ns, -window_ns);
  return (sent && sent_ns >= oldest) || (w.seen && w.enabled_ns >= oldest);
}

// WDCSRC values (0x061/0x063) of a watchdog fault raised by the brake or the throttle: OTHER_BRAKE,
// OTHER_THROTTLE, and BRAKE_* / THROTTLE_* (4..11) of the Dataspeed watchdog-source enum.
bool pedal_watchdog_source(std::uint8_t wdcsrc) noexcept {
  return wdcsrc == 1 || wdcsrc == 2 || (wdcsrc >= 4 && wdcsrc <= 11);
}

// Spec 7.2: "steering will continue to respond to commands if the fault is caused by the brake
// or throttle", so FLTWDC on 0x065 counts only when no fresh pedal report names such a source.
bool steering_fault(const dbw::SteeringReport& r, bool watchdog_from_pedals) noexcept {
  return r.fltpwr || (r.fltwdc && !watchdog_from_pedals) || r.flt1 || r.flt2 || r.fltcal;
}
template <class PedalReport>
bool pedal_fault(const PedalReport& r) noexcept {
  return r.fltwdc || r.flt1 || r.flt2 || r.fltpwr;
}
bool gear_fault(const dbw::GearReport& r) noexcept {
  return r.fltbus || r.reject == dbw::GearReject::kFault;
}

AxisStatus status(AxisReason reason) noexcept { return {reason == AxisReason::kActive, reason}; }

}  // namespace

Supervisor::Supervisor(const params::ControllerParams& p) noexcept
    : t_(p.timeouts),
      clear_grace_ns_(seconds_to_ns(p.supervisor.clear_grace_s)),
      enable_window_ns_(seconds_to_ns(p.timeouts.module_enable_s)),
      foreign_command_ns_(seconds_to_ns(p.timeouts.foreign_command_s)),
      foreign_ulc_ns_(seconds_to_ns(p.timeouts.foreign_ulc_s)) {}

void Supervisor::reset() noexcept { s_ = State{}; }

void Supervisor::sent(bool steering_en, bool brake_en, bool throttle_en, std::int64_t now_ns) noexcept {
  const auto note = [now_ns](bool en, EnableWatch& w) {
    if (!en) return;
    w.sent = true;
    w.sent_ns = now_ns;
  };
  note(steering_en, s_.steering_watch);
  note(brake_en, s_.brake_watch);
  note(throttle_en, s_.throttle_watch);
}

SupervisorResult Supervisor::update(const Inputs& in, std::int64_t now_ns, double dt) noexcept {
  SupervisorResult r;

  // --- Command and config freshness.
  const dbw::UlcCmd& cmd = in.command.msg;
  r.command_fresh = fresh(in.command.age_s, t_.command_s);
  r.command_new = r.command_fresh && (!s_.have_command_count || in.command.count != s_.last_command_count);
  if (r.command_fresh) {
    s_.have_command_count = true;
    s_.last_command_count = in.command.count;
  }
  r.command_valid = std::isfinite(cmd.lin_vel_mps) && std::isfinite(cmd.yaw_cmd);
  r.config_fresh = fresh(in.config.age_s, t_.config_s);

  // --- Vehicle reports: fresh and holding finite numbers where the core reads them.
  const bool steer_rep_recent = fresh(in.steering.age_s, t_.steering_report_s);
  const bool steer_angle_plausible = plausible_angle(in.steering.msg);
  const bool steer_speed_plausible = plausible_speed(in.steering.msg);
  const bool steer_rep_plausible = steer_angle_plausible && steer_speed_plausible;
  r.steering_report_fresh = steer_rep_recent && steer_rep_plausible;
  const bool wheels_recent = fresh(in.wheel_speed.age_s, t_.wheel_speed_s);
  const bool wheels_plausible = plausible(in.wheel_speed.msg);
  r.wheel_speed_fresh = wheels_recent && wheels_plausible;
  const bool brake_info_recent = fresh(in.brake_info.age_s, t_.brake_info_s);
  const bool brake_info_plausible = plausible(in.brake_info.msg);
  r.brake_info_fresh = brake_info_recent && brake_info_plausible;
  const bool throttle_info_recent = fresh(in.throttle_info.age_s, t_.throttle_info_s);
  const bool throttle_info_plausible = plausible(in.throttle_info.msg);
  r.throttle_info_fresh = throttle_info_recent && throttle_info_plausible;
  const bool brake_rep_fresh = fresh(in.brake.age_s, t_.brake_report_s);
  const bool throttle_rep_fresh = fresh(in.throttle.age_s, t_.throttle_report_s);
  r.gear_report_fresh = fresh(in.gear.age_s, t_.gear_report_s);
  // The first implausible field, in this order.
  if (steer_rep_recent && !steer_angle_plausible) {
    r.implausible = InputField::kSteeringAngle;
  } else if (steer_rep_recent && !steer_speed_plausible) {
    r.implausible = InputField::kSteeringSpeed;
  } else if (wheels_recent && !wheels_plausible) {
    r.implausible = InputField::kWheelSpeed;
  } else if (brake_info_recent && !brake_info_plausible) {
    r.implausible = InputField::kBrakeTorque;
  } else if (throttle_info_recent && !throttle_info_plausible) {
    r.implausible = InputField::kAxleTorque;
  }
  r.invalid_input = (r.command_fresh && !r.command_valid) || r.implausible != InputField::kNone;

  // --- CLEAR, then the override latch (module bits ignored during the grace after a CLEAR).
  if (r.command_new && r.command_valid && cmd.clear) {
    r.clear_forward = true;
    r.override_cleared_now = s_.override_latched;
    s_.override_latched = false;
    s_.grace_active = true;
    s_.grace_until_ns = add_ns(now_ns, clear_grace_ns_);
  }
  if (s_.grace_active && now_ns >= s_.grace_until_ns) s_.grace_active = false;
  const bool module_override = (steer_rep_recent && in.steering.msg.override) ||
                               (brake_rep_fresh && in.brake.msg.override) ||
                               (throttle_rep_fresh && in.throttle.msg.override) ||
                               (r.gear_report_fresh && in.gear.msg.override);
  if (module_override && !s_.grace_active && !s_.override_latched) {
    s_.override_latched = true;
    r.override_latched_now = true;
  }
  r.override_latched = s_.override_latched;

  // --- Preemption by other senders.
  r.foreign_steering_present = track_foreign(in.foreign.steering, t_, foreign_command_ns_, now_ns, s_.steering_preempt);
  r.foreign_brake_present = track_foreign(in.foreign.brake, t_, foreign_command_ns_, now_ns, s_.brake_preempt);
  r.foreign_throttle_present = track_foreign(in.foreign.throttle, t_, foreign_command_ns_, now_ns, s_.throttle_preempt);
  // Another ULC: a foreign 0x078, or a module enabled by nothing on the bus. After a jump of
  // the clock (backwards, or ahead by more than the window) the times of the frames this ULC
  // sent move with it, so that the jump is not taken for time without EN=1 frames.
  const std::int64_t enable_window_ns = enable_window_ns_;
  const std::int64_t since_last_ns = s_.have_now ? diff_ns(now_ns, s_.last_now_ns) : 0;
  if (since_last_ns < 0 || since_last_ns > enable_window_ns) {
    // t keeps its distance before the last update, now before this one.
    const auto rebase = [&](std::int64_t t) {
      const std::int64_t before_ns = diff_ns(s_.last_now_ns, t);
      return before_ns == std::numeric_limits<std::int64_t>::min() ? now_ns : add_ns(now_ns, -before_ns);
    };
    for (EnableWatch* w : {&s_.steering_watch, &s_.brake_watch, &s_.throttle_watch}) {
      w->sent_ns = rebase(w->sent_ns);
      w->back_ns = rebase(w->back_ns);
    }
  }
  s_.have_now = true;
  s_.last_now_ns = now_ns;
  // A report back after a gap may carry old news (a delayed frame): its EN counts once it
  // has been fresh again for the window.
  const auto unexplained = [&](double age_s, bool is_fresh, bool en, EnableWatch& watch,
                               const ForeignWindow& w, std::uint32_t id) {
    if (is_fresh && !watch.was_fresh) watch.back_ns = now_ns;
    if (!is_fresh && watch.was_fresh) watch.gap = true;
    watch.was_fresh = is_fresh;
    if (!en || !is_fresh) return;
    if (watch.gap && diff_ns(now_ns, watch.back_ns) < enable_window_ns) return;
    const std::int64_t received_ns = add_ns(now_ns, -seconds_to_ns(age_s));
    if (enable_explained(received_ns, watch.sent, watch.sent_ns, w, enable_window_ns)) return;
    const std::int64_t until = add_ns(received_ns, foreign_ulc_ns_);
    if (!s_.unexplained_enable_seen || until >= s_.unexplained_enable_until_ns) {
      s_.unexplained_enable_until_ns = until;
      s_.unexplained_enable_id = id;
    }
    s_.unexplained_enable_seen = true;
  };
  unexplained(in.steering.age_s, steer_rep_recent, in.steering.msg.en, s_.steering_watch,
              s_.steering_preempt, dbw::id::kSteeringReport);
  unexplained(in.brake.age_s, brake_rep_fresh, in.brake.msg.enabled, s_.brake_watch, s_.brake_preempt,
              dbw::id::kBrakeReport);
  unexplained(in.throttle.age_s, throttle_rep_fresh, in.throttle.msg.enabled, s_.throttle_watch,
              s_.throttle_preempt, dbw::id::kThrottleReport);
  const bool unexplained_enable = s_.unexplained_enable_seen && now_ns < s_.unexplained_enable_until_ns;
  const bool ulc_report = fresh(in.foreign.ulc_report.age_s, t_.foreign_ulc_s);
  r.foreign_ulc_present = ulc_report || unexplained_enable;
  if (ulc_report) {
    r.foreign_ulc_id = dbw::id::kUlcReport;
  } else if (unexplained_enable) {
    r.foreign_ulc_id = s_.unexplained_enable_id;
  }
  r.steering_preempted = active(s_.steering_preempt, now_ns);
  r.brake_preempted = active(s_.brake_preempt, now_ns);
  r.throttle_preempted = active(s_.throttle_preempt, now_ns);
  r.pedals_preempted = r.brake_preempted || r.throttle_preempted;

  // --- Module TMOUT latches: released by clearing the axis request, or by CLEAR.
  const bool steer_requested = r.command_fresh && cmd.steer;
  const bool pedals_requested = r.command_fresh && cmd.pedals;
  if ((r.command_fresh && !cmd.steer) || r.clear_forward) s_.steering_module_timeout = false;
  if ((r.command_fresh && !cmd.pedals) || r.clear_forward) {
    s_.brake_module_timeout = false;
    s_.throttle_module_timeout = false;
  }
  if (steer_rep_recent && in.steering.msg.tmout && s_.steering_active_s + kTimeEps_s >= t_.module_timeout_grace_s) {
    s_.steering_module_timeout = true;
  }
  if (s_.pedals_active_s + kTimeEps_s >= t_.module_timeout_grace_s) {
    if (brake_rep_fresh && in.brake.msg.tmout) s_.brake_module_timeout = true;
    if (throttle_rep_fresh && in.throttle.msg.tmout) s_.throttle_module_timeout = true;
  }

  // --- Each axis: the first reason that applies, in order (a chain of early returns: the
  // conditions after the first that holds are not evaluated).
  const bool watchdog_from_pedals = (brake_rep_fresh && pedal_watchdog_source(in.brake.msg.wdcsrc)) ||
                                    (throttle_rep_fresh && pedal_watchdog_source(in.throttle.msg.wdcsrc));
  // The reasons every axis checks first, in this order; kActive: none of them holds.
  const auto command_reason = [&](bool requested) {
    if (!r.command_fresh) return AxisReason::kCommandTimeout;
    if (!r.command_valid) return AxisReason::kInvalidCommand;
    if (!requested) return AxisReason::kNotRequested;
    if (s_.override_latched) return AxisReason::kOverride;
    if (r.foreign_ulc_present) return AxisReason::kForeignUlc;
    return AxisReason::kActive;
  };
  const auto steering_reason = [&] {
    if (const AxisReason c = command_reason(steer_requested); c != AxisReason::kActive) return c;
    if (r.steering_preempted) return AxisReason::kPreempted;
    if (r.foreign_steering_present) return AxisReason::kForeignSender;
    if (!steer_rep_recent) return AxisReason::kStaleSteeringReport;
    if (!steer_rep_plausible) return AxisReason::kInvalidVehicleReport;
    if (steering_fault(in.steering.msg, watchdog_from_pedals)) return AxisReason::kSteeringFault;
    if (s_.steering_module_timeout) return AxisReason::kSteeringModuleTimeout;
    return AxisReason::kActive;
  };
  r.steering = status(steering_reason());

  const auto pedals_reason = [&] {
    if (const AxisReason c = command_reason(pedals_requested); c != AxisReason::kActive) return c;
    if (r.pedals_preempted) return AxisReason::kPreempted;
    if (r.foreign_brake_present || r.foreign_throttle_present) return AxisReason::kForeignSender;
    if (!wheels_recent) return AxisReason::kStaleWheelSpeed;
    if (!brake_info_recent) return AxisReason::kStaleBrakeInfo;
    if (!throttle_info_recent) return AxisReason::kStaleThrottleInfo;
    if (!brake_rep_fresh) return AxisReason::kStaleBrakeReport;
    if (!throttle_rep_fresh) return AxisReason::kStaleThrottleReport;
    if (!wheels_plausible || !brake_info_plausible || !throttle_info_plausible) {
      return AxisReason::kInvalidVehicleReport;
    }
    if (pedal_fault(in.brake.msg)) return AxisReason::kBrakeFault;
    if (pedal_fault(in.throttle.msg)) return AxisReason::kThrottleFault;
    if (s_.brake_module_timeout) return AxisReason::kBrakeModuleTimeout;
    if (s_.throttle_module_timeout) return AxisReason::kThrottleModuleTimeout;
    return AxisReason::kActive;
  };
  r.pedals = status(pedals_reason());

  // Shifting needs the pedals to hold the car while the gear changes.
  const auto shift_reason = [&] {
    if (const AxisReason c = command_reason(cmd.shift); c != AxisReason::kActive) return c;
    if (!r.pedals.active) return AxisReason::kPedalsInactive;
    if (!r.gear_report_fresh) return AxisReason::kStaleGearReport;
    if (gear_fault(in.gear.msg)) return AxisReason::kGearFault;
    return AxisReason::kActive;
  };
  r.shift = status(shift_reason());

  s_.steering_active_s = r.steering.active ? s_.steering_active_s + dt : 0.0;
  s_.pedals_active_s = r.pedals.active ? s_.pedals_active_s + dt : 0.0;
  return r;
}

}  // namespace ulc::core
