#pragma once
// Loaders from YAML parameter files into the plain parameter structs.

#include <string>

#include "ulc/params/controller.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"
#include "ulc/params/yaml_fields.hpp"

namespace ulc::params {

/// Reads the `vehicle:` section of a vehicle file (e.g. params/pacifica.yaml).
/// Every field is required; a missing, malformed, out-of-range or unknown field throws
/// ParamError naming it, its value and its allowed range.
VehicleParams load_vehicle(const YAML::Node& root, const std::string& file);
VehicleParams load_vehicle_file(const std::string& path);

/// Reads the `sim:` section of a vehicle file: the simulator's truth (ulc/sim). Same rules as
/// load_vehicle: every field required and range-checked, unknown fields rejected.
SimParams load_sim(const YAML::Node& root, const std::string& file);
SimParams load_sim_file(const std::string& path);

/// Reads the `controller:` section of a controller file (e.g. params/controller.yaml): gains,
/// thresholds, timeouts and the ULC config defaults. Every field is required and range-checked
/// like load_vehicle(); the LIN_ACCEL table must have increasing speeds and accelerations within
/// LIN_ACCEL's saturated range [0.3, 3.0] m/s^2.
ControllerParams load_controller(const YAML::Node& root, const std::string& file);
ControllerParams load_controller_file(const std::string& path);

}  // namespace ulc::params
