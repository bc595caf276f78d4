#pragma once
// Loaders from YAML parameter files into the plain parameter structs.

#include <string>

#include "ulc/params/vehicle.hpp"
#include "ulc/params/yaml_fields.hpp"

namespace ulc::params {

/// Reads the `vehicle:` section of a vehicle file (e.g. params/pacifica.yaml).
/// Every field is required; a missing, malformed, out-of-range or unknown field throws
/// ParamError naming it, its value and its allowed range.
VehicleParams load_vehicle(const YAML::Node& root, const std::string& file);
VehicleParams load_vehicle_file(const std::string& path);

}  // namespace ulc::params
