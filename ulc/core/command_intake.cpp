#include "ulc/core/command_intake.hpp"

#include <cmath>

namespace ulc::core {

EffectiveConfig intake_config(const dbw::UlcCfg& cfg, bool fresh,
                              const params::ConfigDefaults& defaults, double table_speed_mps,
                              LimitFlags& limits) noexcept {
  const dbw::UlcCfg wire = fresh ? cfg : dbw::UlcCfg{};
  namespace r = spec_range;
  // The table is read only when its value is used (a LIN_ACCEL of 0 or not finite).
  const bool lin_accel_default = wire.lin_accel_mps2 == 0.0 || !std::isfinite(wire.lin_accel_mps2);
  const ConfigField la =
      config_field(wire.lin_accel_mps2, r::kLinAccelMin_mps2, r::kLinAccelMax_mps2,
                   lin_accel_default ? interpolate(defaults.lin_accel, std::fabs(table_speed_mps)) : 0.0);
  const ConfigField ld = config_field(wire.lin_decel_mps2, r::kLinDecelMin_mps2,
                                      r::kLinDecelMax_mps2, defaults.lin_decel_mps2);
  const ConfigField lt = config_field(wire.lat_accel_mps2, r::kLatAccelMin_mps2,
                                      r::kLatAccelMax_mps2, defaults.lat_accel_mps2);
  const ConfigField aa = config_field(wire.ang_accel_radps2, r::kAngAccelMin_radps2,
                                      r::kAngAccelMax_radps2, defaults.ang_accel_radps2);
  limits.set(Limit::kLinAccelSaturated, la.saturated);
  limits.set(Limit::kLinAccelDefaulted, la.defaulted);
  limits.set(Limit::kLinDecelSaturated, ld.saturated);
  limits.set(Limit::kLinDecelDefaulted, ld.defaulted);
  limits.set(Limit::kLatAccelSaturated, lt.saturated);
  limits.set(Limit::kLatAccelDefaulted, lt.defaulted);
  limits.set(Limit::kAngAccelSaturated, aa.saturated);
  limits.set(Limit::kAngAccelDefaulted, aa.defaulted);
  return {la.value, ld.value, lt.value, aa.value};
}

}  // namespace ulc::core
