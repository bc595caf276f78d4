#pragma once
// Command intake: the ULC command's target speed and the ULC config's four limits, saturated
// to the ranges the spec gives them (spec 4.2.1, 4.2.2 with NOTES.md) and with 0 meaning the
// default. Pure functions; each says what it did.
//
//   v_cmd     = clamp(LIN_VEL, -7, 45) m/s
//   LIN_ACCEL = table(|SPEED_REF|) if 0, else clamp(LIN_ACCEL, 0.3, 3.0) m/s^2
//   LIN_DECEL = 1.5               if 0, else clamp(LIN_DECEL, 0.3, 6.0) m/s^2
//   LAT_ACCEL = 4.0               if 0, else clamp(LAT_ACCEL, 1.0, 12.75) m/s^2
//   ANG_ACCEL = 1.0               if 0, else clamp(ANG_ACCEL, 0.5, 5.1) rad/s^2
// A config older than the config timeout (1 s) counts as all zeros. Defaults come from
// params::ConfigDefaults.

#include <cmath>

#include "ulc/core/types.hpp"
#include "ulc/core/limits.hpp"
#include "ulc/params/controller.hpp"

namespace ulc::core {

/// The spec's saturation ranges.
namespace spec_range {
inline constexpr double kLinVelMin_mps = -7.0;
inline constexpr double kLinVelMax_mps = 45.0;
inline constexpr double kLinAccelMin_mps2 = 0.3;
inline constexpr double kLinAccelMax_mps2 = 3.0;
inline constexpr double kLinDecelMin_mps2 = 0.3;
inline constexpr double kLinDecelMax_mps2 = 6.0;
inline constexpr double kLatAccelMin_mps2 = 1.0;
inline constexpr double kLatAccelMax_mps2 = 12.75;
inline constexpr double kAngAccelMin_radps2 = 0.5;
inline constexpr double kAngAccelMax_radps2 = 5.1;
}  // namespace spec_range

/// LIN_VEL saturated to [-7, 45] m/s.
constexpr Limited saturate_lin_vel(double lin_vel_mps) noexcept {
  return clamp_to(lin_vel_mps, spec_range::kLinVelMin_mps, spec_range::kLinVelMax_mps);
}

/// One config field after intake.
struct ConfigField {
  double value = 0.0;
  bool saturated = false;  ///< the wire value lay outside [lo, hi]
  bool defaulted = false;  ///< the wire value was 0 (or not finite): the default applies
};

/// wire == 0 (or not a finite number) -> fallback; else wire clamped to [lo, hi].
inline ConfigField config_field(double wire, double lo, double hi, double fallback) noexcept {
  if (wire == 0.0 || !std::isfinite(wire)) return {fallback, false, true};
  const Limited c = clamp_to(wire, lo, hi);
  return {c.value, c.acted, false};
}

/// The four limits in force this step.
struct EffectiveConfig {
  double lin_accel_mps2 = 0.0;
  double lin_decel_mps2 = 0.0;
  double lat_accel_mps2 = 0.0;
  double ang_accel_radps2 = 0.0;
};

/// Applies config_field() to every field of cfg (all zeros when !fresh), the LIN_ACCEL default
/// read from the table at table_speed_mps (|SPEED_REF|). Records each field's flags in limits.
EffectiveConfig intake_config(const dbw::UlcCfg& cfg, bool fresh,
                              const params::ConfigDefaults& defaults, double table_speed_mps,
                              LimitFlags& limits) noexcept;

/// The intake stage's result: LIN_VEL and the four limits in force.
struct Intake {
  double lin_vel_mps = 0.0;  ///< LIN_VEL after saturation (0 without a fresh, valid command)
  EffectiveConfig config;    ///< LIN_ACCEL, LIN_DECEL, LAT_ACCEL, ANG_ACCEL in force
};

}  // namespace ulc::core
