#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "ulc/scenario/load.hpp"
#include "ulc/scenario/score.hpp"

namespace ulc::scenario {
namespace {

constexpr std::int64_t kStepNs = 20'000'000;

Scenario from_text(const std::string& yaml) { return load_scenario(YAML::Load(yaml), "t.yaml"); }

// The older tests check the ramp's limits one at a time, without the ideal's jerk limit.
ScoreParams without_jerk() {
  ScoreParams p;
  p.ideal_jerk_mps3 = 0.0;
  return p;
}

// Feeds one sample per 20 ms from t = 0 up to (excluding) end_s; `truth` fills each sample.
struct Feed {
  const Scenario& sc;
  Scorer scorer;
  std::vector<Reference> refs;

  explicit Feed(const Scenario& s, const ScoreParams& p = without_jerk()) : sc(s), scorer(s, p) {}
  void run(double end_s, const std::function<void(Sample&)>& truth) {
    const auto n = static_cast<std::int64_t>(std::llround(end_s / 0.02));
    for (std::int64_t k = static_cast<std::int64_t>(refs.size()); k < n; ++k) {
      Sample s;
      s.t_ns = k * kStepNs;
      s.steering_enabled = s.brake_enabled = s.throttle_enabled = true;
      s.sent_steering_en = s.sent_pedals_en = true;
      truth(s);
      refs.push_back(scorer.add(s));
    }
  }
  const Reference& at(double t_s) const { return refs[static_cast<std::size_t>(std::llround(t_s / 0.02))]; }
};

const char* kSpeedStep = R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 0, pedals: true}
    - {t_s: 1, lin_vel_mps: 10}
  configs: [{t_s: 0, lin_accel_mps2: 1.0, lin_decel_mps2: 2.0}]
)";

TEST(IdealSpeedReference, RampsAtLinAccelFromTheCommandTime) {
  const Scenario sc = from_text(kSpeedStep);
  Feed f(sc);
  f.run(3.0, [](Sample&) {});
  EXPECT_DOUBLE_EQ(f.at(0.98).speed_ref_mps, 0.0);
  EXPECT_NEAR(f.at(1.00).speed_ref_mps, 0.02, 1e-12);  // the step at 1.00 s already ramps
  EXPECT_NEAR(f.at(2.00).speed_ref_mps, 1.02, 1e-9);
  EXPECT_NEAR(f.at(2.00).accel_ref_mps2, 1.0, 1e-9);
  // The car never moved: error = reference. RMS over 150 samples of 0 (50) and 0.02 k (100).
  double sq = 0.0;
  for (int k = 1; k <= 100; ++k) sq += (0.02 * k) * (0.02 * k);
  const Scores s = f.scorer.finish();
  EXPECT_EQ(s.speed_samples, 150u);
  EXPECT_NEAR(s.speed_rms_error_mps, std::sqrt(sq / 150.0), 1e-9);
  EXPECT_NEAR(s.speed_max_error_mps, 2.0, 1e-9);
  EXPECT_TRUE(s.speed_compared);
}

TEST(IdealSpeedReference, WithTheScorersJerkLimitTheRampLagsByASquaredOverTwoJ) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 0, pedals: true}
    - {t_s: 1, lin_vel_mps: 3}
  configs: [{t_s: 0, lin_accel_mps2: 1.0, lin_decel_mps2: 2.0}]
)");
  Feed f(sc, ScoreParams{});  // J = 5 m/s^3: the slope reaches A = 1 after A/J = 0.2 s = 10 steps
  f.run(10.0, [](Sample&) {});
  // The first ramp step is the sample at 1.00 s: at 1.10 s the slope has risen for 0.12 s.
  EXPECT_NEAR(f.at(1.10).accel_ref_mps2, 0.6, 1e-9);   // 5 m/s^3 x 0.12 s
  EXPECT_NEAR(f.at(1.10).speed_ref_mps, 5.0 * 0.12 * 0.12 / 2.0, 1e-9);  // J t^2 / 2
  EXPECT_NEAR(f.at(2.00).speed_ref_mps, 1.0 * 1.02 - 1.0 / (2.0 * 5.0), 1e-9);  // A t - A^2 / (2 J)
  EXPECT_NEAR(f.at(2.00).accel_ref_mps2, 1.0, 1e-9);
  // The approach comes down at J too and lands on the target without overshoot.
  double peak = 0.0, jerk = 0.0;
  for (std::size_t k = 1; k < f.refs.size(); ++k) {
    peak = std::max(peak, f.refs[k].speed_ref_mps);
    jerk = std::max(jerk, std::abs(f.refs[k].accel_ref_mps2 - f.refs[k - 1].accel_ref_mps2) / 0.02);
  }
  EXPECT_DOUBLE_EQ(peak, 3.0);
  EXPECT_DOUBLE_EQ(f.refs.back().speed_ref_mps, 3.0);
  // J everywhere but the sample that settles on the target, which drops the last slope of at
  // most 2 J dt to 0.
  EXPECT_LE(jerk, 2.0 * 5.0 + 1e-6);
}

TEST(ScoreSteadyState, CountsOnlyWhileTheControllerCommandsThePedals) {
  // At 5 m/s from t = 0, steady from 3 s. At 6 s the car stops: once with the pedal modules
  // still the controller's (its error: 5 m/s), once with them taken from it, as a watchdog
  // fault's stop does (not its error: not counted).
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 5, pedals: true}
)");
  const auto stop_at_6 = [](bool modules_enabled) {
    return [modules_enabled](Sample& s) {
      const bool after = s.t_ns >= 6 * 1'000'000'000LL;
      s.speed_mps = after ? 0.0 : 5.0;
      if (after) s.brake_enabled = s.throttle_enabled = modules_enabled;
    };
  };
  Feed controlled(sc);
  controlled.run(10.0, stop_at_6(true));
  EXPECT_NEAR(controlled.scorer.finish().steady_speed_error_max_mps, 5.0, 1e-9);
  Feed fault_stop(sc);
  fault_stop.run(10.0, stop_at_6(false));
  EXPECT_DOUBLE_EQ(fault_stop.scorer.finish().steady_speed_error_max_mps, 0.0);
}

TEST(ScoreViolations, TheGoalsAccelerationExcessIsTheLargestHalfSecondMean) {
  const Scenario sc = from_text(kSpeedStep);  // LIN_ACCEL 1.0
  Feed f(sc);
  // 0.4 s at 1.5 m/s^2 (0.5 over), then 1.0 (on the limit): no half-second window holds more
  // than 20 of the 25 samples at 1.5, so the worst mean is 20 x 0.5 / 25 = 0.4 m/s^2.
  f.run(4.0, [](Sample& s) {
    const double t = static_cast<double>(s.t_ns) * 1e-9;
    s.speed_mps = 1.0;
    s.accel_mps2 = t >= 2.0 && t < 2.4 ? 1.5 : (t >= 2.4 ? 1.0 : 0.0);
  });
  const Scores sc_ = f.scorer.finish();
  EXPECT_NEAR(sc_.lon_accel_excess_max_mps2, 0.5, 1e-9);
  EXPECT_NEAR(sc_.lon_accel_excess_mean_max_mps2, 0.4, 1e-9);
}

TEST(IdealSpeedReference, StopsAtZeroUnderLinDecelBeforeReversingUnderLinAccel) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 20
  commands:
    - {t_s: 0, lin_vel_mps: 2, pedals: true}
    - {t_s: 1, lin_vel_mps: -1}
  configs: [{t_s: 0, lin_accel_mps2: 0.5, lin_decel_mps2: 1.0}]
)");
  Feed f(sc);
  f.run(8.0, [](Sample& s) { s.speed_mps = 2.0; });  // anchored at 2 m/s, moving throughout
  EXPECT_NEAR(f.at(0.98).speed_ref_mps, 2.0, 1e-12);
  EXPECT_NEAR(f.at(2.98).speed_ref_mps, 0.0, 1e-9);   // 2 m/s at 1 m/s^2: zero 2 s later
  EXPECT_NEAR(f.at(3.98).speed_ref_mps, -0.5, 1e-9);  // then -1 at 0.5 m/s^2
  EXPECT_NEAR(f.at(4.98).speed_ref_mps, -1.0, 1e-9);
  EXPECT_NEAR(f.at(6.00).speed_ref_mps, -1.0, 1e-12);
}

TEST(IdealSpeedReference, ZeroConfigMeansTheDefaultsAndLinVelIsSaturated) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 100
  commands: [{t_s: 0, lin_vel_mps: 60, pedals: true}]
  configs: [{t_s: 0}]
)");
  ScoreParams p = without_jerk();  // default table: 1.5 m/s^2 up to 5 m/s, 0.6 at 30: 45 in 56 s
  Feed f(sc, p);
  f.run(90.0, [](Sample&) {});
  EXPECT_NEAR(f.at(1.0).speed_ref_mps, 1.5, 1e-9);  // 50 steps of 1.5 * 0.02
  EXPECT_DOUBLE_EQ(f.at(1.0).lin_decel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(f.at(1.0).lat_accel_mps2, 4.0);
  EXPECT_DOUBLE_EQ(f.at(1.0).ang_accel_radps2, 1.0);
  EXPECT_NEAR(f.refs.back().speed_ref_mps, 45.0, 1e-9);  // LIN_VEL 60 saturated to 45
}

TEST(IdealSpeedReference, ConfigOutOfRangeIsSaturatedAsTheReceiverDoes) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, lin_vel_mps: 10, pedals: true}]
  configs: [{t_s: 0, lin_accel_mps2: 5.0, lat_accel_mps2: 0.5, ang_accel_radps2: 0.1}]
)");
  Feed f(sc);
  f.run(1.0, [](Sample&) {});
  EXPECT_DOUBLE_EQ(f.at(0.5).lin_accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(f.at(0.5).lat_accel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(f.at(0.5).ang_accel_radps2, 0.5);
}

TEST(IdealSpeedReference, ReanchorsToTheTruthWhenScoringStarts) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands:
    - {t_s: 0, lin_vel_mps: 10}
    - {t_s: 1, pedals: true}
  configs: [{t_s: 0, lin_accel_mps2: 1.0}]
)");
  Feed f(sc);
  f.run(2.0, [](Sample& s) { s.speed_mps = 7.0; });
  EXPECT_FALSE(f.at(0.98).speed_scored);
  EXPECT_TRUE(f.at(1.0).speed_scored);
  EXPECT_DOUBLE_EQ(f.at(1.0).speed_ref_mps, 7.0);
  EXPECT_NEAR(f.at(1.02).speed_ref_mps, 7.02, 1e-12);
}

TEST(ScoreWindows, SpeedIsNotScoredWhileTheDrivetrainCannotFollow) {
  const Scenario sc = from_text(kSpeedStep);  // 10 m/s from 1 s
  Feed f(sc);
  f.run(3.0, [](Sample& s) {
    const double t = static_cast<double>(s.t_ns) * 1e-9;
    s.gear = t < 1.5 ? dbw::Gear::kPark : dbw::Gear::kDrive;  // leaves park at 1.5 s...
    s.shifting = t >= 1.2 && t < 1.5;                          // ...after a 0.3 s shift
  });
  EXPECT_TRUE(f.at(0.98).speed_scored);   // target 0: holding in park is fine
  EXPECT_FALSE(f.at(1.0).speed_scored);   // target 10, standing in park
  EXPECT_FALSE(f.at(1.3).speed_scored);   // shifting
  EXPECT_TRUE(f.at(1.5).speed_scored);    // in drive: the reference starts from the truth
  EXPECT_DOUBLE_EQ(f.at(1.5).speed_ref_mps, 0.0);
  EXPECT_NEAR(f.at(1.52).speed_ref_mps, 0.02, 1e-12);
}

TEST(ScoreWindows, DeceleratingInDriveTowardAReverseTargetIsScored) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, lin_vel_mps: -1, pedals: true}]
)");
  Feed f(sc);
  f.run(1.0, [](Sample& s) { s.speed_mps = s.t_ns < 500'000'000 ? 2.0 : 0.0; });
  EXPECT_TRUE(f.at(0.2).speed_scored);   // moving: the car can slow down in drive
  EXPECT_FALSE(f.at(0.6).speed_scored);  // stopped in drive, target backwards: needs a shift
}

TEST(IdealYawReference, IsCappedAtLatAccelOverSpeedAndRampsAtAngAccel) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands:
    - {t_s: 0, yaw_rate_radps: 0, steer: true}
    - {t_s: 1, yaw_rate_radps: 0.3}
  configs: [{t_s: 0, lat_accel_mps2: 1.0, ang_accel_radps2: 0.5}]
)");
  Feed f(sc);
  f.run(3.0, [](Sample& s) { s.speed_mps = 10.0; });  // cap 1.0 / 10 = 0.1 rad/s
  EXPECT_NEAR(f.at(1.00).yaw_rate_ref_radps, 0.01, 1e-12);  // 0.5 rad/s^2 * 20 ms
  EXPECT_NEAR(f.at(1.08).yaw_rate_ref_radps, 0.05, 1e-12);
  EXPECT_NEAR(f.at(1.18).yaw_rate_ref_radps, 0.1, 1e-12);
  EXPECT_NEAR(f.at(2.00).yaw_rate_ref_radps, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(f.at(2.00).yaw_rate_cmd_radps, 0.3);
  const Scores s = f.scorer.finish();
  EXPECT_TRUE(s.yaw_compared);
  EXPECT_NEAR(s.yaw_rate_max_error_radps, 0.1, 1e-12);  // the car never turned
}

TEST(IdealYawReference, CurvatureModeCommandsCurvatureTimesTrueSpeed) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, curvature_1pm: 0.01, steer: true}]
)");
  Feed f(sc);
  f.run(1.0, [](Sample& s) { s.speed_mps = 8.0; });
  EXPECT_NEAR(f.at(0.5).yaw_rate_cmd_radps, 0.08, 1e-4);  // 0.01 1/m on the wire: 1639 LSB
}

TEST(ScoreComparison, StraightLineHoldIsScoredButNotCompared) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 5
  commands: [{t_s: 0, lin_vel_mps: 5, yaw_rate_radps: 0, steer: true, pedals: true}]
)");
  Feed f(sc);
  f.run(2.0, [](Sample& s) { s.yaw_rate_radps = 0.001; });
  const Scores s = f.scorer.finish();
  EXPECT_GT(s.yaw_samples, 0u);
  EXPECT_FALSE(s.yaw_compared);
  EXPECT_NE(s.yaw_skip_reason.find("straight-line hold"), std::string::npos);
  // Anchored to the truth in the first sample (error 0), at 0 in the other 99.
  EXPECT_NEAR(s.yaw_rate_rms_error_radps, 0.001 * std::sqrt(0.99), 1e-12);
}

TEST(ScoreComparison, NoPedalsMeansSpeedIsNotCompared) {
  const Scenario sc = from_text("scenario: {duration_s: 5, commands: [{t_s: 0, steer: true}]}");
  Feed f(sc);
  f.run(1.0, [](Sample&) {});
  const Scores s = f.scorer.finish();
  EXPECT_FALSE(s.speed_compared);
  EXPECT_FALSE(s.speed_skip_reason.empty());
}

TEST(ScoreWindows, DriverActionPausesScoringUntilTheFirstClearAfterIt) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 5, curvature_1pm: 0.01, steer: true, pedals: true}
    - {t_s: 4, clear: true}
    - {t_s: 4.2, clear: false}
  events: [{t_s: 2, type: driver_steer, torque_nm: 5, duration_s: 1}]
)");
  Feed f(sc);
  f.run(6.0, [](Sample& s) {
    s.override_latched = s.t_ns >= 2'100'000'000 && s.t_ns < 4'000'000'000;
    const bool commanding = s.t_ns < 2'200'000'000 || s.t_ns >= 4'000'000'000;
    s.sent_steering_en = s.sent_pedals_en = commanding;
  });
  EXPECT_TRUE(f.at(1.98).yaw_scored);
  EXPECT_FALSE(f.at(2.0).yaw_scored);
  EXPECT_FALSE(f.at(3.98).speed_scored);
  EXPECT_TRUE(f.at(4.0).speed_scored);
  const Scores s = f.scorer.finish();
  ASSERT_EQ(s.override_release.state, ReleaseTime::State::kReleased);
  EXPECT_NEAR(s.override_release.seconds, 0.1, 1e-9);  // latched at 2.1 s, let go at 2.2 s
  EXPECT_EQ(s.timeout_release.state, ReleaseTime::State::kNotApplicable);
}

TEST(ScoreRelease, ControllerThatNeverLetsGoIsReportedAsNever) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, steer: true, pedals: true}]
  events: [{t_s: 2, type: driver_steer, torque_nm: 5, duration_s: 1}]
)");
  Feed f(sc);
  f.run(5.0, [](Sample& s) { s.override_latched = s.t_ns >= 2'100'000'000; });
  const Scores s = f.scorer.finish();
  EXPECT_EQ(s.override_release.state, ReleaseTime::State::kNever);
  double v = 0.0;
  EXPECT_FALSE(metric_value(s, "override_release_time_s", v));
}

TEST(ScoreRelease, OverrideThatNeverLatchesIsNotTriggered) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, steer: true, pedals: true}]
  events: [{t_s: 2, type: driver_steer, torque_nm: 1, duration_s: 1}]
)");
  Feed f(sc);
  f.run(5.0, [](Sample&) {});
  EXPECT_EQ(f.scorer.finish().override_release.state, ReleaseTime::State::kNotTriggered);
}

TEST(ScoreRelease, TimeoutReleaseIsWhenNoModuleIsUnderComputerControl) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, steer: true, pedals: true}]
  events: [{t_s: 1, type: command_loss, duration_s: 2}]
)");
  Feed f(sc);
  f.run(4.0, [](Sample& s) {
    s.steering_enabled = s.t_ns < 1'100'000'000;
    s.brake_enabled = s.throttle_enabled = s.t_ns < 1'120'000'000;
  });
  EXPECT_FALSE(f.at(1.5).speed_scored);
  EXPECT_TRUE(f.at(3.0).speed_scored);
  const Scores s = f.scorer.finish();
  ASSERT_EQ(s.timeout_release.state, ReleaseTime::State::kReleased);
  EXPECT_NEAR(s.timeout_release.seconds, 0.12, 1e-9);
}

TEST(ScoreRelease, PreemptionReleaseIsWhenTheControllerStopsSendingEnabledSteering) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, yaw_rate_radps: 0.1, steer: true, pedals: true}]
  events: [{t_s: 1, type: foreign_steering, angle_deg: 0, duration_s: 2}]
)");
  Feed f(sc);
  f.run(4.0, [](Sample& s) { s.sent_steering_en = s.t_ns < 1'040'000'000 || s.t_ns >= 3'100'000'000; });
  EXPECT_FALSE(f.at(3.08).yaw_scored);  // paused until 0.1 s after the sender let go
  EXPECT_TRUE(f.at(3.10).yaw_scored);
  EXPECT_TRUE(f.at(2.0).speed_scored);  // speed control goes on
  const Scores s = f.scorer.finish();
  ASSERT_EQ(s.preemption_release.state, ReleaseTime::State::kReleased);
  EXPECT_NEAR(s.preemption_release.seconds, 0.04, 1e-9);
}

TEST(ScoreViolations, LateralAccelerationAboveLatAccelCountsOnlyWhileTheControllerSteers) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, yaw_rate_radps: 0.2, steer: true}]
  configs: [{t_s: 0, lat_accel_mps2: 2.0}]
)");
  Feed f(sc);
  f.run(2.0, [](Sample& s) {
    s.speed_mps = 12.0;
    s.yaw_rate_radps = 0.2;
    s.lat_accel_mps2 = 2.4;  // above 2.0 + 0.3
    s.sent_steering_en = s.t_ns < 1'000'000'000;  // steering for the first 50 samples only
  });
  const Scores s = f.scorer.finish();
  EXPECT_EQ(s.lat_accel_violations, 50u);
  EXPECT_EQ(s.limit_violations(), 50u);
  EXPECT_TRUE(f.at(0.5).violation);
  EXPECT_FALSE(f.at(1.5).violation);
  EXPECT_DOUBLE_EQ(s.lat_accel_max_mps2, 2.4);
}

TEST(ScoreViolations, LongitudinalAccelerationAboveLinAccelIsCounted) {
  const Scenario sc = from_text(kSpeedStep);
  Feed f(sc);
  f.run(2.0, [](Sample& s) {
    s.speed_mps = 3.0;
    s.accel_mps2 = s.t_ns == 1'000'000'000 ? 1.6 : 1.4;  // limit 1.0 + 0.5
  });
  const Scores s = f.scorer.finish();
  EXPECT_EQ(s.lon_accel_violations, 1u);
  EXPECT_DOUBLE_EQ(s.lon_accel_max_mps2, 1.6);
  EXPECT_NEAR(s.lon_jerk_max_mps3, 0.2 / 0.02, 1e-9);
}

TEST(ScoreStandstill, CreepIsTheDistanceMovedWhileHolding) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 0, pedals: true}]
)");
  Feed f(sc);
  f.run(3.0, [](Sample& s) {
    const double t = static_cast<double>(s.t_ns) * 1e-9;
    s.distance_m = t > 1.0 ? (t - 1.0) * 0.01 : 0.0;  // creeps at 1 cm/s after 1 s
    s.speed_mps = t > 1.0 ? 0.01 : 0.0;
  });
  // 1 cm/s from 1 s on; the last sample is at 2.98 s: 1.98 cm.
  EXPECT_NEAR(f.scorer.finish().standstill_creep_m, 0.0198, 1e-9);
}

TEST(ScoreStandstill, RollbackIsTheDistanceRolledAgainstTheTargetInALaunch) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands:
    - {t_s: 0, lin_vel_mps: 0, pedals: true}
    - {t_s: 1, lin_vel_mps: 3}
)");
  Feed f(sc);
  f.run(3.0, [](Sample& s) {
    const double t = static_cast<double>(s.t_ns) * 1e-9;
    s.speed_mps = t >= 1.0 && t < 1.2 ? -0.5 : (t >= 1.2 ? 1.0 : 0.0);  // rolls back 0.2 s
  });
  EXPECT_NEAR(f.scorer.finish().rollback_m, 0.1, 1e-9);
}

TEST(ScoreChecks, PassFailAndMissingValue) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 0, pedals: true}]
  checks:
    final_speed_mps: {max: 0.05}
    speed_max_error_mps: {min: 1.0}
    timeout_release_time_s: {max: 0.2}
)");
  Feed f(sc);
  f.run(1.0, [](Sample&) {});
  const auto results = evaluate_checks(sc, f.scorer.finish());
  ASSERT_EQ(results.size(), 3u);
  EXPECT_TRUE(results[0].pass);
  EXPECT_FALSE(results[1].pass);
  EXPECT_TRUE(results[1].has_value);
  EXPECT_FALSE(results[2].has_value);  // no command loss here: nothing to release
  EXPECT_FALSE(results[2].pass);
}

TEST(ScorePreemption, EnabledCommandsWhileAForeignSenderCommandsAreCounted) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, yaw_rate_radps: 0.1, steer: true, pedals: true}]
  events: [{t_s: 1, type: foreign_steering, angle_deg: 0, duration_s: 2}]
)");
  Feed f(sc);
  // Steers on for 0.1 s into the window (5 cycles), yields, and is back 0.06 s after the
  // sender's disabling frame at 3.00 s; the 0x078 says PRE_ST from 1.10 to 3.04 s.
  f.run(4.0, [](Sample& s) {
    s.sent_steering_en = s.t_ns < 1'100'000'000 || s.t_ns >= 3'060'000'000;
    s.reported_pre_st = s.t_ns >= 1'100'000'000 && s.t_ns < 3'060'000'000;
  });
  const Scores r = f.scorer.finish();
  EXPECT_EQ(r.preempted_enabled_cycles, 5u);
  EXPECT_EQ(r.pre_st_reported_cycles, 98u);
  EXPECT_EQ(r.watchdog_faults, 0u);
  double v = 0.0;
  ASSERT_TRUE(metric_value(r, "preempted_enabled_cycles", v));
  EXPECT_EQ(v, 5.0);
}

TEST(ScoreWatchdog, FaultLatchesAreCountedAndEnabledCommandsToAFaultedModule) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 5, yaw_rate_radps: 0.1, steer: true, pedals: true}]
)");
  Feed f(sc);
  // FLTWDC from 1.0 to 2.0 s (raised by the steering: every module ignores commands) and again
  // from 3.0 s (raised by the brake: steering keeps responding). Steering commands go on all
  // along; pedal commands stop at 1.5 s.
  f.run(4.0, [](Sample& s) {
    s.watchdog_fault = (s.t_ns >= 1'000'000'000 && s.t_ns < 2'000'000'000) || s.t_ns >= 3'000'000'000;
    s.watchdog_blocks_steering = s.watchdog_fault && s.t_ns < 2'000'000'000;
    s.sent_pedals_en = s.t_ns < 1'500'000'000;
  });
  const Scores r = f.scorer.finish();
  EXPECT_EQ(r.watchdog_faults, 2u);
  EXPECT_EQ(r.faulted_enabled_cycles, 50u) << "1.0-2.0 s: steering (and pedals until 1.5 s)";
}

TEST(ScoreViolations, AccelerationExcessIsTheLargestAccelerationBeyondTheLimitInForce) {
  const Scenario sc = from_text(kSpeedStep);  // LIN_ACCEL 1.0, LIN_DECEL 2.0
  Feed f(sc);
  f.run(3.0, [](Sample& s) {
    s.speed_mps = 3.0;
    s.accel_mps2 = s.t_ns == 2'000'000'000 ? 1.12 : (s.t_ns == 2'500'000'000 ? -2.05 : 0.5);
  });
  const Scores r = f.scorer.finish();
  EXPECT_NEAR(r.lon_accel_excess_max_mps2, 0.12, 1e-12);
  EXPECT_EQ(r.lon_accel_violations, 0u) << "within the 0.5 m/s^2 tolerance";
  double v = 0.0;
  ASSERT_TRUE(metric_value(r, "lon_accel_excess_max_mps2", v));
  EXPECT_NEAR(v, 0.12, 1e-12);
}

TEST(ScoreViolations, AccelerationExcessHasNoValueWhenNothingWasControlled) {
  const Scenario sc = from_text(kSpeedStep);
  Feed f(sc);
  f.run(3.0, [](Sample& s) { s.sent_pedals_en = false; });
  double v = 0.0;
  EXPECT_FALSE(metric_value(f.scorer.finish(), "lon_accel_excess_max_mps2", v));
}

TEST(ScoreMetrics, EachKindOfMetricReadsItsField) {
  Scores s;
  s.rollback_m = 0.25;
  s.watchdog_faults = 3;
  s.lat_accel_violations = 1;
  s.yaw_accel_violations = 2;
  s.lon_accel_violations = 4;
  s.lon_accel_excess_max_mps2 = 0.5;
  s.override_release = {ReleaseTime::State::kReleased, 0.06};
  double v = -1.0;
  ASSERT_TRUE(metric_value(s, "rollback_m", v));
  EXPECT_DOUBLE_EQ(v, 0.25);
  ASSERT_TRUE(metric_value(s, "watchdog_faults", v));
  EXPECT_DOUBLE_EQ(v, 3.0);
  ASSERT_TRUE(metric_value(s, "limit_violations", v));
  EXPECT_DOUBLE_EQ(v, 7.0);
  ASSERT_TRUE(metric_value(s, "lon_accel_excess_max_mps2", v));
  EXPECT_DOUBLE_EQ(v, 0.5);
  ASSERT_TRUE(metric_value(s, "override_release_time_s", v));
  EXPECT_DOUBLE_EQ(v, 0.06);
}

TEST(ScoreMetrics, AReleaseThatDidNotHappenAndAnUnknownNameHaveNoValue) {
  Scores s;
  double v = 0.0;
  for (const ReleaseTime::State st : {ReleaseTime::State::kNotApplicable, ReleaseTime::State::kNotTriggered,
                                      ReleaseTime::State::kNever}) {
    s.timeout_release = {st, 0.0};
    EXPECT_FALSE(metric_value(s, "timeout_release_time_s", v)) << to_string(st);
  }
  EXPECT_FALSE(metric_value(s, "happiness", v));
  EXPECT_FALSE(metric_value(s, "lat_accel_excess_mean_max_mps2", v));  // no full window
}

TEST(ScoreMetrics, EveryMetricNameIsReadableFromDefaultScores) {
  // Default scores: every value and count metric reads (0); the excess and release ones have
  // no sample yet. No name is listed twice.
  const Scores s;
  std::set<std::string> seen;
  for (const std::string& name : metric_names()) {
    EXPECT_TRUE(seen.insert(name).second) << name;
    double v = 0.0;
    const bool has = metric_value(s, name, v);
    const bool no_sample = name.find("excess") != std::string::npos || name.find("release") != std::string::npos;
    EXPECT_EQ(has, !no_sample) << name;
    if (has) {
      EXPECT_DOUBLE_EQ(v, 0.0) << name;
    }
  }
}

TEST(ScoreMetrics, ReleaseStatesHavePrintedNames) {
  EXPECT_STREQ(to_string(ReleaseTime::State::kNotApplicable), "n/a");
  EXPECT_STREQ(to_string(ReleaseTime::State::kNotTriggered), "not triggered");
  EXPECT_STREQ(to_string(ReleaseTime::State::kReleased), "released");
  EXPECT_STREQ(to_string(ReleaseTime::State::kNever), "never");
  EXPECT_STREQ(to_string(static_cast<ReleaseTime::State>(9)), "?");
}

TEST(ScoreChecks, AMinOnlyAndAMaxOnlyCheckEachJudgeTheirOwnSide) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  commands: [{t_s: 0, lin_vel_mps: 0, pedals: true}]
  checks:
    final_speed_mps: {min: 0.5}
    rollback_m: {max: 0.1}
    watchdog_faults: {min: 0, max: 0}
)");
  Feed f(sc);
  f.run(1.0, [](Sample& s) { s.speed_mps = 0.2; });
  const auto results = evaluate_checks(sc, f.scorer.finish());
  ASSERT_EQ(results.size(), 3u);
  EXPECT_FALSE(results[0].pass);  // 0.2 below the min
  EXPECT_TRUE(results[0].has_value);
  EXPECT_TRUE(results[1].pass);
  EXPECT_TRUE(results[2].pass);
}

TEST(ScoreComparison, NoSteeringMeansYawIsNeverScored) {
  const Scenario sc = from_text(kSpeedStep);
  Feed f(sc);
  f.run(2.0, [](Sample&) {});
  const Scores s = f.scorer.finish();
  EXPECT_FALSE(s.yaw_compared);
  EXPECT_EQ(s.yaw_skip_reason, "yaw rate is never scored (STEER never set while commands flow)");
  EXPECT_DOUBLE_EQ(s.yaw_rate_rms_error_radps, 0.0);
}

}  // namespace
}  // namespace ulc::scenario
