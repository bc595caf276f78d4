// Fuzzes load_controller (the controller: section): any YAML loads or is refused with a
// ParamError naming the file and the field; a loaded LIN_ACCEL table has increasing speeds.
#include "fuzz/yaml_harness.hpp"
#include "ulc/params/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ulc::fuzz::load_yaml_input(
      data, size,
      [](const YAML::Node& root) {
        return ulc::params::load_controller(root, ulc::fuzz::kFuzzFile);
      },
      [](const ulc::params::ControllerParams& p) {
        const ulc::params::LinAccelTable& t = p.defaults.lin_accel;
        ulc::fuzz::require(t.size >= 1 && t.size <= t.kMaxPoints, "table size");
        for (std::size_t i = 1; i < t.size; ++i) {
          ulc::fuzz::require(t.speed_mps[i] > t.speed_mps[i - 1], "table speeds increasing");
        }
      });
}
