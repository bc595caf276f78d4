// Fuzzes load_vehicle (the vehicle: section): any YAML loads into finite parameters within their
// documented ranges, or is refused with a ParamError naming the file and the field.
#include <cmath>

#include "fuzz/yaml_harness.hpp"
#include "ulc/params/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ulc::fuzz::load_yaml_input(
      data, size,
      [](const YAML::Node& root) { return ulc::params::load_vehicle(root, ulc::fuzz::kFuzzFile); },
      [](const ulc::params::VehicleParams& p) {
        ulc::fuzz::require(std::isfinite(p.wheelbase_m) && p.wheelbase_m >= 0.5, "wheelbase");
        ulc::fuzz::require(p.cg_to_front_axle_m <= p.wheelbase_m, "cg inside the wheelbase");
        ulc::fuzz::require(p.max_brake_torque_nm >= 1.0 && p.max_brake_torque_nm <= 12282.0,
                           "max brake torque within what the wire carries");
        ulc::fuzz::require(std::isfinite(p.mass_kg) && p.mass_kg > 0.0, "mass");
      });
}
