#pragma once
// The baseline the ULC has to beat: Dataspeed's deprecated twist controller (the ROS
// dbw_mkz_twist_controller, predecessor of the ULC firmware), re-implemented from its published
// description behind the same LatLonController interface as the ULC, so the scenario runner can
// put either in the loop.
//
// Per 50 Hz step, with v the measured speed (rear wheel speeds x wheel radius), v_cmd = LIN_VEL,
// m the mass and r the wheel radius:
//
//   Speed loop (P):      a_cmd = clamp(2.0 (v_cmd - v), -3, 3)                      [m/s^2]
//                        limit-matched (TwistParams::limits_from_config, the node's
//                        accel_max / decel_max set to the limits in force):
//                        a_cmd = clamp(2.0 (v_cmd - v), -LIN_DECEL, +LIN_ACCEL) from a 0x077
//                        at most 1 s old (a field 0, or no fresh config: +-3)
//   Stop rule:           if v_cmd <= 0.01 m/s: a_cmd = min(a_cmd, -530 / (m r)),
//                        i.e. at least 530 N-m of brake
//   Measured accel:      a_f += alpha (50 (v - v_prev) - a_f),  alpha = 1 / (tau / T + 1),
//                        tau = 0.5 s, T = 0.02 s (first step: a_f = 0)
//   Throttle (PI):       if a_cmd >= 0: e = a_cmd - a_f, u = 0.4 e + 0.1 I;
//                        u in [0, 1]; I += e T only when u was not clipped
//                        else:         u = 0 and I = 0
//   Brake:               if a_cmd < -0.1: torque = -a_cmd m r [N-m], else 0
//   Steering (no lateral-acceleration limit, no rate limit):
//                        delta_sw = ratio atan(L w / v)       if |v| > 0.5 m/s
//                                 = ratio atan(L w / v_cmd)   else if |v_cmd| > 0.1 m/s
//                                 = 0                         else,
//                        w = YAW_CMD (yaw rate); clamp |delta_sw| <= 8.2 rad
//   Command timeout:     a command older than 10 periods (0.2 s) resets both integrators and
//                        nothing is sent.
//
// What the twist controller did not have and this one adds, so it can drive every scenario
// (docs/scenarios.md, "The baseline"):
//   - curvature mode (CURV = 1): w / v above is the commanded curvature k, so
//     delta_sw = ratio atan(L k) under the same speed gates;
//   - gears: with SHIFT set (and PARK to leave park), at standstill (|v| < 0.1 m/s) it sends
//     0x066 for drive when v_cmd > 0.01 m/s or reverse when v_cmd < -0.01 m/s, at most every
//     0.5 s until 0x067 reports that gear. In park, neutral or an unknown gear v_cmd is taken
//     as 0 (the stop rule holds the car); in reverse v, v_cmd and a_f are negated (taken along
//     the direction of travel), so the laws above apply unchanged;
//   - enables: throttle and brake are sent while PEDALS is set, steering while STEER is set,
//     always with EN = 1 and CLEAR copied from the command; COUNT increments per frame.
// It does not detect preemption, driver overrides or module faults: the modules' own logic
// (override latch, watchdog) is all that stops it.
//
// Frames: 0x062 ThrottleCmd kPercent (fraction 0..1), 0x060 BrakeCmd kTorque (N-m), 0x064
// SteeringCmd angle mode (deg, SVEL 500 deg/s = no limit), 0x066 GearCmd. The 0x078 report
// carries the command as SPEED_REF (there is no reference), a_cmd as ACCEL_REF and the angle clamp
// as MAX_ANG; MODE is always loose.
//
// Real-time: step() allocates nothing, throws nothing, reads no clock, does no I/O.

#include <cstdint>

#include "ulc/core/lat_lon_controller.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::baseline {

/// The twist controller's constants (its published defaults). Units in the names.
struct TwistParams {
  double speed_kp_per_s = 2.0;           ///< a_cmd per m/s of speed error
  double accel_limit_mps2 = 3.0;         ///< |a_cmd| bound
  double stop_command_mps = 0.01;        ///< v_cmd at or below this: the stop rule
  double stop_brake_torque_nm = 530.0;   ///< least brake torque under the stop rule
  double throttle_kp_per_mps2 = 0.4;     ///< throttle fraction per m/s^2 of accel error
  double throttle_ki_per_mps = 0.1;      ///< throttle fraction per (m/s^2 * s)
  double accel_filter_tau_s = 0.5;       ///< low-pass time constant of the measured accel
  double period_s = 0.02;                ///< the fixed 50 Hz sample time of filter and PI
  double brake_deadband_mps2 = 0.1;      ///< no brake for a_cmd above -this
  double steer_measured_speed_min_mps = 0.5;  ///< measured |v| above this: steer with v
  double steer_command_speed_min_mps = 0.1;   ///< else commanded |v_cmd| above this: with v_cmd
  double steering_wheel_angle_max_rad = 8.2;  ///< steering-wheel angle clamp
  double command_timeout_s = 0.2;        ///< 10 periods: integrators reset, nothing sent
  double shift_speed_max_mps = 0.1;      ///< |v| below this counts as standstill for a shift
  double shift_retry_s = 0.5;            ///< a gear request is repeated at most this often
  bool limits_from_config = false;       ///< clamp a_cmd to [-LIN_DECEL, LIN_ACCEL] of 0x077
  double config_timeout_s = 1.0;         ///< ... while the config is at most this old
};

class TwistController final : public core::LatLonController {
 public:
  /// Uses the vehicle's steering ratio, wheelbase, mass and wheel radius. Throws
  /// params::ParamError when a TwistParams field is not positive where it must be.
  explicit TwistController(const params::VehicleParams& vehicle, const TwistParams& params = {});

  const core::Outputs& step(const core::Inputs& in, std::int64_t now_ns) noexcept override;
  void reset() noexcept override;
  /// "baseline", or "baseline_limits" when limit-matched (TwistParams::limits_from_config).
  const char* name() const noexcept override {
    return p_.limits_from_config ? "baseline_limits" : "baseline";
  }

  const TwistParams& params() const noexcept { return p_; }

 private:
  double steering_wheel_angle_rad(const dbw::UlcCmd& cmd, double v_mps) const noexcept;

  params::VehicleParams vehicle_;
  TwistParams p_;
  double filter_alpha_ = 0.0;

  // State.
  core::Outputs out_{};  // what step() returns
  bool first_step_ = true;
  double v_prev_mps_ = 0.0;
  double accel_filtered_mps2_ = 0.0;
  double throttle_integral_ = 0.0;   // integral of the accel error, m/s
  std::int64_t last_gear_request_ns_ = 0;
  bool gear_requested_ = false;
  std::uint8_t steering_count_ = 0;
  std::uint8_t brake_count_ = 0;
  std::uint8_t throttle_count_ = 0;
  core::Counters counters_;
};

}  // namespace ulc::baseline
