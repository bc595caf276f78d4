#include <gtest/gtest.h>

#include "ulc/params/load.hpp"

namespace ulc::params {
namespace {

const std::string kPacifica = std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml";

YAML::Node pacifica() { return load_yaml_file(kPacifica); }

std::string error_of(const YAML::Node& root) {
  try {
    load_vehicle(root, "test.yaml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadVehicle, ShippedPacificaFileLoadsWithTheDatasheetGeometry) {
  const VehicleParams p = load_vehicle_file(kPacifica);
  EXPECT_DOUBLE_EQ(p.wheelbase_m, 3.089);
  EXPECT_DOUBLE_EQ(p.steering_ratio, 16.2);
  EXPECT_DOUBLE_EQ(p.wheel_radius_m, 0.365);
  EXPECT_DOUBLE_EQ(p.max_steering_wheel_angle_deg, 550.0);
  EXPECT_DOUBLE_EQ(p.creep_torque_nm, 350.0);
  EXPECT_DOUBLE_EQ(p.creep_fade_speed_mps, 2.5);
}

TEST(LoadVehicle, OutOfRangeFieldNamesFieldValueAndRange) {
  YAML::Node root = pacifica();
  root["vehicle"]["wheelbase_m"] = -3.0;
  EXPECT_EQ(error_of(root), "test.yaml: vehicle.wheelbase_m = -3 is outside [0.5, 10] m");
}

TEST(LoadVehicle, MissingFieldIsNamed) {
  YAML::Node root = pacifica();
  root["vehicle"].remove("steering_ratio");
  EXPECT_EQ(error_of(root), "test.yaml: vehicle.steering_ratio is missing");
}

TEST(LoadVehicle, NonNumericFieldIsRejected) {
  YAML::Node root = pacifica();
  root["vehicle"]["mass_kg"] = "heavy";
  EXPECT_EQ(error_of(root), "test.yaml: vehicle.mass_kg = 'heavy' is not a finite number");
}

TEST(LoadVehicle, MisspeltFieldIsRejected) {
  YAML::Node root = pacifica();
  root["vehicle"]["wheelbse_m"] = 3.0;
  EXPECT_EQ(error_of(root), "test.yaml: vehicle.wheelbse_m is not a known field (misspelt?)");
}

TEST(LoadVehicle, MissingSectionIsNamed) {
  EXPECT_EQ(error_of(YAML::Load("other: {}")), "test.yaml: missing section vehicle");
}

TEST(LoadVehicle, SyntaxErrorNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("vehicle:\n  wheelbase_m: [1,\n", f);
  std::fclose(f);
  try {
    load_vehicle_file(path);
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": YAML syntax error at line"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ulc::params
