// Fuzzes load_sim (the sim: section of the vehicle file): any YAML loads or is refused with a
// ParamError naming the file and the field.
#include "fuzz/yaml_harness.hpp"
#include "ulc/params/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ulc::fuzz::load_yaml_input(
      data, size,
      [](const YAML::Node& root) { return ulc::params::load_sim(root, ulc::fuzz::kFuzzFile); },
      [](const ulc::params::SimParams&) {});
}
