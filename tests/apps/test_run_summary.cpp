#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/ulc_node/run_summary.hpp"
#include "ulc/version.hpp"

namespace ulc::node {
namespace {

TEST(ErrorStats, RmsAndLargestMagnitude) {
  ErrorStats e;
  e.add(3.0);
  e.add(-4.0);
  EXPECT_EQ(e.samples(), 2);
  EXPECT_DOUBLE_EQ(e.rms(), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(e.max_abs(), 4.0);
}

TEST(ErrorStats, NoSamplesIsZero) {
  EXPECT_EQ(ErrorStats{}.rms(), 0.0);
}

RunSummary sample() {
  RunSummary s;
  s.mode = "sim (fast)";
  s.source = "demo_drive";
  s.end_reason = "scenario end";
  s.duration_s = 50.0;
  s.cycles = 2505;
  s.have_truth = true;
  s.distance_m = 512.5;
  s.speed_error_mps.add(0.1);
  s.limit_cycles = {{"SPEED_REF LIN_ACCEL limit", 400}};
  s.bus.frames_received = 25000;
  s.bus.frames_rejected = 2;
  s.timing.step.p99_ns = 12'000;
  s.timing_simulated = true;
  return s;
}

TEST(RunSummary, JsonCarriesEveryNumberOfTheTable) {
  const nlohmann::json j = nlohmann::json::parse(summary_json(sample()));
  EXPECT_EQ(j["version"], ULC_VERSION);
  EXPECT_EQ(j["source"], "demo_drive");
  EXPECT_EQ(j["cycles"], 2505);
  EXPECT_DOUBLE_EQ(j["distance_m"].get<double>(), 512.5);
  EXPECT_DOUBLE_EQ(j["speed_error_mps"]["rms"].get<double>(), 0.1);
  EXPECT_EQ(j["limit_cycles"]["SPEED_REF LIN_ACCEL limit"], 400);
  EXPECT_EQ(j["frames"]["rejected"], 2);
  EXPECT_DOUBLE_EQ(j["loop"]["step"]["p99_us"].get<double>(), 12.0);
  EXPECT_EQ(j["loop"]["simulated"], true);
  EXPECT_FALSE(j.contains("record"));
}

TEST(RunSummary, WithoutTruthThereAreNoTrackingErrors) {
  RunSummary s = sample();
  s.have_truth = false;
  const nlohmann::json j = nlohmann::json::parse(summary_json(s));
  EXPECT_FALSE(j.contains("speed_error_mps"));
  EXPECT_FALSE(j.contains("distance_m"));
}

TEST(RunSummary, TableNamesTheRunAndTheFrames) {
  std::ostringstream out;
  print_summary_table(sample(), out);
  const std::string t = out.str();
  EXPECT_NE(t.find("sim (fast): demo_drive"), std::string::npos) << t;
  EXPECT_NE(t.find("512.5 m"), std::string::npos) << t;
  EXPECT_NE(t.find("25000 (0 used, 2 rejected"), std::string::npos) << t;
  EXPECT_NE(t.find("SPEED_REF LIN_ACCEL limit: 400"), std::string::npos) << t;
}

TEST(RunSummary, LcmCommandsAndTheIgnoredBusFramesAreReported) {
  RunSummary s = sample();
  s.commands.source = CommandSource::kLcm;
  s.commands.can_cmd_ignored = 12;
  s.commands.lcm_cmd = {2500, 2498, 2, 0};
  s.commands.lcm_cfg = {250, 250, 0, 0};
  s.lcm_input = true;
  s.lcm_command_channel = "ULC_COMMAND";
  s.lcm_config_channel = "ULC_CONFIG";
  s.lcm_last_rejection = "ULC_COMMAND: ulc_command_t.yaw_cmd = nan: must be a finite number";
  const nlohmann::json j = nlohmann::json::parse(summary_json(s));
  EXPECT_EQ(j["commands"]["source"], "lcm");
  EXPECT_EQ(j["commands"]["can_ignored"]["command"], 12);
  EXPECT_EQ(j["commands"]["lcm"]["command"]["used"], 2498);
  EXPECT_EQ(j["commands"]["lcm"]["command"]["rejected"], 2);
  EXPECT_EQ(j["commands"]["lcm"]["config_channel"], "ULC_CONFIG");
  EXPECT_EQ(j["commands"]["lcm"]["last_rejection"], s.lcm_last_rejection);
  std::ostringstream out;
  print_summary_table(s, out);
  const std::string t = out.str();
  EXPECT_NE(t.find("lcm (ULC_COMMAND, ULC_CONFIG)"), std::string::npos) << t;
  EXPECT_NE(t.find("2500 received (2498 used, 2 rejected, 0 ignored)"), std::string::npos) << t;
  EXPECT_NE(t.find("12 / 0"), std::string::npos) << t;
  EXPECT_NE(t.find("yaw_cmd = nan"), std::string::npos) << t;
}

TEST(RunSummary, WithoutLcmTheLcmPartIsNull) {
  const nlohmann::json j = nlohmann::json::parse(summary_json(sample()));
  EXPECT_EQ(j["commands"]["source"], "can");
  EXPECT_TRUE(j["commands"]["lcm"].is_null());
}

}  // namespace
}  // namespace ulc::node

namespace ulc::node {
namespace {

TEST(RunSummary, TheTableNamesTheVersion) {
  std::ostringstream out;
  print_summary_table(sample(), out);
  EXPECT_NE(out.str().find(std::string("ulc_node ") + ULC_VERSION + " summary"), std::string::npos)
      << out.str();
}

TEST(TelemetryBuilder, EveryMessageCarriesTheVersion) {
  TelemetryBuilder builder;
  const ulc_lcm::telemetry_t& m =
      builder.build(0, 0, core::Inputs{}, core::Outputs{}, CycleTiming{}, BusCounts{}, CommandCounts{});
  EXPECT_EQ(m.ulc_version, ULC_VERSION);
}

TEST(TelemetryBuilder, CarriesTheLinAccelCutsShare) {
  core::Outputs out;
  out.diag.speed.accel_cut_share = 0.9;
  out.diag.speed.accel_trim_up_mps2 = 0.2;
  TelemetryBuilder builder;
  const ulc_lcm::telemetry_t& m = builder.build(0, 0, core::Inputs{}, out, CycleTiming{}, BusCounts{}, CommandCounts{});
  EXPECT_EQ(m.speed_control.accel_cut_share, 0.9);
  EXPECT_EQ(m.speed_control.accel_trim_up_mps2, 0.2);
}

TEST(TelemetryBuilder, CarriesTheLoadEstimate) {
  core::Outputs out;
  out.diag.load.accel_gain = 1.15;
  out.diag.load.gain_sigma = 0.02;
  out.diag.load.applied_gain = 1.15;
  out.diag.load.mass_kg = 1950.0;
  out.diag.load.extra_drag_kgpm = 0.25;
  out.diag.load.learning = true;
  TelemetryBuilder builder;
  const ulc_lcm::telemetry_t& m = builder.build(0, 0, core::Inputs{}, out, CycleTiming{}, BusCounts{}, CommandCounts{});
  EXPECT_EQ(m.speed_control.accel_gain, 1.15);
  EXPECT_EQ(m.speed_control.accel_gain_sigma, 0.02);
  EXPECT_EQ(m.speed_control.accel_gain_applied, 1.15);
  EXPECT_EQ(m.speed_control.effective_mass_kg, 1950.0);
  EXPECT_EQ(m.speed_control.extra_drag_kgpm, 0.25);
  EXPECT_EQ(m.speed_control.load_learning, 1);
}

}  // namespace
}  // namespace ulc::node
