#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ulc/core/command_intake.hpp"
#include "ulc/core/limits.hpp"

namespace ulc::core {
namespace {

TEST(ClampTo, PassesValuesInsideUntouched) {
  const Limited l = clamp_to(1.5, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(l.value, 1.5);
  EXPECT_FALSE(l.acted);
}

TEST(ClampTo, CutsBothEndsAndSaysSo) {
  EXPECT_EQ(clamp_to(3.0, 1.0, 2.0).value, 2.0);
  EXPECT_TRUE(clamp_to(3.0, 1.0, 2.0).acted);
  EXPECT_EQ(clamp_to(-3.0, 1.0, 2.0).value, 1.0);
  EXPECT_TRUE(clamp_to(-3.0, 1.0, 2.0).acted);
}

TEST(ClampTo, NanComesOutAtTheLowerBound) {
  const Limited l = clamp_to(std::numeric_limits<double>::quiet_NaN(), -1.0, 1.0);
  EXPECT_EQ(l.value, -1.0);
  EXPECT_TRUE(l.acted);
}

TEST(StepToward, MovesAtMostMaxStep) {
  EXPECT_DOUBLE_EQ(step_toward(0.0, 10.0, 0.5).value, 0.5);
  EXPECT_TRUE(step_toward(0.0, 10.0, 0.5).acted);
  EXPECT_DOUBLE_EQ(step_toward(0.0, -10.0, 0.5).value, -0.5);
  EXPECT_DOUBLE_EQ(step_toward(0.0, 0.25, 0.5).value, 0.25);
  EXPECT_FALSE(step_toward(0.0, 0.25, 0.5).acted);
}

TEST(Interpolate, IsLinearBetweenPointsAndFlatOutside) {
  params::LinAccelTable t;  // shipped: 0:1.5 5:1.5 10:1.2 20:0.8 30:0.6
  EXPECT_DOUBLE_EQ(interpolate(t, -1.0), 1.5);
  EXPECT_DOUBLE_EQ(interpolate(t, 2.0), 1.5);
  EXPECT_DOUBLE_EQ(interpolate(t, 7.5), 1.35);
  EXPECT_DOUBLE_EQ(interpolate(t, 15.0), 1.0);
  EXPECT_DOUBLE_EQ(interpolate(t, 45.0), 0.6);
}

TEST(SaturateLinVel, ClampsToTheSpecRange) {
  EXPECT_DOUBLE_EQ(saturate_lin_vel(50.0).value, 45.0);
  EXPECT_TRUE(saturate_lin_vel(50.0).acted);
  EXPECT_DOUBLE_EQ(saturate_lin_vel(-8.0).value, -7.0);
  EXPECT_TRUE(saturate_lin_vel(-8.0).acted);
  EXPECT_DOUBLE_EQ(saturate_lin_vel(-7.0).value, -7.0);
  EXPECT_FALSE(saturate_lin_vel(-7.0).acted);
  EXPECT_FALSE(saturate_lin_vel(44.99).acted);
}

TEST(ConfigField, ZeroMeansTheDefault) {
  const ConfigField f = config_field(0.0, 0.3, 6.0, 1.5);
  EXPECT_DOUBLE_EQ(f.value, 1.5);
  EXPECT_TRUE(f.defaulted);
  EXPECT_FALSE(f.saturated);
}

TEST(ConfigField, OneLsbSaturatesUpToTheMinimum) {
  const ConfigField f = config_field(0.025, 0.3, 3.0, 1.0);  // LIN_ACCEL raw 1
  EXPECT_DOUBLE_EQ(f.value, 0.3);
  EXPECT_TRUE(f.saturated);
  EXPECT_FALSE(f.defaulted);
}

TEST(ConfigField, NonFiniteIsTakenAsTheDefault) {
  EXPECT_TRUE(config_field(std::numeric_limits<double>::infinity(), 0.3, 3.0, 1.0).defaulted);
  EXPECT_TRUE(config_field(std::nan(""), 0.3, 3.0, 1.0).defaulted);
}

TEST(IntakeConfig, SaturatesEveryFieldToItsSpecRange) {
  dbw::UlcCfg cfg;
  cfg.lin_accel_mps2 = 6.375;   // raw 255
  cfg.lin_decel_mps2 = 6.375;   // raw 255
  cfg.lat_accel_mps2 = 0.05;    // raw 1
  cfg.ang_accel_radps2 = 5.1;   // raw 255, the maximum itself
  LimitFlags lim;
  const EffectiveConfig e = intake_config(cfg, true, params::ConfigDefaults{}, 0.0, lim);
  EXPECT_DOUBLE_EQ(e.lin_accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(e.lin_decel_mps2, 6.0);
  EXPECT_DOUBLE_EQ(e.lat_accel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(e.ang_accel_radps2, 5.1);
  EXPECT_TRUE(lim[Limit::kLinAccelSaturated]);
  EXPECT_TRUE(lim[Limit::kLinDecelSaturated]);
  EXPECT_TRUE(lim[Limit::kLatAccelSaturated]);
  EXPECT_FALSE(lim[Limit::kAngAccelSaturated]);
  EXPECT_FALSE(lim[Limit::kLinAccelDefaulted]);
}

TEST(IntakeConfig, TimedOutConfigRestoresEveryDefault) {
  dbw::UlcCfg cfg{2.0, 2.0, 2.0, 2.0};
  LimitFlags lim;
  const EffectiveConfig e = intake_config(cfg, false, params::ConfigDefaults{}, 15.0, lim);
  EXPECT_DOUBLE_EQ(e.lin_accel_mps2, 1.0);  // table at |SPEED_REF| = 15 m/s
  EXPECT_DOUBLE_EQ(e.lin_decel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(e.lat_accel_mps2, 4.0);
  EXPECT_DOUBLE_EQ(e.ang_accel_radps2, 1.0);
  EXPECT_TRUE(lim[Limit::kLinAccelDefaulted]);
  EXPECT_TRUE(lim[Limit::kLinDecelDefaulted]);
  EXPECT_TRUE(lim[Limit::kLatAccelDefaulted]);
  EXPECT_TRUE(lim[Limit::kAngAccelDefaulted]);
}

TEST(IntakeConfig, LinAccelTableIsReadAtTheReferenceSpeedMagnitude) {
  LimitFlags lim;
  const EffectiveConfig e = intake_config(dbw::UlcCfg{}, true, params::ConfigDefaults{}, -7.5, lim);
  EXPECT_DOUBLE_EQ(e.lin_accel_mps2, 1.35);
}

TEST(LimitFlags, NamesEveryLimit) {
  for (std::size_t i = 0; i < kLimitCount; ++i) {
    EXPECT_STRNE(to_string(static_cast<Limit>(i)), "unknown") << i;
  }
}

}  // namespace
}  // namespace ulc::core
