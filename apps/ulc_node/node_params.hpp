#pragma once
// --params DIR|FILE: where the vehicle, controller and simulator parameters and the scenarios
// come from.
//   DIR:  DIR/pacifica.yaml (vehicle: and sim: sections), DIR/controller.yaml (controller:),
//         scenarios in DIR/scenarios/
//   FILE: one YAML file holding the vehicle:, controller: and (for --sim) sim: sections;
//         scenarios in scenarios/ next to it
// Loading throws params::ParamError naming the file and the field (see ulc/params/load.hpp).

#include <string>

#include "ulc/params/controller.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::node {

struct NodeParams {
  std::string vehicle_file;
  std::string controller_file;
  std::string scenario_dir;
  params::VehicleParams vehicle;
  params::ControllerParams controller;
  params::SimParams sim;  ///< loaded only when with_sim
};

NodeParams load_node_params(const std::string& dir_or_file, bool with_sim);

}  // namespace ulc::node
