#include <gtest/gtest.h>

#include "ulc/params/load.hpp"

namespace ulc::params {
namespace {

const std::string kControllerFile = std::string(ULC_SOURCE_DIR) + "/params/controller.yaml";

YAML::Node shipped() { return load_yaml_file(kControllerFile); }

std::string error_of(const YAML::Node& root) {
  try {
    load_controller(root, "test.yaml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadController, ShippedFileLoadsWithTheSpecDefaults) {
  const ControllerParams p = load_controller_file(kControllerFile);
  EXPECT_DOUBLE_EQ(p.timeouts.command_s, 0.1);
  EXPECT_DOUBLE_EQ(p.timeouts.config_s, 1.0);
  EXPECT_DOUBLE_EQ(p.defaults.lin_decel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(p.defaults.lat_accel_mps2, 4.0);
  EXPECT_DOUBLE_EQ(p.defaults.ang_accel_radps2, 1.0);
  ASSERT_EQ(p.defaults.lin_accel.size, 5u);
  EXPECT_DOUBLE_EQ(p.defaults.lin_accel.speed_mps[2], 10.0);
  EXPECT_DOUBLE_EQ(p.defaults.lin_accel.accel_mps2[2], 1.2);
  EXPECT_TRUE(p.speed_control.wheel_speed_signed);
  EXPECT_DOUBLE_EQ(p.supervisor.clear_grace_s, 0.2);
  EXPECT_EQ(p.supervisor.release_cycles, 5);
}

TEST(LoadController, ShippedFileMatchesTheStructDefaults) {
  // The struct defaults document the shipped values; keep the two in step.
  const ControllerParams f = load_controller_file(kControllerFile);
  const ControllerParams d;
  EXPECT_DOUBLE_EQ(f.speed_reference.jerk_mps3, d.speed_reference.jerk_mps3);
  EXPECT_DOUBLE_EQ(f.speed_reference.approach_jerk_mps3, d.speed_reference.approach_jerk_mps3);
  EXPECT_DOUBLE_EQ(f.speed_control.kp_per_s, d.speed_control.kp_per_s);
  EXPECT_DOUBLE_EQ(f.speed_control.feedforward_lead_s, d.speed_control.feedforward_lead_s);
  EXPECT_DOUBLE_EQ(f.speed_control.powertrain_lag_s, d.speed_control.powertrain_lag_s);
  EXPECT_DOUBLE_EQ(f.speed_control.brake_lag_s, d.speed_control.brake_lag_s);
  EXPECT_DOUBLE_EQ(f.speed_control.light_mass_ratio, d.speed_control.light_mass_ratio);
  EXPECT_DOUBLE_EQ(f.speed_control.torque_response_s, d.speed_control.torque_response_s);
  EXPECT_DOUBLE_EQ(f.speed_control.grade_filter_s, d.speed_control.grade_filter_s);
  EXPECT_DOUBLE_EQ(f.speed_control.grade_min_speed_mps, d.speed_control.grade_min_speed_mps);
  EXPECT_DOUBLE_EQ(f.standstill.launch_release_s, d.standstill.launch_release_s);
  EXPECT_DOUBLE_EQ(f.timeouts.foreign_release_s, d.timeouts.foreign_release_s);
  EXPECT_DOUBLE_EQ(f.speed_control.ki_per_s2, d.speed_control.ki_per_s2);
  EXPECT_DOUBLE_EQ(f.standstill.hold_brake_torque_nm, d.standstill.hold_brake_torque_nm);
  EXPECT_DOUBLE_EQ(f.steering.yaw_feedback_ki_per_s, d.steering.yaw_feedback_ki_per_s);
  EXPECT_DOUBLE_EQ(f.steering.lead_time_s, d.steering.lead_time_s);
  EXPECT_DOUBLE_EQ(f.tracking.loose_error_mps, d.tracking.loose_error_mps);
  ASSERT_EQ(f.defaults.lin_accel.size, d.defaults.lin_accel.size);
  for (std::size_t i = 0; i < d.defaults.lin_accel.size; ++i) {
    EXPECT_DOUBLE_EQ(f.defaults.lin_accel.speed_mps[i], d.defaults.lin_accel.speed_mps[i]);
    EXPECT_DOUBLE_EQ(f.defaults.lin_accel.accel_mps2[i], d.defaults.lin_accel.accel_mps2[i]);
  }
}

TEST(LoadController, OutOfRangeFieldNamesFieldValueAndRange) {
  YAML::Node root = shipped();
  root["controller"]["timeouts"]["command_s"] = 5.0;
  EXPECT_EQ(error_of(root), "test.yaml: controller.timeouts.command_s = 5 is outside [0.02, 1] s");
}

TEST(LoadController, MissingFieldIsNamed) {
  YAML::Node root = shipped();
  root["controller"]["speed_control"].remove("kp_per_s");
  EXPECT_EQ(error_of(root), "test.yaml: controller.speed_control.kp_per_s is missing");
}

TEST(LoadController, MissingSectionIsNamed) {
  YAML::Node root = shipped();
  root["controller"].remove("steering");
  EXPECT_EQ(error_of(root), "test.yaml: missing section controller.steering");
}

TEST(LoadController, MisspeltFieldIsRejected) {
  YAML::Node root = shipped();
  root["controller"]["tracking"]["tight_hold"] = 0.5;
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.tracking.tight_hold is not a known field (misspelt?)");
}

TEST(LoadController, UnknownSectionIsRejected) {
  YAML::Node root = shipped();
  root["controller"]["gains"]["kp"] = 1.0;
  EXPECT_EQ(error_of(root), "test.yaml: controller.gains is not a known field (misspelt?)");
}

TEST(LoadController, NonBooleanFlagIsRejected) {
  YAML::Node root = shipped();
  root["controller"]["speed_control"]["wheel_speed_signed"] = "maybe";
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.speed_control.wheel_speed_signed = 'maybe' is not true or false");
}

TEST(LoadController, LinAccelTableSpeedsMustIncrease) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"][2][0] = 4.0;
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.defaults.lin_accel_table[2] speed = 4 must be greater than "
            "the previous 5 m/s");
}

TEST(LoadController, LinAccelTableAccelMustBeCommandable) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"][0][1] = 3.5;
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.defaults.lin_accel_table[0] accel = 3.5 is outside [0.3, 3] "
            "m/s^2");
}

TEST(LoadController, LinAccelTableEntriesArePairs) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"][1] = YAML::Load("[5.0]");
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.defaults.lin_accel_table[1] must be a pair [speed_mps, "
            "accel_mps2] of finite numbers");
}

TEST(LoadController, LinAccelTableMustNotBeEmpty) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"] = YAML::Load("[]");
  EXPECT_EQ(error_of(root),
            "test.yaml: controller.defaults.lin_accel_table must be a list of 1 to 16 "
            "[speed_mps, accel_mps2] pairs");
}

TEST(LoadController, MaxDtBelowPeriodIsRejected) {
  YAML::Node root = shipped();
  root["controller"]["timing"]["max_dt_s"] = 0.01;
  EXPECT_EQ(error_of(root), "test.yaml: controller.timing.max_dt_s = 0.01 is outside [0.02, 1] s");
}

/// The error of the shipped file with controller.defaults.lin_accel_table replaced by `table`.
std::string lin_accel_table_error(const char* table) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"] = YAML::Load(table);
  return error_of(root);
}

TEST(LoadController, LinAccelTableMustBeAListOfAtMostSixteenPairs) {
  const std::string want =
      "test.yaml: controller.defaults.lin_accel_table must be a list of 1 to 16 [speed_mps, accel_mps2] pairs";
  EXPECT_EQ(lin_accel_table_error("1.5"), want);
  EXPECT_EQ(lin_accel_table_error("{a: 1}"), want);
  std::string seventeen = "[";
  for (int i = 0; i < 17; ++i) seventeen += (i ? ", [" : "[") + std::to_string(i) + ", 1.0]";
  EXPECT_EQ(lin_accel_table_error((seventeen + "]").c_str()), want);
  std::string sixteen = "[";
  for (int i = 0; i < 16; ++i) sixteen += (i ? ", [" : "[") + std::to_string(i) + ", 1.0]";
  EXPECT_EQ(lin_accel_table_error((sixteen + "]").c_str()), "");
}

TEST(LoadController, LinAccelTableEntriesAreFiniteNumberPairs) {
  const std::string want =
      "test.yaml: controller.defaults.lin_accel_table[0] must be a pair [speed_mps, accel_mps2] of finite numbers";
  EXPECT_EQ(lin_accel_table_error("[1.0]"), want);               // not a pair
  EXPECT_EQ(lin_accel_table_error("[[0, 1, 2]]"), want);         // three
  EXPECT_EQ(lin_accel_table_error("[[fast, 1.0]]"), want);       // speed not a number
  EXPECT_EQ(lin_accel_table_error("[[0, quick]]"), want);        // accel not a number
  EXPECT_EQ(lin_accel_table_error("[[.inf, 1.0]]"), want);       // speed not finite
  EXPECT_EQ(lin_accel_table_error("[[0, .nan]]"), want);         // accel not finite
}

TEST(LoadController, LinAccelTableSpeedsLieInZeroToFortyFiveMetresPerSecond) {
  EXPECT_EQ(lin_accel_table_error("[[-1, 1.0]]"),
            "test.yaml: controller.defaults.lin_accel_table[0] speed = -1 is outside [0, 45] m/s");
  EXPECT_EQ(lin_accel_table_error("[[0, 1.0], [46, 1.0]]"),
            "test.yaml: controller.defaults.lin_accel_table[1] speed = 46 is outside [0, 45] m/s");
  EXPECT_EQ(lin_accel_table_error("[[0, 1.0], [45, 1.0]]"), "");
}

TEST(LoadController, LinAccelTableEqualSpeedsAreNotIncreasing) {
  EXPECT_EQ(lin_accel_table_error("[[0, 1.0], [5, 1.0], [5, 1.2]]"),
            "test.yaml: controller.defaults.lin_accel_table[2] speed = 5 must be greater than the previous 5 m/s");
}

TEST(LoadController, LinAccelTableAccelBelowTheCommandableMinimumIsNamed) {
  EXPECT_EQ(lin_accel_table_error("[[0, 0.2]]"),
            "test.yaml: controller.defaults.lin_accel_table[0] accel = 0.2 is outside [0.3, 3] m/s^2");
}

TEST(LoadController, AShorterLinAccelTableLeavesNoStalePointsBehind) {
  YAML::Node root = shipped();
  root["controller"]["defaults"]["lin_accel_table"] = YAML::Load("[[0, 2.0], [8, 1.0]]");
  const ControllerParams p = load_controller(root, "test.yaml");
  ASSERT_EQ(p.defaults.lin_accel.size, 2u);
  EXPECT_DOUBLE_EQ(p.defaults.lin_accel.speed_mps[1], 8.0);
  EXPECT_DOUBLE_EQ(p.defaults.lin_accel.accel_mps2[0], 2.0);
  for (std::size_t i = 2; i < LinAccelTable::kMaxPoints; ++i) {
    EXPECT_EQ(p.defaults.lin_accel.speed_mps[i], 0.0) << i;
    EXPECT_EQ(p.defaults.lin_accel.accel_mps2[i], 0.0) << i;
  }
}

TEST(LoadController, TheControllerSectionMustBeAMapping) {
  EXPECT_EQ(error_of(YAML::Load("controller: 3")), "test.yaml: controller must be a mapping of fields");
  EXPECT_EQ(error_of(YAML::Load("other: {}")), "test.yaml: missing section controller");
}

TEST(LoadController, AReleaseCountThatIsNotWholeIsNamed) {
  YAML::Node root = shipped();
  root["controller"]["supervisor"]["release_cycles"] = 2.5;
  EXPECT_EQ(error_of(root), "test.yaml: controller.supervisor.release_cycles = '2.5' is not a whole number");
  root["controller"]["supervisor"]["release_cycles"] = 0;
  EXPECT_EQ(error_of(root), "test.yaml: controller.supervisor.release_cycles = 0 is outside [1, 100]");
}

TEST(LoadController, ForeignReleaseLongerThanTheForeignCommandTimeoutIsRejected) {
  YAML::Node root = shipped();
  root["controller"]["timeouts"]["foreign_command_s"] = 0.1;
  root["controller"]["timeouts"]["foreign_release_s"] = 0.2;
  EXPECT_EQ(error_of(root), "test.yaml: controller.timeouts.foreign_release_s = 0.2 is outside [0.02, 0.1] s");
}

TEST(LoadController, AnUnknownFieldInAnySectionIsRejected) {
  for (const char* section : {"timing", "timeouts", "defaults", "speed_reference", "tracking", "speed_control",
                              "standstill", "shift", "steering", "supervisor"}) {
    YAML::Node root = shipped();
    root["controller"][section]["bogus_field"] = 1;
    EXPECT_EQ(error_of(root), std::string("test.yaml: controller.") + section +
                                  ".bogus_field is not a known field (misspelt?)");
  }
}

}  // namespace
}  // namespace ulc::params
