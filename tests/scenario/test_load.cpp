#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ulc/scenario/load.hpp"

namespace ulc::scenario {
namespace {

using params::ParamError;

Scenario from_text(const std::string& yaml) { return load_scenario(YAML::Load(yaml), "t.yaml"); }

std::string error_of(const std::string& yaml) {
  try {
    from_text(yaml);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

constexpr std::int64_t ms(std::int64_t v) { return v * 1'000'000; }

TEST(LoadScenario, NameDefaultsToTheFileStem) {
  const Scenario sc = load_scenario(YAML::Load("scenario: {duration_s: 1}"), "dir/speed_steps.yaml");
  EXPECT_EQ(sc.name, "speed_steps");
  EXPECT_EQ(sc.duration_ns, ms(1000));
  EXPECT_TRUE(sc.bits.empty());
  EXPECT_TRUE(sc.configs.empty());
}

TEST(LoadScenario, LaterEntriesKeepWhatTheyDoNotSet) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 5, yaw_rate_radps: 0.1, steer: true, pedals: true}
    - {t_s: 2, lin_vel_mps: 7}
    - {t_s: 4, curvature_1pm: 0.02, pedals: false}
)");
  const dbw::UlcCmd at3 = sc.command_at(ms(3000));
  EXPECT_DOUBLE_EQ(at3.lin_vel_mps, 7.0);
  EXPECT_DOUBLE_EQ(at3.yaw_cmd, 0.1);
  EXPECT_FALSE(at3.curv);
  EXPECT_TRUE(at3.steer);
  EXPECT_TRUE(at3.pedals);
  const dbw::UlcCmd at5 = sc.command_at(ms(5000));
  EXPECT_DOUBLE_EQ(at5.lin_vel_mps, 7.0);
  EXPECT_DOUBLE_EQ(at5.yaw_cmd, 0.02);
  EXPECT_TRUE(at5.curv);
  EXPECT_TRUE(at5.steer);
  EXPECT_FALSE(at5.pedals);
}

TEST(LoadScenario, RampStartsFromTheValueInForce) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 20
  commands:
    - {t_s: 0, lin_vel_mps: 10}
    - {t_s: 5, lin_vel_mps: {ramp: {to: 20, duration_s: 4}}}
)");
  EXPECT_DOUBLE_EQ(sc.lin_vel_mps.at(ms(5000)), 10.0);
  EXPECT_DOUBLE_EQ(sc.lin_vel_mps.at(ms(6000)), 12.5);
  EXPECT_DOUBLE_EQ(sc.lin_vel_mps.at(ms(9000)), 20.0);
  EXPECT_DOUBLE_EQ(sc.lin_vel_mps.at(ms(15000)), 20.0);
}

TEST(LoadScenario, SineFollowsMeanAmplitudePeriodAndPhase) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 20
  commands:
    - {t_s: 1, lin_vel_mps: {sine: {mean: 2.5, amplitude: 2.5, period_s: 10, phase_deg: -90}}}
)");
  EXPECT_NEAR(sc.lin_vel_mps.at(ms(1000)), 0.0, 1e-12);   // sin(-90 deg)
  EXPECT_NEAR(sc.lin_vel_mps.at(ms(3500)), 2.5, 1e-12);   // quarter period later
  EXPECT_NEAR(sc.lin_vel_mps.at(ms(6000)), 5.0, 1e-12);   // half a period
  EXPECT_NEAR(sc.lin_vel_mps.at(ms(11000)), 0.0, 1e-12);  // a full period
}

TEST(LoadScenario, ValueBeforeTheFirstEntryIsZeroAndDisabled) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands:
    - {t_s: 2, lin_vel_mps: 3, steer: true}
)");
  const dbw::UlcCmd c = sc.command_at(ms(1000));
  EXPECT_DOUBLE_EQ(c.lin_vel_mps, 0.0);
  EXPECT_FALSE(c.steer);
  EXPECT_FALSE(sc.commands_sent_at(ms(1000)));
  EXPECT_TRUE(sc.commands_sent_at(ms(2000)));
  EXPECT_FALSE(sc.commands_sent_at(ms(5000)));  // the end is exclusive
}

TEST(LoadScenario, ConfigsArePiecewiseConstant) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  configs:
    - {t_s: 0, lin_accel_mps2: 1.0, lat_accel_mps2: 2.0}
    - {t_s: 3, lin_accel_mps2: 2.0}
)");
  EXPECT_DOUBLE_EQ(sc.config_at(ms(1000)).lin_accel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(sc.config_at(ms(4000)).lin_accel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(sc.config_at(ms(4000)).lat_accel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(sc.config_at(ms(4000)).lin_decel_mps2, 0.0);  // 0 = the ULC's default
}

TEST(LoadScenario, EventsAreReadWithTheirFieldsAndSortedByTime) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  events:
    - {t_s: 5, type: drop, id: 0x076, duration_s: 0.5}
    - {t_s: 1, type: grade, percent: 10}
    - {t_s: 2, type: delay, id: 0x065, delay_ms: 40, duration_s: 1}
    - {t_s: 3, type: module_fault, module: brake, duration_s: 1}
    - {t_s: 4, type: driver_shift, gear: neutral}
    - {t_s: 6, type: corrupt, id: 0x065, byte: 2, xor_mask: 0x0F, duration_s: 1}
)");
  ASSERT_EQ(sc.events.size(), 6u);
  EXPECT_EQ(sc.events[0].type, Event::Type::kGrade);
  EXPECT_DOUBLE_EQ(sc.events[0].value, 10.0);
  EXPECT_EQ(sc.events[0].duration_ns, 0);
  EXPECT_EQ(sc.events[1].type, Event::Type::kDelay);
  EXPECT_EQ(sc.events[1].can_id, 0x065u);
  EXPECT_DOUBLE_EQ(sc.events[1].value, 0.040);
  EXPECT_EQ(sc.events[2].module, Event::Module::kBrake);
  EXPECT_EQ(sc.events[3].gear, dbw::Gear::kNeutral);
  EXPECT_EQ(sc.events[4].can_id, 0x076u);
  EXPECT_EQ(sc.events[4].duration_ns, ms(500));
  EXPECT_EQ(sc.events[5].byte, 2u);
  EXPECT_EQ(sc.events[5].xor_mask, 0x0Fu);
}

TEST(LoadScenario, CommandLossStopsCommandsAndConfigsForItsDuration) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 1}]
  configs: [{t_s: 0, lin_accel_mps2: 1}]
  events: [{t_s: 2, type: command_loss, duration_s: 1}]
)");
  EXPECT_TRUE(sc.commands_sent_at(ms(1999)));
  EXPECT_FALSE(sc.commands_sent_at(ms(2000)));
  EXPECT_FALSE(sc.configs_sent_at(ms(2999)));
  EXPECT_TRUE(sc.commands_sent_at(ms(3000)));
}

TEST(LoadScenario, ChecksKeepTheirBounds) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  checks:
    override_release_time_s: {max: 0.2}
    final_speed_mps: {min: -0.1, max: 0.1}
)");
  ASSERT_EQ(sc.checks.size(), 2u);
  EXPECT_EQ(sc.checks[0].metric, "override_release_time_s");
  EXPECT_FALSE(sc.checks[0].has_min);
  EXPECT_DOUBLE_EQ(sc.checks[0].max, 0.2);
  EXPECT_TRUE(sc.checks[1].has_min);
}

TEST(LoadScenarioErrors, OutOfRangeSpeedNamesTheEntryFieldValueAndRange) {
  EXPECT_EQ(error_of("scenario: {duration_s: 1, commands: [{t_s: 0}, {t_s: 0.5, lin_vel_mps: 90}]}"),
            "t.yaml: scenario.commands[1].lin_vel_mps = 90 is outside [-81.92, 81.9175] m/s");
}

TEST(LoadScenarioErrors, EntryAfterTheEndIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 1, commands: [{t_s: 2}]}"),
            "t.yaml: scenario.commands[0].t_s = 2 is outside [0, 1] s");
}

TEST(LoadScenarioErrors, EntriesMustComeInTimeOrder) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 3}, {t_s: 3}]}"),
            "t.yaml: scenario.commands[1].t_s = 3 must come after the previous command (t_s = 3)");
}

TEST(LoadScenarioErrors, MisspeltFieldIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 1, commands: [{t_s: 0, lin_vel: 3}]}"),
            "t.yaml: scenario.commands[0].lin_vel is not a known field (misspelt?)");
}

TEST(LoadScenarioErrors, YawRateAndCurvatureTogetherAreRejected) {
  EXPECT_EQ(
      error_of("scenario: {duration_s: 1, commands: [{t_s: 0, yaw_rate_radps: 0, curvature_1pm: 0}]}"),
      "t.yaml: scenario.commands[0].curvature_1pm and yaw_rate_radps cannot both be set: YAW_CMD is "
      "one or the other");
}

TEST(LoadScenarioErrors, RampAcrossASteeringModeChangeIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, yaw_rate_radps: 0.1}, "
                     "{t_s: 1, curvature_1pm: {ramp: {to: 0.01, duration_s: 1}}}]}"),
            "t.yaml: scenario.commands[1].curvature_1pm ramps from a yaw rate to a curvature: a ramp "
            "cannot cross a change of steering mode");
}

TEST(LoadScenarioErrors, SineThatLeavesTheWireRangeIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, curvature_1pm: "
                     "{sine: {mean: 0.15, amplitude: 0.1, period_s: 2}}}]}"),
            "t.yaml: scenario.commands[0].curvature_1pm.sine.amplitude: mean 0.15 +- amplitude 0.1 "
            "leaves [-0.199885, 0.199879] 1/m");
}

TEST(LoadScenarioErrors, ValueThatIsNeitherNumberRampNorSineIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: {step: 3}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps must be a number, {ramp: {to, duration_s}} or "
            "{sine: {mean, amplitude, period_s}}");
}

TEST(LoadScenarioErrors, UnknownEventTypeListsTheKnownOnes) {
  const std::string e = error_of("scenario: {duration_s: 9, events: [{t_s: 0, type: earthquake}]}");
  EXPECT_EQ(e.rfind("t.yaml: scenario.events[0].type = 'earthquake' is not one of grade, driver_steer,", 0),
            0u)
      << e;
}

TEST(LoadScenarioErrors, TimedEventWithoutDurationIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 0, type: cut_bus}]}"),
            "t.yaml: scenario.events[0].duration_s is missing");
}

TEST(LoadScenarioErrors, ForeignSenderCounterIsContinueOrOwn) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 0, type: foreign_brake, torque_nm: 9, "
                     "duration_s: 1, counter: mine}]}"),
            "t.yaml: scenario.events[0].counter = 'mine' is not one of continue, own");
}

TEST(LoadScenarioErrors, CounterOnAnEventWithoutFramesIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 0, type: command_loss, duration_s: 1, "
                     "counter: own}]}"),
            "t.yaml: scenario.events[0].counter is not a known field (misspelt?)");
}

TEST(LoadScenarioErrors, CanIdBeyondElevenBitsIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 0, type: drop, id: 0x800, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].id = 2048 is outside [0, 2047]");
}

TEST(LoadScenarioErrors, ConfigBeyondTheWireRangeIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, configs: [{t_s: 0, ang_accel_radps2: 6}]}"),
            "t.yaml: scenario.configs[0].ang_accel_radps2 = 6 is outside [0, 5.1] rad/s^2");
}

TEST(LoadScenarioErrors, MovingStartInParkIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, initial: {speed_mps: 5}}"),
            "t.yaml: scenario.initial.speed_mps is not 0, so initial.gear must be drive, low or reverse");
}

TEST(LoadScenarioErrors, ACheckKeyThatIsAMapIsNamedNotThrownAsYamlCppsError) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, checks: {{a: 1}: {min: 1}}}"),
            "t.yaml: scenario.checks has a key that is not a name (a map)");
}

TEST(LoadScenarioErrors, CheckOnAMetricTheRunnerDoesNotComputeIsRejected) {
  const std::string e = error_of("scenario: {duration_s: 9, checks: {happiness: {min: 1}}}");
  EXPECT_EQ(e.rfind("t.yaml: scenario.checks.happiness is not a metric the runner computes (known: "
                    "speed_rms_error_mps, ", 0),
            0u)
      << e;
}

TEST(LoadScenarioErrors, CheckWithoutBoundIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, checks: {rollback_m: {}}}"),
            "t.yaml: scenario.checks.rollback_m needs a min, a max or both");
}

TEST(ResolveScenario, UnknownNameListsTheScenariosInTheDirectory) {
  const std::string dir = std::string(ULC_SOURCE_DIR) + "/params/scenarios";
  const std::string p = resolve_scenario_path("demo_drive", dir);
  EXPECT_EQ(p, dir + "/demo_drive.yaml");
  try {
    resolve_scenario_path("no_such_scenario", dir);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("(known: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("demo_drive"), std::string::npos) << e.what();
  }
}

TEST(ShippedScenarios, EveryFileLoads) {
  const std::string dir = std::string(ULC_SOURCE_DIR) + "/params/scenarios";
  const std::vector<std::string> names = list_scenarios(dir);
  EXPECT_GE(names.size(), 13u);
  for (const std::string& n : names) {
    SCOPED_TRACE(n);
    const Scenario sc = load_scenario_file(dir + "/" + n + ".yaml");
    EXPECT_FALSE(sc.description.empty());
    EXPECT_FALSE(sc.bits.empty());
  }
}

}  // namespace
}  // namespace ulc::scenario

namespace ulc::scenario {
namespace {

// The names the tables and plots print (to_string) are the names a scenario file uses, for
// every event type and every module: a table's row can be pasted back into a file.
TEST(EventNames, EveryTypeAndModuleNameIsTheOneTheLoaderReads) {
  const struct {
    Event::Type type;
    const char* fields;
  } types[] = {
      {Event::Type::kGrade, "percent: 5"},
      {Event::Type::kDriverSteer, "torque_nm: 2, duration_s: 1"},
      {Event::Type::kDriverBrake, "pedal: 0.3, duration_s: 1"},
      {Event::Type::kDriverThrottle, "pedal: 0.3, duration_s: 1"},
      {Event::Type::kDriverShift, "gear: neutral"},
      {Event::Type::kOkButton, ""},
      {Event::Type::kDrop, "id: 0x065, duration_s: 1"},
      {Event::Type::kDelay, "id: 0x065, delay_ms: 10, duration_s: 1"},
      {Event::Type::kCorrupt, "id: 0x065, duration_s: 1"},
      {Event::Type::kStallReport, "id: 0x065, duration_s: 1"},
      {Event::Type::kModuleFault, "module: gear, duration_s: 1"},
      {Event::Type::kCutBus, "duration_s: 1"},
      {Event::Type::kCommandLoss, "duration_s: 1"},
      {Event::Type::kForeignSteering, "angle_deg: 5, duration_s: 1"},
      {Event::Type::kForeignBrake, "torque_nm: 100, duration_s: 1"},
      {Event::Type::kForeignThrottle, "pedal: 0.1, duration_s: 1"},
  };
  for (const auto& t : types) {
    const std::string fields = *t.fields != '\0' ? std::string(", ") + t.fields : "";
    const Scenario sc = from_text("scenario:\n  duration_s: 5\n  events:\n    - {t_s: 1, type: " +
                                  std::string(to_string(t.type)) + fields + "}\n");
    ASSERT_EQ(sc.events.size(), 1u) << to_string(t.type);
    EXPECT_EQ(sc.events[0].type, t.type) << to_string(t.type);
  }
  for (const Event::Module m : {Event::Module::kSteering, Event::Module::kBrake,
                                Event::Module::kThrottle, Event::Module::kGear}) {
    const Scenario sc = from_text(
        "scenario:\n  duration_s: 5\n  events:\n    - {t_s: 1, type: module_fault, module: " +
        std::string(to_string(m)) + ", duration_s: 1}\n");
    EXPECT_EQ(sc.events.at(0).module, m) << to_string(m);
  }
  EXPECT_STREQ(to_string(static_cast<Event::Type>(99)), "?");
  EXPECT_STREQ(to_string(static_cast<Event::Module>(99)), "?");
}

}  // namespace
}  // namespace ulc::scenario

// Every remaining way a scenario file can be wrong, each named by entry, field, value and range
// (or the allowed names), and the optional fields each kind of entry reads.
namespace ulc::scenario {
namespace {

TEST(LoadScenarioErrors, ListsThatAreNotListsAreNamed) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: {t_s: 0}}"), "t.yaml: scenario.commands must be a list");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, configs: 3}"), "t.yaml: scenario.configs must be a list");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: x}"), "t.yaml: scenario.events must be a list");
}

TEST(LoadScenarioErrors, AValueWithBothRampAndSineIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: "
                     "{ramp: {to: 1, duration_s: 1}, sine: {mean: 0, amplitude: 1, period_s: 1}}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps must be a number, {ramp: {to, duration_s}} or "
            "{sine: {mean, amplitude, period_s}}");
}

TEST(LoadScenarioErrors, MisspeltFieldsInsideRampSineAndTheShapeAreRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: {ramp: {to: 1, duration_s: 1, "
                     "from: 0}}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps.ramp.from is not a known field (misspelt?)");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: {sine: {mean: 1, amplitude: 1, "
                     "period_s: 1, phase: 0}}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps.sine.phase is not a known field (misspelt?)");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: {ramp: {to: 1, duration_s: 1}, "
                     "hold: 2}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps.hold is not a known field (misspelt?)");
}

TEST(LoadScenarioErrors, ARampTargetOutsideTheWireRangeIsNamed) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: {ramp: {to: 100, duration_s: 1}}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps.ramp.to = 100 is outside [-81.92, 81.9175] m/s");
}

TEST(LoadScenarioErrors, ASineBelowTheWireRangeIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, lin_vel_mps: "
                     "{sine: {mean: -80, amplitude: 5, period_s: 2}}}]}"),
            "t.yaml: scenario.commands[0].lin_vel_mps.sine.amplitude: mean -80 +- amplitude 5 leaves "
            "[-81.92, 81.9175] m/s");
}

TEST(LoadScenario, ASinePhaseIsReadInDegrees) {
  const Scenario sc = from_text("scenario: {duration_s: 9, commands: [{t_s: 0, yaw_rate_radps: "
                                "{sine: {mean: 0, amplitude: 0.1, period_s: 4, phase_deg: 90}}}]}");
  ASSERT_EQ(sc.yaw_cmd.segments.size(), 1u);
  EXPECT_EQ(sc.yaw_cmd.segments[0].kind, Segment::Kind::kSine);
  EXPECT_NEAR(sc.yaw_cmd.segments[0].phase_rad, 3.141592653589793 / 2, 1e-12);
  EXPECT_NEAR(sc.yaw_cmd.at(0), 0.1, 1e-9);  // sin(90 deg) at t = 0
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, yaw_rate_radps: "
                     "{sine: {mean: 0, amplitude: 0.1, period_s: 4, phase_deg: 400}}}]}"),
            "t.yaml: scenario.commands[0].yaw_rate_radps.sine.phase_deg = 400 is outside [-360, 360] deg");
}

TEST(LoadScenarioErrors, ARampFromACurvatureToAYawRateIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, commands: [{t_s: 0, curvature_1pm: 0.01}, "
                     "{t_s: 1, yaw_rate_radps: {ramp: {to: 0.1, duration_s: 1}}}]}"),
            "t.yaml: scenario.commands[1].yaw_rate_radps ramps from a curvature to a yaw rate: a ramp cannot "
            "cross a change of steering mode");
}

TEST(LoadScenario, TheFirstSteeringRampMayStartInEitherMode) {
  const Scenario sc = from_text("scenario: {duration_s: 9, commands: [{t_s: 0, curvature_1pm: "
                                "{ramp: {to: 0.01, duration_s: 1}}}]}");
  ASSERT_EQ(sc.bits.size(), 1u);
  EXPECT_TRUE(sc.bits[0].curv);
}

TEST(LoadScenario, EveryCommandBitIsReadAndKeptUntilChanged) {
  const Scenario sc = from_text("scenario: {duration_s: 9, commands: [{t_s: 0, steer: true, pedals: true, "
                                "shift: true, park: true, clear: true}, {t_s: 1, shift: false, park: false}]}");
  ASSERT_EQ(sc.bits.size(), 2u);
  EXPECT_TRUE(sc.bits[0].steer && sc.bits[0].pedals && sc.bits[0].shift && sc.bits[0].park && sc.bits[0].clear);
  EXPECT_TRUE(sc.bits[1].steer && sc.bits[1].pedals && sc.bits[1].clear);
  EXPECT_FALSE(sc.bits[1].shift || sc.bits[1].park);
}

TEST(LoadScenarioErrors, ConfigsMustComeInTimeOrderAndBeKnownFields) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, configs: [{t_s: 2}, {t_s: 1}]}"),
            "t.yaml: scenario.configs[1].t_s = 1 must come after the previous config (t_s = 2)");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, configs: [{t_s: 0, lin_accel: 1}]}"),
            "t.yaml: scenario.configs[0].lin_accel is not a known field (misspelt?)");
}

TEST(LoadScenario, EveryConfigFieldIsReadAndKeptUntilChanged) {
  const Scenario sc = from_text("scenario: {duration_s: 9, configs: [{t_s: 0, lin_accel_mps2: 1, "
                                "lin_decel_mps2: 2, lat_accel_mps2: 3, ang_accel_radps2: 4}, {t_s: 1, lat_accel_mps2: 5}]}");
  ASSERT_EQ(sc.configs.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.configs[1].cfg.lin_accel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(sc.configs[1].cfg.lin_decel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(sc.configs[1].cfg.lat_accel_mps2, 5.0);
  EXPECT_DOUBLE_EQ(sc.configs[1].cfg.ang_accel_radps2, 4.0);
}

TEST(LoadScenario, EveryGearNameIsRead) {
  const struct {
    const char* name;
    dbw::Gear gear;
  } gears[] = {{"park", dbw::Gear::kPark},
               {"reverse", dbw::Gear::kReverse},
               {"neutral", dbw::Gear::kNeutral},
               {"drive", dbw::Gear::kDrive},
               {"low", dbw::Gear::kLow}};
  for (const auto& g : gears) {
    const Scenario sc = from_text(std::string("scenario: {duration_s: 9, initial: {gear: ") + g.name + "}}");
    EXPECT_EQ(sc.initial.gear, g.gear) << g.name;
  }
  EXPECT_EQ(error_of("scenario: {duration_s: 9, initial: {gear: sport}}"),
            "t.yaml: scenario.initial.gear = 'sport' is not one of park, reverse, neutral, drive, low");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: driver_shift, gear: overdrive}]}"),
            "t.yaml: scenario.events[0].gear = 'overdrive' is not one of park, reverse, neutral, drive, low");
}

TEST(LoadScenario, AMovingStartIsAllowedInDriveLowAndReverseOnly) {
  EXPECT_DOUBLE_EQ(from_text("scenario: {duration_s: 9, initial: {speed_mps: -2, gear: reverse}}").initial.speed_mps,
                   -2.0);
  EXPECT_DOUBLE_EQ(from_text("scenario: {duration_s: 9, initial: {speed_mps: 3, gear: low}}").initial.speed_mps, 3.0);
  EXPECT_EQ(error_of("scenario: {duration_s: 9, initial: {speed_mps: 3, gear: neutral}}"),
            "t.yaml: scenario.initial.speed_mps is not 0, so initial.gear must be drive, low or reverse");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, initial: {speed_mps: 0, gear: drive, grade: 3}}"),
            "t.yaml: scenario.initial.grade is not a known field (misspelt?)");
}

TEST(LoadScenario, DescriptionAndFailSafeAreRead) {
  const Scenario sc = from_text("scenario: {name: n, description: d, fail_safe: true, duration_s: 1}");
  EXPECT_EQ(sc.name, "n");
  EXPECT_EQ(sc.description, "d");
  EXPECT_TRUE(sc.fail_safe);
  EXPECT_EQ(error_of("scenario: {duration_s: 1, fail_safe: maybe}"),
            "t.yaml: scenario.fail_safe = 'maybe' is not true or false");
  EXPECT_EQ(error_of("scenario: {duration_s: 1, owner: me}"), "t.yaml: scenario.owner is not a known field (misspelt?)");
  EXPECT_EQ(error_of("scenario: {duration_s: 0.01}"), "t.yaml: scenario.duration_s = 0.01 is outside [0.02, 3600] s");
}

TEST(LoadScenarioErrors, AModuleFaultNamesTheModulesItKnows) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: module_fault, module: misc, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].module = 'misc' is not one of steering, brake, throttle, gear");
}

TEST(LoadScenario, OptionalEventFieldsAreRead) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  events:
    - {t_s: 1, type: corrupt, id: 0x064, duration_s: 1}
    - {t_s: 2, type: firmware_ulc, reports: false, duration_s: 1}
    - {t_s: 3, type: foreign_steering, angle_deg: -20, counter: own, duration_s: 1}
    - {t_s: 4, type: foreign_throttle, pedal: 0.2, duration_s: 1}
    - {t_s: 5, type: driver_steer, torque_nm: -3, duration_s: 1}
    - {t_s: 6, type: stall_report, id: 0x06A, duration_s: 1}
    - {t_s: 7, type: firmware_ulc, duration_s: 1}
)");
  ASSERT_EQ(sc.events.size(), 7u);
  EXPECT_EQ(sc.events[0].can_id, 0x064u);
  EXPECT_EQ(sc.events[0].byte, Event{}.byte);  // defaults when not given
  EXPECT_EQ(sc.events[0].xor_mask, Event{}.xor_mask);
  EXPECT_FALSE(sc.events[1].reports);
  EXPECT_DOUBLE_EQ(sc.events[2].value, -20.0);
  EXPECT_EQ(sc.events[2].counter, Event::Counter::kOwn);
  EXPECT_DOUBLE_EQ(sc.events[3].value, 0.2);
  EXPECT_EQ(sc.events[3].counter, Event::Counter::kContinue);
  EXPECT_DOUBLE_EQ(sc.events[4].value, -3.0);
  EXPECT_EQ(sc.events[5].type, Event::Type::kStallReport);
  EXPECT_EQ(sc.events[5].can_id, 0x06Au);
  EXPECT_TRUE(sc.events[6].reports);
}

TEST(LoadScenarioErrors, EventFieldsOutsideTheirRangesAreNamed) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: grade, percent: 31}]}"),
            "t.yaml: scenario.events[0].percent = 31 is outside [-30, 30] %");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: corrupt, id: 0x65, byte: 8, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].byte = 8 is outside [0, 7]");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: corrupt, id: 0x65, xor_mask: 0, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].xor_mask = 0 is outside [1, 255]");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: delay, id: 0x65, delay_ms: 0.5, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].delay_ms = 0.5 is outside [1, 5000] ms");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 10, type: ok_button}]}"),
            "t.yaml: scenario.events[0].t_s = 10 is outside [0, 9] s");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: foreign_brake, torque_nm: 12283, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].torque_nm = 12283 is outside [0, 12282] N-m");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, events: [{t_s: 1, type: ok_button, duration_s: 1}]}"),
            "t.yaml: scenario.events[0].duration_s is not a known field (misspelt?)");
}

TEST(LoadScenario, ChecksMayHaveOnlyAMinOrOnlyAMax) {
  const Scenario sc = from_text("scenario: {duration_s: 9, checks: {rollback_m: {max: 0.1}, "
                                "speed_rms_error_mps: {min: 0}}}");
  ASSERT_EQ(sc.checks.size(), 2u);
  for (const Check& c : sc.checks) {
    if (c.metric == "rollback_m") {
      EXPECT_TRUE(c.has_max);
      EXPECT_FALSE(c.has_min);
      EXPECT_DOUBLE_EQ(c.max, 0.1);
    } else {
      EXPECT_TRUE(c.has_min);
      EXPECT_FALSE(c.has_max);
    }
  }
}

TEST(LoadScenarioErrors, ACheckMaxBelowItsMinOrAnUnknownBoundIsRejected) {
  EXPECT_EQ(error_of("scenario: {duration_s: 9, checks: {rollback_m: {min: 2, max: 1}}}"),
            "t.yaml: scenario.checks.rollback_m.max = 1 is outside [2, 1e+09] ");
  EXPECT_EQ(error_of("scenario: {duration_s: 9, checks: {rollback_m: {max: 1, limit: 2}}}"),
            "t.yaml: scenario.checks.rollback_m.limit is not a known field (misspelt?)");
}

TEST(ResolveScenario, AnExistingFileIsTakenAsItIsAndAnEmptyDirectorySaysSo) {
  const std::string file = std::string(ULC_SOURCE_DIR) + "/params/scenarios/demo_drive.yaml";
  EXPECT_EQ(resolve_scenario_path(file, "/nonexistent"), file);
  const std::string empty = ::testing::TempDir() + "/ulc_no_scenarios";
  std::filesystem::create_directories(empty);
  try {
    resolve_scenario_path("demo_drive", empty);
    FAIL() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scenario 'demo_drive' is neither a file nor a scenario in " + empty + " (which has none)");
  }
  EXPECT_TRUE(list_scenarios("/nonexistent/dir").empty());
}

}  // namespace
}  // namespace ulc::scenario
