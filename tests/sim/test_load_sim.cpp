#include <gtest/gtest.h>

#include "harness.hpp"
#include "ulc/params/load.hpp"

namespace ulc::params {
namespace {

YAML::Node pacifica() { return load_yaml_file(sim::test::pacifica_file()); }

std::string error_of(const YAML::Node& root) {
  try {
    load_sim(root, "test.yaml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadSim, ShippedPacificaFileLoadsEveryField) {
  const SimParams p = load_sim_file(sim::test::pacifica_file());
  EXPECT_DOUBLE_EQ(p.longitudinal.mass_kg, 2300.0);
  EXPECT_DOUBLE_EQ(p.lateral.cornering_stiffness_front_npr, 150000.0);
  EXPECT_DOUBLE_EQ(p.steering.delay_s, 0.04);
  EXPECT_DOUBLE_EQ(p.modules.steer_override_torque_nm, 3.5);
  EXPECT_DOUBLE_EQ(p.modules.watchdog_brake_torque_nm, 925.0);
  EXPECT_TRUE(p.modules.watchdog_fault_on_disengage);
  EXPECT_DOUBLE_EQ(p.noise.wheel_speed_radps, 0.02);
  EXPECT_EQ(p.identity.vin, "2C4RC1BG0JR000001");
  EXPECT_EQ(p.identity.build_date, "2018-11-20");
  EXPECT_EQ(p.identity.mac, (std::array<std::uint8_t, 6>{{0x00, 0x1B, 0x21, 0x3A, 0x4C, 0x5D}}));
}

TEST(LoadSim, ShippedFileMatchesTheStructDefaults) {
  // docs/simulator.md lists the struct defaults; the shipped file must say the same.
  const SimParams file = load_sim_file(sim::test::pacifica_file());
  const SimParams def;
  EXPECT_EQ(file.longitudinal.mass_kg, def.longitudinal.mass_kg);
  EXPECT_EQ(file.longitudinal.powertrain_lag_s, def.longitudinal.powertrain_lag_s);
  EXPECT_EQ(file.longitudinal.brake_lag_s, def.longitudinal.brake_lag_s);
  EXPECT_EQ(file.lateral.yaw_inertia_kgm2, def.lateral.yaw_inertia_kgm2);
  EXPECT_EQ(file.lateral.cornering_stiffness_rear_npr, def.lateral.cornering_stiffness_rear_npr);
  EXPECT_EQ(file.steering.lag_s, def.steering.lag_s);
  EXPECT_EQ(file.modules.shift_min_brake_torque_nm, def.modules.shift_min_brake_torque_nm);
  EXPECT_EQ(file.noise.steering_angle_deg, def.noise.steering_angle_deg);
  EXPECT_EQ(file.identity.vin, def.identity.vin);
  EXPECT_EQ(file.identity.mac, def.identity.mac);
}

TEST(LoadSim, OutOfRangeFieldNamesFieldValueAndRange) {
  YAML::Node root = pacifica();
  root["sim"]["longitudinal"]["brake_lag_s"] = 7.0;
  EXPECT_EQ(error_of(root), "test.yaml: sim.longitudinal.brake_lag_s = 7 is outside [0, 5] s");
}

TEST(LoadSim, BlendBandMustNotBeInverted) {
  YAML::Node root = pacifica();
  root["sim"]["lateral"]["dynamic_above_mps"] = 2.0;
  EXPECT_EQ(error_of(root), "test.yaml: sim.lateral.dynamic_above_mps = 2 is outside [3, 30] m/s");
}

TEST(LoadSim, MissingFieldIsNamed) {
  YAML::Node root = pacifica();
  root["sim"]["modules"].remove("steer_override_torque_nm");
  EXPECT_EQ(error_of(root), "test.yaml: sim.modules.steer_override_torque_nm is missing");
}

TEST(LoadSim, MisspeltFieldIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["noise"]["wheel_sped_radps"] = 0.1;
  EXPECT_EQ(error_of(root), "test.yaml: sim.noise.wheel_sped_radps is not a known field (misspelt?)");
}

TEST(LoadSim, UnknownSubsectionIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["tyres"]["mu"] = 1.0;
  EXPECT_EQ(error_of(root), "test.yaml: sim.tyres is not a known field (misspelt?)");
}

TEST(LoadSim, MissingSectionIsNamed) {
  YAML::Node root = pacifica();
  root.remove("sim");
  EXPECT_EQ(error_of(root), "test.yaml: missing section sim");
}

TEST(LoadSim, VinOfWrongLengthIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["vin"] = "2C4RC1BG0JR00001";
  EXPECT_EQ(error_of(root),
            "test.yaml: sim.identity.vin = '2C4RC1BG0JR00001' must have 17 characters, has 16");
}

TEST(LoadSim, VinWithLetterOIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["vin"] = "2C4RC1BG0JR00000O";
  EXPECT_EQ(error_of(root),
            "test.yaml: sim.identity.vin = '2C4RC1BG0JR00000O' holds 'O'; a VIN uses 0-9 and A-Z "
            "without I, O, Q");
}

TEST(LoadSim, BadMacIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["mac"] = "00:1B:21:3A:4C";
  EXPECT_EQ(error_of(root),
            "test.yaml: sim.identity.mac = '00:1B:21:3A:4C' is not a MAC address like 00:1B:21:3A:4C:5D");
}

TEST(LoadSim, BuildDateOfWrongLengthIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["build_date"] = "2018-1-20";
  EXPECT_EQ(error_of(root),
            "test.yaml: sim.identity.build_date = '2018-1-20' must have 10 characters (YYYY-MM-DD), has 9");
}

TEST(LoadSim, NonBooleanFlagIsRejected) {
  YAML::Node root = pacifica();
  root["sim"]["modules"]["watchdog_fault_on_disengage"] = "sometimes";
  EXPECT_EQ(error_of(root),
            "test.yaml: sim.modules.watchdog_fault_on_disengage = 'sometimes' is not true or false");
}

/// The error of the shipped file with sim.identity.KEY set to `value`.
std::string identity_error(const char* key, const std::string& value) {
  YAML::Node root = pacifica();
  root["sim"]["identity"][key] = value;
  return error_of(root);
}

TEST(LoadSim, VinCharactersOutsideIso3779AreNamed) {
  // ISO 3779: 0-9 and A-Z without I, O, Q. The 11th character replaced by each bad one.
  for (const char bad : {'I', 'Q', 'a', 'z', '/', ':', '@', '[', '-'}) {
    std::string v = "2C4RC1BG0JR000001";
    v[10] = bad;
    EXPECT_EQ(identity_error("vin", v), "test.yaml: sim.identity.vin = '" + v + "' holds '" + std::string(1, bad) +
                                            "'; a VIN uses 0-9 and A-Z without I, O, Q")
        << bad;
  }
  // The edges of the allowed ranges are accepted.
  EXPECT_EQ(identity_error("vin", "09AHJNPRZ09AHJNPZ"), "");
}

TEST(LoadSim, BuildDateMustBePrintableAscii) {
  for (const char bad : {'\x1f', '\x7f', '\n'}) {
    std::string v = "2018-11-20";
    v[4] = bad;
    EXPECT_EQ(identity_error("build_date", v),
              "test.yaml: sim.identity.build_date = '" + v + "' must be printable ASCII")
        << static_cast<int>(bad);
  }
  EXPECT_EQ(identity_error("build_date", " ~18-11-20"), "");  // 0x20 and 0x7E are printable
}

TEST(LoadSim, MacAcceptsEitherCaseOfHexDigits) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["mac"] = "0a:Bc:fF:09:e0:D1";
  const SimParams p = load_sim(root, "test.yaml");
  EXPECT_EQ(p.identity.mac, (std::array<std::uint8_t, 6>{{0x0A, 0xBC, 0xFF, 0x09, 0xE0, 0xD1}}));
}

TEST(LoadSim, MacWithANonHexDigitOrAWrongSeparatorIsRejected) {
  for (const char* bad : {"G0:1B:21:3A:4C:5D", "0G:1B:21:3A:4C:5D", "00:1B:21:3A:4C:5g", "00-1B-21-3A-4C-5D",
                          "00:1B:21:3A:4C:5D:", "00:1B:21:3A:4C5D0", "/0:1B:21:3A:4C:5D", ":0:1B:21:3A:4C:5D"}) {
    EXPECT_EQ(identity_error("mac", bad), std::string("test.yaml: sim.identity.mac = '") + bad +
                                              "' is not a MAC address like 00:1B:21:3A:4C:5D")
        << bad;
  }
}

TEST(LoadSim, FirmwareVersionFieldsAreSixteenBitWholeNumbers) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["firmware_build"] = 65536;
  EXPECT_EQ(error_of(root), "test.yaml: sim.identity.firmware_build = 65536 is outside [0, 65535]");
  root = pacifica();
  root["sim"]["identity"]["firmware_major"] = -1;
  EXPECT_EQ(error_of(root), "test.yaml: sim.identity.firmware_major = -1 is outside [0, 65535]");
}

TEST(LoadSim, IdentityTextFieldsMustBeStrings) {
  YAML::Node root = pacifica();
  root["sim"]["identity"]["vin"] = YAML::Load("[1, 2]");
  EXPECT_EQ(error_of(root), "test.yaml: sim.identity.vin must be a string");
}

TEST(LoadSim, AnUnknownFieldInAnySectionIsRejected) {
  for (const char* section : {"longitudinal", "lateral", "steering", "modules", "noise", "identity"}) {
    YAML::Node root = pacifica();
    root["sim"][section]["bogus_field"] = 1;
    EXPECT_EQ(error_of(root), std::string("test.yaml: sim.") + section + ".bogus_field is not a known field (misspelt?)");
  }
}

}  // namespace
}  // namespace ulc::params
