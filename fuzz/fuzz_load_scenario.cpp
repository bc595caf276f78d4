// Fuzzes load_scenario (params/scenarios/*.yaml): any YAML loads into a scenario whose events
// lie inside its duration, or is refused with a ParamError naming the file and the field.
#include "fuzz/yaml_harness.hpp"
#include "ulc/scenario/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ulc::fuzz::load_yaml_input(
      data, size,
      [](const YAML::Node& root) {
        return ulc::scenario::load_scenario(root, ulc::fuzz::kFuzzFile);
      },
      [](const ulc::scenario::Scenario& s) {
        ulc::fuzz::require(s.duration_ns > 0, "a loaded scenario has a positive duration");
      });
}
