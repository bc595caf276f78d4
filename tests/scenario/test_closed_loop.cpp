// The runner's closed loop and its outputs, driven by the baseline (which needs no tuning).

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/ulc_scenarios/closed_loop.hpp"
#include "apps/ulc_scenarios/goal_exceptions.hpp"
#include "apps/ulc_scenarios/results.hpp"
#include "ulc/baseline/twist_controller.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"
#include "ulc/scenario/load.hpp"

namespace ulc::runner {
namespace {

const std::string kRoot = ULC_SOURCE_DIR;

RunSetup pacifica_setup() {
  RunSetup s;
  s.vehicle = params::load_vehicle_file(kRoot + "/params/pacifica.yaml");
  s.sim = params::load_sim_file(kRoot + "/params/pacifica.yaml");
  s.score.lin_accel_table = params::load_controller_file(kRoot + "/params/controller.yaml").defaults.lin_accel;
  return s;
}

scenario::Scenario shipped(const std::string& name) {
  return scenario::load_scenario_file(kRoot + "/params/scenarios/" + name + ".yaml");
}

TEST(ClosedLoop, BaselineDrivesTheSpeedStepsAndStopsWithCleanPlumbing) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  const scenario::Scenario sc = shipped("speed_steps");
  const RunResult r = run_closed_loop(sc, ctl, setup);
  EXPECT_EQ(r.controller, "baseline");
  ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(sc.duration_ns / kCycleNs));
  EXPECT_EQ(r.frames_rejected_by_car, 0u);
  EXPECT_EQ(r.frames_rejected_by_controller, 0u);
  EXPECT_EQ(r.frames_refused_by_encoder, 0u);
  EXPECT_EQ(r.player_encode_errors, 0u);
  // It left park, reached 25 m/s and stopped again (25 m/s for a moment at ~30 s).
  double peak = 0.0;
  for (const TraceRow& row : r.trace) peak = std::max(peak, row.sample.speed_mps);
  EXPECT_GT(peak, 24.0);
  EXPECT_LT(r.scores.final_speed_mps, 0.05);
  EXPECT_TRUE(r.scores.speed_compared);
  EXPECT_FALSE(r.scores.yaw_compared);  // a straight line: scored, not compared
}

TEST(ClosedLoop, SameSeedSameScores) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  const scenario::Scenario sc = shipped("double_lane_change");
  const RunResult a = run_closed_loop(sc, ctl, setup);
  const RunResult b = run_closed_loop(sc, ctl, setup);
  EXPECT_EQ(a.scores.speed_rms_error_mps, b.scores.speed_rms_error_mps);
  EXPECT_EQ(a.scores.yaw_rate_rms_error_radps, b.scores.yaw_rate_rms_error_radps);
  EXPECT_EQ(a.scores.steer_rate_max_degps, b.scores.steer_rate_max_degps);
}

TEST(ClosedLoop, BaselineHasNoLateralLimitSoTightLimitsCatchIt) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  const RunResult r = run_closed_loop(shipped("tight_limits"), ctl, setup);
  EXPECT_GT(r.scores.lat_accel_max_mps2, 3.0);  // asked 0.3 rad/s at 15 m/s: 4.5 m/s^2
  EXPECT_GT(r.scores.lat_accel_violations, 0u);
}

TEST(ClosedLoop, BaselineNeverLetsGoOnAnOverride) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  const RunResult r = run_closed_loop(shipped("driver_override_curve"), ctl, setup);
  EXPECT_EQ(r.scores.override_release.state, scenario::ReleaseTime::State::kNever);
  EXPECT_FALSE(r.checks_pass());
}

scenario::Scenario from_text(const std::string& yaml) {
  return scenario::load_scenario(YAML::Load(yaml), "t.yaml");
}

TEST(ClosedLoopEvents, DroppedCommandsOnTheStackLinkTimeTheControllerOut) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  const RunResult r = run_closed_loop(from_text(R"(
scenario:
  duration_s: 4
  commands: [{t_s: 0, lin_vel_mps: 0, steer: true, pedals: true}]
  events: [{t_s: 1, type: drop, id: 0x076, duration_s: 1}]
)"), ctl, setup);
  // The baseline stops sending 10 periods after its last command (0.98 s): from 1.2 s on.
  EXPECT_TRUE(r.trace[59].sample.sent_pedals_en);   // 1.18 s
  EXPECT_FALSE(r.trace[60].sample.sent_pedals_en);  // 1.20 s
  EXPECT_FALSE(r.trace[99].sample.sent_pedals_en);  // 1.98 s
  EXPECT_TRUE(r.trace[100].sample.sent_pedals_en);  // 2.00 s: commands flow again
  EXPECT_FALSE(r.trace[80].reference.speed_scored);  // a fault window is not scored
}

TEST(ClosedLoopEvents, GradeChangesWhenItFallsDue) {
  const RunSetup setup = pacifica_setup();
  baseline::TwistController ctl(setup.vehicle);
  // In neutral, no brake, nobody commanding: the car stands still on the level road and rolls
  // back once the road tilts up ahead.
  const RunResult r = run_closed_loop(from_text(R"(
scenario:
  duration_s: 3
  initial: {gear: neutral}
  events: [{t_s: 1.01, type: grade, percent: 10}]
)"), ctl, setup);
  ASSERT_EQ(r.trace.size(), 150u);
  EXPECT_DOUBLE_EQ(r.trace[50].sample.speed_mps, 0.0);  // 1.00 s
  EXPECT_LT(r.trace[149].sample.speed_mps, -0.5);       // 2.98 s: rolling backwards
}

RunResult fake(const std::string& controller, double speed_rms, double yaw_rms, bool yaw_compared) {
  RunResult r;
  r.scenario = "s";
  r.controller = controller;
  r.scores.speed_compared = true;
  r.scores.speed_rms_error_mps = speed_rms;
  r.scores.yaw_compared = yaw_compared;
  r.scores.yaw_skip_reason = yaw_compared ? "" : "YAW_CMD is 0 throughout";
  r.scores.yaw_rate_rms_error_radps = yaw_rms;
  return r;
}

TEST(Goal, HalfTheBaselinesErrorIsTheBar) {
  EXPECT_TRUE(evaluate_goal(fake("ulc", 0.5, 0.01, true), fake("baseline", 1.0, 0.02, true)).ok());
  const GoalResult g = evaluate_goal(fake("ulc", 0.51, 0.01, true), fake("baseline", 1.0, 0.02, true));
  EXPECT_FALSE(g.ok());
  EXPECT_FALSE(g.speed_ok);
  EXPECT_NEAR(g.speed_ratio, 0.51, 1e-12);
  EXPECT_TRUE(g.yaw_ok);
}

TEST(Goal, ComparisonThatDoesNotApplyIsSkippedAndSaysWhy) {
  const GoalResult g = evaluate_goal(fake("ulc", 0.1, 0.5, false), fake("baseline", 1.0, 0.0, false));
  EXPECT_FALSE(g.yaw_applies);
  EXPECT_TRUE(g.yaw_ok);
  EXPECT_EQ(g.yaw_skip_reason, "YAW_CMD is 0 throughout");
  EXPECT_TRUE(g.ok());
}

TEST(Goal, ViolationsAndFailedChecksMissTheGoal) {
  RunResult u = fake("ulc", 0.1, 0.001, true);
  u.scores.lat_accel_violations = 1;
  EXPECT_FALSE(evaluate_goal(u, fake("baseline", 1.0, 0.02, true)).ok());
  RunResult c = fake("ulc", 0.1, 0.001, true);
  scenario::CheckResult failed;
  failed.check.metric = "rollback_m";
  failed.check.has_max = true;
  failed.check.max = 0.1;
  failed.has_value = true;
  failed.value = 0.3;
  c.checks.push_back(failed);
  const GoalResult g = evaluate_goal(c, fake("baseline", 1.0, 0.02, true));
  EXPECT_FALSE(g.ok());
  EXPECT_EQ(g.failed_checks, "rollback_m = 0.3 (max 0.1)");
}

TEST(Results, JsonHasTheRequiredFieldsPerRun) {
  std::ostringstream os;
  write_json(os, {fake("ulc", 0.1, 0.01, true)}, {});
  const std::string j = os.str();
  for (const char* key : {"\"scenario\"", "\"controller\"", "\"speed_rms_error_mps\"", "\"speed_max_error_mps\"",
                          "\"yaw_rate_rms_error_radps\"", "\"lat_accel_max_mps2\"", "\"lat_jerk_max_mps3\"",
                          "\"steer_rate_max_degps\"", "\"limit_violations\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
}

TEST(Results, MarkedSectionIsReplacedAndTheRestKept) {
  const std::string path = ::testing::TempDir() + "/results_test.md";
  {
    std::ofstream f(path);
    f << "# Title\n<!-- results:begin -->\nold\n<!-- results:end -->\ntail\n";
  }
  replace_marked_section(path, "new table\n");
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "# Title\n<!-- results:begin -->\nnew table\n<!-- results:end -->\ntail\n");
  std::remove(path.c_str());
}

// ---------------------------------------------------------------------------------------------
// The accel margin of the goal and the goal exceptions.

TEST(Goal, TrueAccelerationBeyondTheLimitByMoreThanTheMarginMissesTheGoal) {
  // The goal's measure is the 0.5 s mean of the excess, bound 0.10 m/s^2.
  RunResult u = fake("ulc", 0.1, 0.01, true);
  u.scores.lon_accel_excess_max_mps2 = 0.3;  // a single sample: not the goal's measure
  u.scores.lon_accel_excess_mean_max_mps2 = 0.10;
  EXPECT_TRUE(evaluate_goal(u, fake("baseline", 1.0, 0.02, true)).ok());
  u.scores.lon_accel_excess_mean_max_mps2 = 0.11;
  const GoalResult g = evaluate_goal(u, fake("baseline", 1.0, 0.02, true));
  EXPECT_FALSE(g.accel_ok);
  EXPECT_FALSE(g.ok());
  EXPECT_EQ(g.missed(), "accel");
}

TEST(Goal, LateralAccelerationRollbackAndSteadyStateErrorAreJudgedToo) {
  const RunResult b = fake("baseline", 1.0, 0.02, true);
  RunResult u = fake("ulc", 0.1, 0.01, true);
  u.scores.lat_accel_excess_mean_max_mps2 = 0.11;
  u.scores.rollback_m = 0.06;
  u.scores.steady_speed_error_max_mps = 0.06;
  const GoalResult g = evaluate_goal(u, b);
  EXPECT_EQ(g.missed(), "lat, rollback, steady");
}

TEST(Goal, AFailSafeScenarioIsJudgedByItsChecksNotByTheRatios) {
  RunResult u = fake("ulc", 1.0, 0.02, true);  // as bad as the baseline: the module's doing
  u.fail_safe = true;
  const GoalResult g = evaluate_goal(u, fake("baseline", 1.0, 0.02, true));
  EXPECT_FALSE(g.speed_applies);
  EXPECT_FALSE(g.yaw_applies);
  EXPECT_TRUE(g.ok());
  // The steady state is the ULC's own (the scorer leaves out the modules' fault stop), so it is
  // judged there too.
  u.scores.steady_speed_error_max_mps = 0.06;
  EXPECT_EQ(evaluate_goal(u, fake("baseline", 1.0, 0.02, true)).missed(), "steady");
}

GoalResult speed_goal(const std::string& scenario, double ratio) {
  GoalResult g;
  g.scenario = scenario;
  g.speed_applies = true;
  g.speed_ratio = ratio;
  g.speed_ok = ratio <= 0.5;
  return g;
}

GoalException speed_exception(double measured, double bound) {
  GoalException e;
  e.scenario = "s";
  e.metric = GoalException::Metric::kSpeedRmsRatio;
  e.measured = measured;
  e.bound = bound;
  e.reason = "why";
  return e;
}

TEST(GoalExceptions, AListedComparisonPassesBetweenTheGoalAndItsBound) {
  std::vector<GoalResult> goal = {speed_goal("s", 1.6)};
  const auto checks = apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, true);
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_TRUE(checks[0].ok) << checks[0].verdict;
  EXPECT_TRUE(goal[0].ok());
}

TEST(GoalExceptions, ARegressionBeyondTheBoundFails) {
  std::vector<GoalResult> goal = {speed_goal("s", 1.71)};
  const auto checks = apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, true);
  EXPECT_FALSE(checks[0].ok);
  EXPECT_FALSE(goal[0].ok());
  EXPECT_NE(checks[0].verdict.find("regressed"), std::string::npos) << checks[0].verdict;
}

TEST(GoalExceptions, AnEntryWhoseComparisonMeetsTheGoalMustBeRemoved) {
  std::vector<GoalResult> goal = {speed_goal("s", 0.49)};
  const auto checks = apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, true);
  EXPECT_FALSE(checks[0].ok);
  EXPECT_NE(checks[0].verdict.find("remove the exception"), std::string::npos) << checks[0].verdict;
}

TEST(GoalExceptions, AnExceptionCoversOnlyItsMetric) {
  GoalResult g = speed_goal("s", 1.6);
  g.yaw_applies = true;
  g.yaw_ratio = 0.9;
  g.yaw_ok = false;
  std::vector<GoalResult> goal = {g};
  const auto checks = apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, true);
  EXPECT_TRUE(checks[0].ok);
  EXPECT_FALSE(goal[0].ok()) << "the yaw-rate comparison still misses";
}

TEST(GoalExceptions, AnEntryForAScenarioNotRunFailsOnlyWhenTheWholeSuiteRan) {
  std::vector<GoalResult> goal = {speed_goal("other", 0.2)};
  EXPECT_FALSE(apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, true)[0].ok);
  EXPECT_TRUE(apply_goal_exceptions({speed_exception(1.6, 1.7)}, goal, false)[0].ok);
}

TEST(GoalExceptions, TheFileIsRangeCheckedByField) {
  const std::string path = ::testing::TempDir() + "/goal_exceptions_test.yaml";
  auto error_of = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_goal_exceptions(path);
    } catch (const params::ParamError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("goal_exceptions:\n  - {scenario: s, metric: speed_rms_ratio, measured: 1.6, bound: 1.5, "
                     "reason: r}\n"),
            path + ": goal_exceptions[0].bound = 1.5 is outside [1.6, 1e+06] ");
  EXPECT_EQ(error_of("goal_exceptions:\n  - {scenario: s, metric: speed, measured: 1.6, bound: 1.7, reason: r}\n"),
            path + ": goal_exceptions[0].metric = 'speed' is not one of speed_rms_ratio, yaw_rate_rms_ratio");
  EXPECT_EQ(error_of("goal_exceptions:\n  - {scenario: s, metric: speed_rms_ratio, measured: 1.6, bound: 1.7, "
                     "reason: r, note: x}\n"),
            path + ": goal_exceptions[0].note is not a known field (misspelt?)");
  std::remove(path.c_str());
}

TEST(GoalExceptions, TheShippedFileLoadsAndIsEmpty) {
  // Issue 9 ends with no exception: the ULC meets the goal on every scenario.
  const auto exceptions = load_goal_exceptions(kRoot + "/params/goal_exceptions.yaml");
  EXPECT_TRUE(exceptions.empty());
}

// ---------------------------------------------------------------------------------------------
// Preemption through the ULC: a preemption-aware sender hands over without a watchdog fault, a
// naive one trips FLTWDC (spec 7.1) and the car brakes to a stop.

TEST(ClosedLoopPreemption, ThePreemptionAwareSenderAndTheUlcShareTheIdWithoutAWatchdogFault) {
  const RunSetup setup = pacifica_setup();
  core::Controller ulc(setup.vehicle, params::load_controller_file(kRoot + "/params/controller.yaml"));
  const RunResult r = run_closed_loop(shipped("preemption"), ulc, setup);
  EXPECT_EQ(r.scores.watchdog_faults, 0u);
  EXPECT_EQ(r.scores.preempted_enabled_cycles, 0u);
  EXPECT_GT(r.scores.pre_st_reported_cycles, 140u);
  EXPECT_GT(r.trace.back().sample.speed_mps, 11.0) << "drives on at 12 m/s";
  EXPECT_TRUE(r.trace.back().sample.steering_enabled) << "the ULC steers again";
}

TEST(ClosedLoopPreemption, ANaiveSendersOwnCountTripsTheWatchdogAndTheCarStops) {
  const RunSetup setup = pacifica_setup();
  core::Controller ulc(setup.vehicle, params::load_controller_file(kRoot + "/params/controller.yaml"));
  const RunResult r = run_closed_loop(shipped("preemption_naive_sender"), ulc, setup);
  EXPECT_EQ(r.scores.watchdog_faults, 1u);
  EXPECT_EQ(r.scores.faulted_enabled_cycles, 0u);
  EXPECT_LT(r.scores.final_speed_mps, 0.05);
  EXPECT_TRUE(r.checks_pass());
}

// supervisor.watchdog_counter: with COUNT counting (the default) the override's unintended
// disengage is a watchdog fault (spec 7.1); with COUNT held the counter is off and it is not.
TEST(ClosedLoopWatchdogCounter, AnOverrideIsAWatchdogFaultOnlyWithTheCounterOn) {
  const RunSetup setup = pacifica_setup();
  params::ControllerParams p = params::load_controller_file(kRoot + "/params/controller.yaml");
  ASSERT_TRUE(p.supervisor.watchdog_counter);
  core::Controller counting(setup.vehicle, p);
  const RunResult on = run_closed_loop(shipped("driver_override_curve"), counting, setup);
  EXPECT_EQ(on.scores.watchdog_faults, 1u);
  p.supervisor.watchdog_counter = false;
  core::Controller held(setup.vehicle, p);
  const RunResult off = run_closed_loop(shipped("driver_override_curve"), held, setup);
  EXPECT_EQ(off.scores.watchdog_faults, 0u);
  EXPECT_TRUE(off.checks_pass());
  EXPECT_TRUE(off.trace.back().sample.steering_enabled) << "CLEAR re-engages";
}

// A module's firmware ULC on the bus (its 0x078 reports): the ULC refuses every axis while it
// is there and for foreign_ulc_s (1 s) after its last report, then engages.
TEST(ClosedLoopFirmwareUlc, TheUlcRefusesToEnableWhileAnotherUlcReportsAndOneSecondAfter) {
  const RunSetup setup = pacifica_setup();
  core::Controller ulc(setup.vehicle, params::load_controller_file(kRoot + "/params/controller.yaml"));
  const RunResult r = run_closed_loop(from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, lin_vel_mps: 0, steer: true, pedals: true}]
  events: [{t_s: 0.5, type: firmware_ulc, duration_s: 2}]
)"), ulc, setup);
  ASSERT_EQ(r.trace.size(), 250u);
  EXPECT_TRUE(r.trace[20].sample.sent_pedals_en);    // 0.40 s: engaged before it appears
  EXPECT_TRUE(r.trace[20].report.steer);
  for (std::size_t k = 27; k < 170; ++k) {           // 0.54 s .. 3.38 s
    EXPECT_FALSE(r.trace[k].sample.sent_pedals_en) << k;
    EXPECT_FALSE(r.trace[k].report.steer) << k;
    EXPECT_FALSE(r.trace[k].report.pedals) << k;
  }
  EXPECT_TRUE(r.trace[180].sample.sent_pedals_en);   // 3.60 s: 1 s after its last 0x078
  EXPECT_TRUE(r.trace[180].report.steer);
}

// A firmware ULC whose 0x078 does not reach the node, steering its module from inside: 0x065
// reports EN=1 that no 0x064 commanded. The ULC takes it for another ULC too, releases and
// refuses every axis while it lasts and for foreign_ulc_s (1 s) after the last such report.
TEST(ClosedLoopFirmwareUlc, AModuleEnabledByASilentFirmwareUlcIsRefusedLikeItsReport) {
  const RunSetup setup = pacifica_setup();
  core::Controller ulc(setup.vehicle, params::load_controller_file(kRoot + "/params/controller.yaml"));
  const RunResult r = run_closed_loop(from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, lin_vel_mps: 0, steer: false, pedals: true}]
  events: [{t_s: 0.5, type: firmware_ulc, reports: false, duration_s: 2}]
)"), ulc, setup);
  ASSERT_EQ(r.trace.size(), 250u);
  EXPECT_TRUE(r.trace[20].sample.sent_pedals_en);  // 0.40 s: engaged (pedals only)
  EXPECT_FALSE(r.trace[20].sample.steering_enabled);
  EXPECT_TRUE(r.trace[40].sample.steering_enabled);  // 0.80 s: the firmware ULC steers
  for (std::size_t k = 32; k < 170; ++k) {           // 0.64 s .. 3.38 s
    EXPECT_FALSE(r.trace[k].sample.sent_pedals_en) << k;
    EXPECT_FALSE(r.trace[k].report.pedals) << k;
  }
  // It stops at 2.5 s; the module times out 100 ms later; 1 s after its last EN=1 report:
  EXPECT_FALSE(r.trace[190].sample.steering_enabled);  // 3.80 s
  EXPECT_TRUE(r.trace[190].sample.sent_pedals_en);
}

}  // namespace
}  // namespace ulc::runner
