#pragma once
// Shared helpers of the ulc._ulc extension (python/src/*.cpp). docs/python.md documents the
// Python API; each bind_* function adds one area of it to the module.

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>

#include "ulc/common/can_frame.hpp"

namespace ulc::python {

namespace py = pybind11;

/// The parts one after another (error messages built inside loops, without temporaries).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

/// Frame payload from Python bytes: at most 8 bytes, DLC = its length. Throws ValueError
/// naming the id and the length otherwise.
CanFrame make_frame(std::uint32_t can_id, const py::bytes& data);
/// The payload of a frame as Python bytes (its DLC bytes).
py::bytes payload(const CanFrame& frame);

/// The parameter files' directory the extension was built with (the repository's params/).
const char* default_params_dir() noexcept;

void bind_dbw(py::module_& m);
void bind_core(py::module_& m);
void bind_sim(py::module_& m);
void bind_run(py::module_& m);

}  // namespace ulc::python

#include <vector>

#include <yaml-cpp/yaml.h>

#include "ulc/params/controller.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"
#include "ulc/scenario/scenario.hpp"

namespace ulc::python {

/// Parameter overrides from Python: {"vehicle.mass_kg": 2500, "sim.longitudinal.mass_kg": 2600,
/// "controller.<path>": x, "scenario.<path>": x, "config.lin_accel_mps2": x}. A path names a
/// field of the YAML file (vehicle. and sim. the vehicle file, controller. the controller file,
/// scenario. the scenario file; list items by index, "scenario.configs.0.lin_accel_mps2").
/// config.<field> sets that field of every 0x077 entry of the scenario (lin_accel_mps2,
/// lin_decel_mps2, lat_accel_mps2, ang_accel_radps2). The loaders then range-check as usual.
struct Override {
  std::string path;
  YAML::Node value;
};
std::vector<Override> overrides_from(const py::object& overrides);

struct ParamFiles {
  std::string vehicle;     ///< e.g. <params>/pacifica.yaml
  std::string controller;  ///< e.g. <params>/controller.yaml
};
/// The files, each defaulting ("" or None) to the one in the params directory.
ParamFiles param_files(const py::object& vehicle_file, const py::object& controller_file);

struct Loaded {
  params::VehicleParams vehicle;
  params::SimParams sim;
  params::ControllerParams controller;
};
/// Loads both files with the vehicle., sim. and controller. overrides. Every override's prefix
/// must be in `allowed`, else ValueError naming it and the allowed prefixes.
Loaded load_params(const ParamFiles& files, const std::vector<Override>& overrides,
                   const std::vector<std::string>& allowed);
/// Loads a scenario (a name in scenarios_dir or a file) with the scenario. and config.
/// overrides.
scenario::Scenario load_scenario(const std::string& name_or_file, const std::string& scenarios_dir,
                                 const std::vector<Override>& overrides);

}  // namespace ulc::python
