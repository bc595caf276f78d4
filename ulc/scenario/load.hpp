#pragma once
// Scenario files (params/scenarios/*.yaml) into Scenario. Every field is range-checked with
// ulc/params Section: a missing, malformed, out-of-range or unknown field throws
// params::ParamError naming the file, the field (e.g. "scenario.commands[2].lin_vel_mps"), the
// value and the allowed range. The format is documented in docs/scenarios.md.

#include <string>
#include <vector>

#include "ulc/params/yaml_fields.hpp"
#include "ulc/scenario/scenario.hpp"

namespace ulc::scenario {

/// Reads the `scenario:` section of root; `file` names it in errors and gives the default name.
Scenario load_scenario(const YAML::Node& root, const std::string& file);
Scenario load_scenario_file(const std::string& path);

/// `name_or_file` as given to --scenario: an existing file is taken as it is; otherwise it is a
/// scenario name, looked up as <dir>/<name>.yaml. Throws ParamError listing the names in dir
/// when neither exists.
std::string resolve_scenario_path(const std::string& name_or_file, const std::string& dir);

/// The scenario names (file stems of *.yaml) in dir, sorted.
std::vector<std::string> list_scenarios(const std::string& dir);

}  // namespace ulc::scenario
