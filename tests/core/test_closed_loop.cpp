// The controller in closed loop with tests/core/plant.hpp: a point mass with the simulator's
// kind of lags and creep, a kinematic bicycle with understeer, a lagged steering actuator, and
// "true" parameters that differ from the controller's (mass 2300 vs 2242 kg, drag, rolling
// resistance, creep, understeer). A sanity check that the laws close the loop, not a score.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/core/fixtures.hpp"
#include "tests/core/plant.hpp"

namespace ulc::core {
namespace {

using test::Loop;

class ClosedLoop : public ::testing::Test {
 protected:
  ClosedLoop() {
    loop.command.steer = true;
    loop.command.pedals = true;
    loop.config = {1.0, 1.5, 4.0, 1.0};
  }
  Controller ulc{test::pacifica(), test::shipped()};
  Loop loop{ulc};
};

TEST_F(ClosedLoop, ReachesAndHoldsTenMetresPerSecond) {
  loop.run(1.0);
  loop.command.lin_vel_mps = 10.0;
  double sq = 0.0;
  int n = 0;
  double v_max = 0.0;
  loop.run(20.0, [&](Loop& l) {
    const double e = l.out.diag.reference.speed_mps - l.plant.v;
    sq += e * e;
    ++n;
    v_max = std::max(v_max, l.plant.v);
  });
  EXPECT_NEAR(loop.plant.v, 10.0, 0.05);
  // The launch starts at the lightest car's share of LIN_ACCEL (0.85, AccelLimiter) until the
  // car shows it is heavier: about 0.11 m/s RMS.
  EXPECT_LT(std::sqrt(sq / n), 0.12) << "RMS of SPEED_REF - v";
  EXPECT_LT(v_max, 10.25) << "overshoot";
  EXPECT_EQ(loop.out.diag.reference.mode, TrackingMode::kTight);
  // Holding it: 5 s more within 5 cm/s.
  loop.run(5.0, [&](Loop& l) { EXPECT_NEAR(l.plant.v, 10.0, 0.05); });
}

TEST_F(ClosedLoop, StopsAndHoldsWithoutCreeping) {
  loop.command.lin_vel_mps = 10.0;
  loop.run(15.0);
  loop.command.lin_vel_mps = 0.0;
  loop.run(10.0);
  EXPECT_EQ(loop.plant.v, 0.0);
  EXPECT_EQ(loop.out.diag.speed.state, LonState::kHolding);
  const double x = loop.plant.x;
  loop.run(5.0);
  EXPECT_LT(std::fabs(loop.plant.x - x), 0.005) << "creep against the hold";
  // The slope is known (flat): the hold is what creep needs, 1.3 x 350 + 100 N-m, not the full
  // 1600 N-m, so the launch lets go sooner.
  EXPECT_NEAR(loop.out.brake.pcmd, 1.3 * 350.0 + 100.0, 30.0);
}

TEST_F(ClosedLoop, HoldsStartsAndStopsOnATenPercentGrade) {
  loop.plant.params().grade = 0.10;
  loop.plant.gear = dbw::Gear::kPark;
  loop.command.shift = true;
  loop.command.park = true;
  loop.run(2.0);  // held in park, brake on
  const double x0 = loop.plant.x;
  double x_min = x0;
  loop.command.lin_vel_mps = 3.0;  // out of park, up the hill
  loop.run(12.0, [&](Loop& l) { x_min = std::min(x_min, l.plant.x); });
  EXPECT_EQ(loop.plant.gear, dbw::Gear::kDrive);
  EXPECT_NEAR(loop.plant.v, 3.0, 0.05);
  EXPECT_GT(x_min, x0 - 0.05) << "rollback at the start";
  loop.command.lin_vel_mps = 0.0;
  loop.run(6.0);
  EXPECT_EQ(loop.plant.v, 0.0);
  const double x_stop = loop.plant.x;
  loop.run(10.0);
  EXPECT_LT(std::fabs(loop.plant.x - x_stop), 0.005) << "rolls while held on the hill";
}

TEST_F(ClosedLoop, ReversesThroughTheGear) {
  loop.command.shift = true;
  loop.command.lin_vel_mps = -2.0;
  loop.run(10.0);
  EXPECT_EQ(loop.plant.gear, dbw::Gear::kReverse);
  EXPECT_NEAR(loop.plant.v, -2.0, 0.05);
  EXPECT_LT(loop.plant.x, -5.0);
}

TEST_F(ClosedLoop, TracksAYawRateDespiteTheUndersteerMismatch) {
  loop.command.lin_vel_mps = 10.0;
  loop.run(15.0);
  loop.command.yaw_cmd = 0.2;
  loop.run(4.0);
  EXPECT_NEAR(loop.plant.yaw_rate, 0.2, 0.002);
  loop.command.yaw_cmd = -0.1;
  loop.run(4.0);
  EXPECT_NEAR(loop.plant.yaw_rate, -0.1, 0.002);
}

TEST_F(ClosedLoop, TracksACurvature) {
  loop.command.lin_vel_mps = 10.0;
  loop.run(15.0);
  loop.command.curv = true;
  loop.command.yaw_cmd = 0.02;  // 50 m radius
  loop.run(5.0);
  EXPECT_NEAR(loop.plant.yaw_rate / loop.plant.v, 0.02, 0.0002);
}

TEST_F(ClosedLoop, LateralAccelerationStaysWithinLatAccel) {
  loop.config.lat_accel_mps2 = 2.0;
  loop.command.lin_vel_mps = 15.0;
  loop.run(20.0);
  loop.command.yaw_cmd = 0.5;  // asks for 7.5 m/s^2
  // The feedback acts on the yaw rate the controller measures: from wheel speeds quantised to
  // 0.01 rad/s, r_w (w_RR - w_RL) / track moves in steps of 0.365 * 0.01 / 1.73 = 0.0021 rad/s
  // (1.6 % of this turn's 0.133 rad/s), so the measured lateral acceleration dithers between
  // two steps and the true one may sit anywhere within a step. The law holds the measured one
  // on average: its mean over the last second is what is checked.
  const double half_track = loop.plant.params().track_width_m / 2.0;
  const double r_w = loop.plant.params().wheel_radius_m;
  auto q = [](double value) { return std::round(value / 0.01) * 0.01; };
  auto measured_lat_accel = [&](const Loop& l) {
    const double w_rl = q((l.plant.v - l.plant.yaw_rate * half_track) / r_w);
    const double w_rr = q((l.plant.v + l.plant.yaw_rate * half_track) / r_w);
    return (r_w * (w_rr - w_rl) / (2.0 * half_track)) * (r_w * (w_rl + w_rr) / 2.0);
  };
  double a_lat_max = 0.0;
  loop.run(4.0, [&](Loop& l) { a_lat_max = std::max(a_lat_max, std::fabs(l.plant.yaw_rate * l.plant.v)); });
  double measured_sum = 0.0;
  double true_sum = 0.0;
  int samples = 0;
  loop.run(1.0, [&](Loop& l) {
    a_lat_max = std::max(a_lat_max, std::fabs(l.plant.yaw_rate * l.plant.v));
    measured_sum += measured_lat_accel(l);
    true_sum += l.plant.yaw_rate * l.plant.v;
    ++samples;
  });
  // The bound is a steering-wheel angle from the controller's model, whose understeer is 18 %
  // above the plant's: the car first turns ~3 % tighter, until the yaw-rate feedback pulls the
  // curvature back to the bound.
  EXPECT_LT(a_lat_max, 2.0 * 1.05);
  ASSERT_GT(samples, 0);
  EXPECT_NEAR(measured_sum / samples, 2.0, 2.0 * 0.01);
  const double yaw_lsb = r_w * 0.01 / (2.0 * half_track);
  EXPECT_NEAR(true_sum / samples, 2.0, 2.0 * 0.01 + yaw_lsb * loop.plant.v);
}

}  // namespace
}  // namespace ulc::core
