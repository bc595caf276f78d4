// ulc._ulc: parameter files and scenarios with overrides from Python (bindings.hpp).

#include <cmath>
#include <cstddef>
#include <string>

#include "python/src/bindings.hpp"
#include "ulc/params/load.hpp"
#include "ulc/params/yaml_fields.hpp"
#include "ulc/scenario/load.hpp"

namespace ulc::python {
namespace {

std::string prefix_of(const std::string& path) { return path.substr(0, path.find('.')); }
std::string rest_of(const std::string& path) {
  const std::size_t dot = path.find('.');
  return dot == std::string::npos ? std::string() : path.substr(dot + 1);
}

/// Sets the existing field at the dotted `path` under `root` (mappings by key, lists by index).
void apply(const YAML::Node& root, const std::string& file, const std::string& path, const YAML::Node& value) {
  YAML::Node cur = root;  // shares the tree: writes through cur change it
  std::size_t start = 0;
  std::string walked;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    walked.append(cat(walked.empty() ? "" : ".", part));
    YAML::Node next;
    if (cur.IsSequence()) {
      std::size_t index = 0;
      try {
        index = std::stoul(part);
      } catch (const std::exception&) {
        throw py::value_error(cat("override ", path, ": ", walked, " is a list, index it with a number"));
      }
      if (index >= cur.size()) {
        throw py::value_error(cat("override ", path, ": ", walked, " is out of range (the list has ",
                                  std::to_string(cur.size()), " items in ", file, ")"));
      }
      next = cur[index];
    } else {
      const YAML::Node& const_cur = cur;
      if (!cur.IsMap() || !const_cur[part]) {
        throw py::value_error(cat("override ", path, ": no field ", walked, " in ", file));
      }
      next = cur[part];
    }
    if (dot == std::string::npos) {
      if (!next.IsScalar()) {
        throw py::value_error(cat("override ", path, ": ", walked, " is not a single value in ", file));
      }
      next = value;
      return;
    }
    cur.reset(next);  // re-point, not assign: Node assignment would overwrite the tree
    start = dot + 1;
  }
}

void check_allowed(const std::vector<Override>& overrides, const std::vector<std::string>& allowed) {
  for (const Override& o : overrides) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || prefix_of(o.path) == a;
    if (!ok || rest_of(o.path).empty()) {
      std::string list;
      for (const std::string& a : allowed) list.append(cat(list.empty() ? "" : ", ", a, ".<field>"));
      throw py::value_error(cat("override '", o.path, "' is not one of ", list));
    }
  }
}

}  // namespace

std::vector<Override> overrides_from(const py::object& overrides) {
  std::vector<Override> out;
  if (overrides.is_none()) return out;
  for (const auto& [k, v] : overrides.cast<py::dict>()) {
    Override o;
    o.path = py::str(k);
    if (py::isinstance<py::bool_>(v)) {
      o.value = YAML::Node(v.cast<bool>());
    } else if (py::isinstance<py::int_>(v)) {
      o.value = YAML::Node(v.cast<long long>());
    } else if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
      o.value = YAML::Node(v.cast<double>());
    } else if (py::isinstance<py::str>(v)) {
      o.value = YAML::Node(v.cast<std::string>());
    } else {
      throw py::type_error(cat("override ", o.path, ": ", py::repr(v).cast<std::string>(),
                               " is not a number, bool or string"));
    }
    out.push_back(o);
  }
  return out;
}

ParamFiles param_files(const py::object& vehicle_file, const py::object& controller_file) {
  const std::string dir = default_params_dir();
  ParamFiles f;
  f.vehicle = vehicle_file.is_none() ? dir + "/pacifica.yaml" : py::str(vehicle_file).cast<std::string>();
  f.controller =
      controller_file.is_none() ? dir + "/controller.yaml" : py::str(controller_file).cast<std::string>();
  return f;
}

Loaded load_params(const ParamFiles& files, const std::vector<Override>& overrides,
                   const std::vector<std::string>& allowed) {
  check_allowed(overrides, allowed);
  std::vector<Override> mine;
  for (const Override& o : overrides) {
    const std::string p = prefix_of(o.path);
    if (p == "vehicle" || p == "sim" || p == "controller") mine.push_back(o);
  }
  YAML::Node vehicle_root = params::load_yaml_file(files.vehicle);
  YAML::Node controller_root = params::load_yaml_file(files.controller);
  for (const Override& o : mine) {
    const bool controller = prefix_of(o.path) == "controller";
    apply(controller ? controller_root : vehicle_root, controller ? files.controller : files.vehicle, o.path,
          o.value);
  }
  Loaded l;
  l.vehicle = params::load_vehicle(vehicle_root, files.vehicle);
  l.sim = params::load_sim(vehicle_root, files.vehicle);
  l.controller = params::load_controller(controller_root, files.controller);
  return l;
}

scenario::Scenario load_scenario(const std::string& name_or_file, const std::string& scenarios_dir,
                                 const std::vector<Override>& overrides) {
  const std::string file = scenario::resolve_scenario_path(name_or_file, scenarios_dir);
  YAML::Node root = params::load_yaml_file(file);
  for (const Override& o : overrides) {
    if (prefix_of(o.path) == "scenario") apply(root, file, o.path, o.value);
  }
  scenario::Scenario sc = scenario::load_scenario(root, file);
  for (const Override& o : overrides) {
    if (prefix_of(o.path) != "config") continue;
    const std::string field = rest_of(o.path);
    if (sc.configs.empty()) {
      throw py::value_error(cat("override ", o.path, ": scenario ", sc.name, " sends no config 0x077"));
    }
    double v = 0.0;
    if (!YAML::convert<double>::decode(o.value, v) || !std::isfinite(v) || v < 0.0) {
      throw py::value_error(cat("override ", o.path, " = ", o.value.as<std::string>(),
                                ": must be a finite number >= 0 (0 = the ULC's default)"));
    }
    for (scenario::Scenario::ConfigEntry& e : sc.configs) {
      if (field == "lin_accel_mps2") {
        e.cfg.lin_accel_mps2 = v;
      } else if (field == "lin_decel_mps2") {
        e.cfg.lin_decel_mps2 = v;
      } else if (field == "lat_accel_mps2") {
        e.cfg.lat_accel_mps2 = v;
      } else if (field == "ang_accel_radps2") {
        e.cfg.ang_accel_radps2 = v;
      } else {
        throw py::value_error(cat("override ", o.path,
                                  ": config fields are lin_accel_mps2, lin_decel_mps2, lat_accel_mps2, "
                                  "ang_accel_radps2"));
      }
    }
  }
  return sc;
}

}  // namespace ulc::python
