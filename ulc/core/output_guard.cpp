#include "ulc/core/output_guard.hpp"

#include <cmath>

namespace ulc::core {

Limited bound_or(double v, double lo, double hi, double safe) noexcept {
  if (!std::isfinite(v)) return {safe, true};
  return clamp_to(v, lo, hi);
}

Limited guard_brake_nm(double pcmd_nm, const GuardBounds& b) noexcept {
  return bound_or(pcmd_nm, 0.0, b.max_brake_torque_nm, b.launch_hold_nm);
}

Limited guard_throttle(double pcmd) noexcept { return bound_or(pcmd, 0.0, 1.0, 0.0); }

Limited guard_svel(double svel_degps, const GuardBounds& b) noexcept {
  return bound_or(svel_degps, 0.0, b.max_swa_rate_degps, b.max_swa_rate_degps);
}

Limited guard_scmd(double scmd_deg, const GuardBounds& b) noexcept {
  return bound_or(scmd_deg, -b.max_swa_deg, b.max_swa_deg, 0.0);
}

GuardResult guard_frames(dbw::SteeringCmd& steering, bool send_steering, dbw::BrakeCmd& brake,
                         bool send_brake, dbw::ThrottleCmd& throttle, bool send_throttle,
                         bool launching, const GuardBounds& b) noexcept {
  GuardResult r;
  const bool brake_on = send_brake && brake.en;
  const bool throttle_on = send_throttle && throttle.en;
  if (brake_on) {
    const Limited v = guard_brake_nm(brake.pcmd, b);
    brake.pcmd = v.value;
    r.brake = v.acted;
  }
  if (throttle_on) {
    const Limited v = guard_throttle(throttle.pcmd);
    throttle.pcmd = v.value;
    r.throttle = v.acted;
  }
  if (brake_on && throttle_on && brake.pcmd > 0.0 && throttle.pcmd > 0.0) {
    if (!launching) {
      throttle.pcmd = 0.0;
      r.pedal_overlap = true;
    } else if (brake.pcmd > b.launch_hold_nm) {
      brake.pcmd = b.launch_hold_nm;
      r.pedal_overlap = true;
    }
  }
  if (send_steering) {
    const Limited svel = guard_svel(steering.svel_degps, b);
    steering.svel_degps = svel.value;
    r.svel = svel.acted;
    if (steering.en) {
      const Limited scmd = guard_scmd(steering.scmd, b);
      steering.scmd = scmd.value;
      r.steering_angle = scmd.acted;
    }
  }
  return r;
}

}  // namespace ulc::core
