#include "apps/ulc_node/node_params.hpp"

#include <filesystem>

#include "ulc/params/load.hpp"

namespace ulc::node {

namespace fs = std::filesystem;

NodeParams load_node_params(const std::string& dir_or_file, bool with_sim) {
  NodeParams p;
  const fs::path path(dir_or_file);
  if (fs::is_directory(path)) {
    p.vehicle_file = (path / "pacifica.yaml").string();
    p.controller_file = (path / "controller.yaml").string();
    p.scenario_dir = (path / "scenarios").string();
  } else {
    p.vehicle_file = p.controller_file = path.string();
    p.scenario_dir = (path.parent_path() / "scenarios").string();
  }
  const YAML::Node vehicle_root = params::load_yaml_file(p.vehicle_file);
  p.vehicle = params::load_vehicle(vehicle_root, p.vehicle_file);
  if (with_sim) p.sim = params::load_sim(vehicle_root, p.vehicle_file);
  p.controller = params::load_controller(params::load_yaml_file(p.controller_file),
                                         p.controller_file);
  return p;
}

}  // namespace ulc::node
