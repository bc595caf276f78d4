#pragma once
// The output guard: the last stage of Controller::step() before the report. Whatever the stages
// before it computed, every command frame leaves within the physical and configured bounds. It
// is the one safety net for the class "a command beyond a bound" (issue 10): the stages keep the
// limits that shape their own state (the speed law's brake saturation, the steering rate limit),
// the guard only catches what got past them, and says so.
//
//   brake      0 <= PCMD <= max_brake_torque_nm            (N-m)
//   throttle   0 <= PCMD <= 1                              (fraction of T_max(v))
//   steering   |SCMD| <= max_steering_wheel_angle_deg
//              0 <= SVEL <= max_steering_wheel_rate_degps (the module moves the wheel toward
//              SCMD at SVEL: that is the rate bound; SCMD itself may step, e.g. when MAX_ANG
//              shrinks with a LAT_ACCEL change, and MAX_ANG then has priority)
//   pedals     brake and throttle are not both pushing (PCMD > 0, EN = 1): the throttle goes to
//              0, except while launching, where the hold hands over to the drive as it builds
//              (speed_controller.hpp) and the brake may hold up to hold_brake_torque_nm
//   non-finite values become the safe one: throttle 0, brake hold_brake_torque_nm (a firm stop,
//              not a violent one), SCMD 0, SVEL max_steering_wheel_rate_degps
//
// Only enabled frames are guarded: an EN = 0 frame carries command 0 already. Each rule is a
// small pure function that says whether it acted; each act counts as Limit::kOutputGuard.

#include "ulc/core/limits.hpp"
#include "ulc/core/types.hpp"
#include "ulc/dbw/messages.hpp"

namespace ulc::core {

/// The bounds the guard enforces (vehicle and controller parameters).
struct GuardBounds {
  double max_brake_torque_nm = 0.0;    ///< vehicle.max_brake_torque_nm
  double launch_hold_nm = 0.0;         ///< controller.standstill.hold_brake_torque_nm
  double max_swa_deg = 0.0;            ///< vehicle.max_steering_wheel_angle_deg
  double max_swa_rate_degps = 0.0;     ///< vehicle.max_steering_wheel_rate_degps
};

/// Which rules acted this step (all false: every frame was within its bounds already).
struct GuardResult {
  bool brake = false;           ///< brake PCMD outside [0, max_brake_torque_nm] or not finite
  bool throttle = false;        ///< throttle PCMD outside [0, 1] or not finite
  bool steering_angle = false;  ///< |SCMD| beyond the stop, or not finite
  bool svel = false;            ///< SVEL outside [0, max rate] or not finite
  bool pedal_overlap = false;   ///< brake and throttle both pushing outside a launch, or the
                                ///< launch hold above hold_brake_torque_nm
  bool any() const noexcept {
    return brake || throttle || steering_angle || svel || pedal_overlap;
  }
};

/// A value within [lo, hi]; a non-finite value becomes `safe` (within [lo, hi]).
Limited bound_or(double v, double lo, double hi, double safe) noexcept;

/// Brake torque within [0, max]; NaN -> the hold torque.
Limited guard_brake_nm(double pcmd_nm, const GuardBounds& b) noexcept;
/// Throttle fraction within [0, 1]; NaN -> 0.
Limited guard_throttle(double pcmd) noexcept;
/// SVEL within [0, max rate]; NaN -> the max rate.
Limited guard_svel(double svel_degps, const GuardBounds& b) noexcept;
/// SCMD within the stop; NaN -> 0.
Limited guard_scmd(double scmd_deg, const GuardBounds& b) noexcept;

/// Bounds every enabled command of this step in place. launching: LonState::kLaunching.
GuardResult guard_frames(dbw::SteeringCmd& steering, bool send_steering, dbw::BrakeCmd& brake,
                         bool send_brake, dbw::ThrottleCmd& throttle, bool send_throttle,
                         bool launching, const GuardBounds& b) noexcept;

}  // namespace ulc::core
