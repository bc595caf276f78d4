// The plant models against closed-form results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harness.hpp"
#include "ulc/sim/lateral.hpp"
#include "ulc/sim/longitudinal.hpp"
#include "ulc/sim/steering_actuator.hpp"

namespace ulc::sim {
namespace {

using test::quiet_sim_params;
using test::vehicle_params;

constexpr double kDt = 1e-3;
constexpr double kG = LongitudinalModel::kGravity;

/// Root of f on [lo, hi] by bisection (f(lo) and f(hi) of opposite sign).
template <class F>
double bisect(F f, double lo, double hi) {
  const bool rising = f(hi) > f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == rising ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

void run(LongitudinalModel& m, const LongitudinalInput& in, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) m.step(in);
}

// --- Longitudinal ------------------------------------------------------------------------------

TEST(Longitudinal, ConstantThrottleTerminalSpeedSolvesDriveEqualsDragPlusRolling) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams::Longitudinal p = quiet_sim_params().longitudinal;
  for (const double q : {0.2, 0.3}) {
    // F_drive(v) = q min(T_max, P_max r / v) / r = rho/2 CdA v^2 + C_rr m g.
    const auto net = [&](double s) {
      const double drive = q * std::min(v.max_drive_torque_nm, v.max_drive_power_w * v.wheel_radius_m / s) /
                           v.wheel_radius_m;
      return drive - 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * s * s -
             p.rolling_resistance * p.mass_kg * kG;
    };
    const double v_terminal = bisect(net, 5.0, 100.0);
    LongitudinalModel m(v, p, kDt);
    m.reset(0.9 * v_terminal);
    run(m, LongitudinalInput{q, 0.0, dbw::Gear::kDrive}, 400.0);
    EXPECT_NEAR(m.speed_mps(), v_terminal, 1e-3) << "throttle " << q;
    EXPECT_GT(v_terminal, 30.0);  // a fast enough case to be power-limited, not torque-limited
  }
}

TEST(Longitudinal, StoppingDistanceUnderConstantBrakeTorqueIsV0SquaredOver2aPlusLagTerm) {
  params::SimParams::Longitudinal p = quiet_sim_params().longitudinal;
  p.drag_area_m2 = 0.0;
  p.rolling_resistance = 0.0;
  const params::VehicleParams v = vehicle_params();
  const double v0 = 20.0;
  const double torque = 6000.0;
  const double a = torque / (v.wheel_radius_m * p.mass_kg);
  for (const double tau : {0.0, 0.12, 0.3}) {
    p.brake_lag_s = tau;
    LongitudinalModel m(v, p, kDt);
    m.reset(v0);
    // The brake torque rises as T (1 - exp(-t/tau)), so the car stops after
    //   s = v0^2 / (2a) + v0 tau - a tau^2 / 2   (exp(-t_stop/tau) is negligible here).
    const double expected = v0 * v0 / (2.0 * a) + v0 * tau - 0.5 * a * tau * tau;
    int steps = 0;
    while (!m.stopped() && steps < 100000) {
      m.step(LongitudinalInput{0.0, torque, dbw::Gear::kNeutral});
      ++steps;
    }
    ASSERT_TRUE(m.stopped());
    EXPECT_NEAR(m.distance_m(), expected, 0.03) << "brake lag " << tau << " s";
  }
}

/// Parks the car with `brake_nm` applied on the flat, then tilts the road to `grade`.
LongitudinalModel parked_on_grade(double grade, double brake_nm, dbw::Gear gear) {
  LongitudinalModel m(vehicle_params(), quiet_sim_params().longitudinal, kDt);
  run(m, LongitudinalInput{0.0, brake_nm, gear}, 2.0);
  m.set_grade(grade);
  return m;
}

/// Brake torque that exactly balances gravity less rolling resistance on a grade.
double holding_torque_nm(double grade) {
  const auto p = quiet_sim_params().longitudinal;
  const double theta = std::atan(grade);
  return (p.mass_kg * kG * (std::sin(theta) - p.rolling_resistance * std::cos(theta))) *
         vehicle_params().wheel_radius_m;
}

TEST(Longitudinal, HoldsOn10PercentGradeWithEnoughBrakeWithoutJitter) {
  const double brake = 1.05 * holding_torque_nm(0.10);
  LongitudinalModel m = parked_on_grade(0.10, brake, dbw::Gear::kNeutral);
  for (int i = 0; i < 10000; ++i) {
    m.step(LongitudinalInput{0.0, brake, dbw::Gear::kNeutral});
    ASSERT_EQ(m.speed_mps(), 0.0) << "step " << i;  // exactly 0: no sign-flipping at rest
    ASSERT_EQ(m.accel_mps2(), 0.0);
    ASSERT_TRUE(m.stopped());
  }
}

TEST(Longitudinal, RollsBackOn10PercentGradeWithoutBrake) {
  LongitudinalModel m = parked_on_grade(0.10, 0.0, dbw::Gear::kNeutral);
  run(m, LongitudinalInput{0.0, 0.0, dbw::Gear::kNeutral}, 1.0);
  const auto p = quiet_sim_params().longitudinal;
  const double theta = std::atan(0.10);
  // Rolling backwards, rolling resistance acts forwards: a = -g sin(theta) + C_rr g cos(theta).
  const double a = -kG * std::sin(theta) + p.rolling_resistance * kG * std::cos(theta);
  EXPECT_NEAR(m.speed_mps(), a * 1.0, 2e-3);
  EXPECT_FALSE(m.stopped());
}

TEST(Longitudinal, BrakeJustBelowTheHoldingTorqueRollsJustAboveHolds) {
  const double hold = holding_torque_nm(0.10);
  {
    LongitudinalModel m = parked_on_grade(0.10, 0.98 * hold, dbw::Gear::kNeutral);
    run(m, LongitudinalInput{0.0, 0.98 * hold, dbw::Gear::kNeutral}, 2.0);
    EXPECT_LT(m.speed_mps(), 0.0);
  }
  {
    LongitudinalModel m = parked_on_grade(0.10, 1.02 * hold, dbw::Gear::kNeutral);
    run(m, LongitudinalInput{0.0, 1.02 * hold, dbw::Gear::kNeutral}, 2.0);
    EXPECT_EQ(m.speed_mps(), 0.0);
  }
}

TEST(Longitudinal, ParkLocksTheWheelsOnAGrade) {
  LongitudinalModel m = parked_on_grade(0.10, 0.0, dbw::Gear::kPark);
  run(m, LongitudinalInput{1.0, 0.0, dbw::Gear::kPark}, 5.0);  // even with the throttle floored
  EXPECT_EQ(m.speed_mps(), 0.0);
  EXPECT_EQ(m.distance_m(), 0.0);
}

TEST(Longitudinal, ReverseGearDrivesBackwards) {
  LongitudinalModel m(vehicle_params(), quiet_sim_params().longitudinal, kDt);
  run(m, LongitudinalInput{0.1, 0.0, dbw::Gear::kReverse}, 3.0);
  EXPECT_LT(m.speed_mps(), -1.0);
}

TEST(Longitudinal, IdleCreepInDriveSettlesWhereCreepEqualsResistance) {
  const params::VehicleParams v = vehicle_params();
  const auto p = quiet_sim_params().longitudinal;
  // T_c (1 - v / v_fade) / r = rho/2 CdA v^2 + C_rr m g
  const auto net = [&](double s) {
    return p.creep_torque_nm * (1.0 - s / p.creep_fade_speed_mps) / v.wheel_radius_m -
           0.5 * p.air_density_kgpm3 * p.drag_area_m2 * s * s - p.rolling_resistance * p.mass_kg * kG;
  };
  const double v_creep = bisect(net, 0.0, p.creep_fade_speed_mps);
  LongitudinalModel m(v, p, kDt);
  run(m, LongitudinalInput{0.0, 0.0, dbw::Gear::kDrive}, 60.0);
  EXPECT_NEAR(m.speed_mps(), v_creep, 1e-3);
}

TEST(Longitudinal, PowertrainLagIsFirstOrder) {
  const params::VehicleParams v = vehicle_params();
  const auto p = quiet_sim_params().longitudinal;
  LongitudinalModel m(v, p, kDt);
  // Held by the brake, so the demand stays q T_max at v = 0.
  run(m, LongitudinalInput{0.2, 12000.0, dbw::Gear::kDrive}, p.powertrain_lag_s);
  EXPECT_NEAR(m.axle_torque_nm() / (0.2 * v.max_drive_torque_nm), 1.0 - std::exp(-1.0), 1e-9);
  EXPECT_EQ(m.speed_mps(), 0.0);
}

// --- Lateral -----------------------------------------------------------------------------------

TEST(Lateral, SteadyStateYawRateMatchesTheBicycleFormula) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  const auto& p = sp.lateral;
  const double m = sp.longitudinal.mass_kg;
  const double a = v.cg_to_front_axle_m;
  const double b = v.wheelbase_m - a;
  const double L = v.wheelbase_m;
  // K_us = m (b / C_f - a / C_r) / L, and r = u delta / (L + K_us u^2).
  const double k_us = m * (b / p.cornering_stiffness_front_npr - a / p.cornering_stiffness_rear_npr) / L;
  ASSERT_GT(k_us, 0.0);  // the Pacifica understeers
  const double delta = 0.02;
  for (const double u : {8.0, 20.0, 30.0}) {
    LateralModel model(v, p, m, kDt);
    for (int i = 0; i < 10000; ++i) model.step(u, delta);
    const double r = u * delta / (L + k_us * u * u);
    EXPECT_NEAR(model.yaw_rate_radps(), r, 1e-9 * std::abs(r) + 1e-12) << "u = " << u;
    EXPECT_NEAR(model.lateral_accel_mps2(), u * r, 1e-6) << "u = " << u;
    EXPECT_DOUBLE_EQ(model.understeer_gradient(), k_us);
  }
}

TEST(Lateral, KinematicBelowTheBlendSpeed) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  LateralModel model(v, sp.lateral, sp.longitudinal.mass_kg, kDt);
  const double u = 1.5;
  const double delta = 0.4;
  model.step(u, delta);
  EXPECT_DOUBLE_EQ(model.yaw_rate_radps(), u * std::tan(delta) / v.wheelbase_m);
  EXPECT_DOUBLE_EQ(model.lateral_velocity_mps(),
                   (v.wheelbase_m - v.cg_to_front_axle_m) * model.yaw_rate_radps());
  EXPECT_EQ(model.blend_weight(), 0.0);
}

TEST(Lateral, KinematicInReverse) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  LateralModel model(v, sp.lateral, sp.longitudinal.mass_kg, kDt);
  model.step(-5.0, 0.1);
  EXPECT_DOUBLE_EQ(model.yaw_rate_radps(), -5.0 * std::tan(0.1) / v.wheelbase_m);
}

TEST(Lateral, BlendIsContinuousThroughTheBlendBand) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  LateralModel model(v, sp.lateral, sp.longitudinal.mass_kg, kDt);
  const double delta = 0.05;
  double u = 1.0;
  model.step(u, delta);
  double r_prev = model.yaw_rate_radps();
  double max_jump = 0.0;
  for (int i = 0; i < 8000; ++i) {  // 1 -> 9 m/s at 1 m/s^2 through the 3..6 m/s band
    u += kDt;
    model.step(u, delta);
    max_jump = std::max(max_jump, std::abs(model.yaw_rate_radps() - r_prev));
    r_prev = model.yaw_rate_radps();
  }
  // Pure kinematic growth is tan(delta)/L * du = 1.6e-5 rad/s per step; allow a few times that.
  EXPECT_LT(max_jump, 1e-4);
}

TEST(Lateral, SameAngleTellsTheZerosApartAndNeverHoldsANaN) {
  // The sin/cos kept for a repeated angle must be those of the very bits: sin(-0) is -0.
  EXPECT_TRUE(same_angle(0.25, 0.25));
  EXPECT_TRUE(same_angle(-0.0, -0.0));
  EXPECT_FALSE(same_angle(0.0, -0.0));
  EXPECT_FALSE(same_angle(-0.0, 0.0));
  EXPECT_FALSE(same_angle(0.25, std::nextafter(0.25, 1.0)));
  EXPECT_FALSE(same_angle(std::nan(""), std::nan("")));
}

TEST(Lateral, SinCosTrackerStaysWithin1e14OfLibmOverTenMinutesOfSteps) {
  // Ten minutes of 1 ms steps of a heading that turns both ways at up to 1 rad/s.
  SinCosTracker tracker;
  double psi = 0.0;
  double worst = 0.0;
  for (int k = 0; k < 600'000; ++k) {
    psi += 1e-3 * std::sin(1e-4 * k);
    const AngleTrig& t = tracker.at(psi);
    ASSERT_EQ(t.angle_rad, psi);
    worst = std::max({worst, std::abs(t.cos - std::cos(psi)), std::abs(t.sin - std::sin(psi))});
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(Lateral, SinCosTrackerIsExactAfterAJumpAndEveryThousandthStep) {
  SinCosTracker tracker;
  const AngleTrig& jump = tracker.at(2.0);  // a step above 1/64 rad: libm's own values
  EXPECT_EQ(jump.cos, std::cos(2.0));
  EXPECT_EQ(jump.sin, std::sin(2.0));
  double psi = 2.0;
  for (int k = 1; k < SinCosTracker::kExactEvery; ++k) {
    tracker.at(psi += 1e-4);
  }
  psi += 1e-4;
  const AngleTrig& resync = tracker.at(psi);
  EXPECT_EQ(resync.cos, std::cos(psi));
  EXPECT_EQ(resync.sin, std::sin(psi));
}

TEST(Lateral, StraightAndCurvedStretchesMoveThePoseByTheMidpointHeading) {
  // Kinematic (below the blend): r = u tan(delta) / L, psi_mid = psi + r dt / 2; the wheel is
  // held, then turned, then held again, so the kept sin/cos are reused, rotated and refreshed.
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  LateralModel lat(v, sp.lateral, sp.longitudinal.mass_kg, kDt);
  lat.reset(1.0, 2.0, 0.3);
  double x = 1.0;
  double y = 2.0;
  double psi = 0.3;
  const double u = 0.5 * sp.lateral.kinematic_below_mps;
  for (int k = 0; k < 300; ++k) {
    const double delta = k < 100 ? 0.0 : (k < 200 ? 0.001 * (k - 100) : 0.1);
    lat.step(u, delta);
    const double r = u * std::tan(delta) / v.wheelbase_m;
    const double vy = (v.wheelbase_m - v.cg_to_front_axle_m) * r;
    const double psi_mid = psi + 0.5 * r * kDt;
    x += (u * std::cos(psi_mid) - vy * std::sin(psi_mid)) * kDt;
    y += (u * std::sin(psi_mid) + vy * std::cos(psi_mid)) * kDt;
    psi += r * kDt;
    ASSERT_NEAR(lat.x_m(), x, 1e-13) << "step " << k;
    ASSERT_NEAR(lat.y_m(), y, 1e-13) << "step " << k;
    ASSERT_EQ(lat.yaw_rad(), psi) << "step " << k;
  }
}

TEST(Lateral, DrivesACircleOfTheSteadyStateRadius) {
  const params::VehicleParams v = vehicle_params();
  const params::SimParams sp = quiet_sim_params();
  LateralModel model(v, sp.lateral, sp.longitudinal.mass_kg, kDt);
  const double u = 2.0;  // kinematic: radius L / tan(delta) at the rear axle
  const double delta = 0.2;
  const double period_s = 2.0 * 3.14159265358979323846 / (u * std::tan(delta) / v.wheelbase_m);
  const int steps = static_cast<int>(std::lround(period_s / kDt));
  for (int i = 0; i < steps; ++i) model.step(u, delta);
  EXPECT_NEAR(model.x_m(), 0.0, 0.02);
  EXPECT_NEAR(model.y_m(), 0.0, 0.02);
}

// --- Steering actuator -------------------------------------------------------------------------

SteeringInput angle_target(double deg, double svel = 500.0) {
  SteeringInput in;
  in.mode = SteerMode::kAngle;
  in.target_deg = deg;
  in.rate_limit_degps = svel;
  return in;
}

TEST(SteeringActuator, SvelLimitsTheWheelRate) {
  SteeringActuator act(vehicle_params(), quiet_sim_params().steering, kDt);
  double max_rate = 0.0;
  int steps_to_290 = -1;
  for (int i = 0; i < 5000; ++i) {
    act.step(angle_target(300.0, 100.0));
    max_rate = std::max(max_rate, std::abs(act.rate_degps()));
    if (steps_to_290 < 0 && act.angle_deg() >= 290.0) steps_to_290 = i + 1;
  }
  EXPECT_LE(max_rate, 100.0 + 1e-9);
  const auto s = quiet_sim_params().steering;
  // 2.9 s of ramp, plus the delay and the lag's steady ramp-following error (100 deg/s * tau).
  EXPECT_NEAR(steps_to_290 * kDt, 2.9 + s.delay_s + s.lag_s, 0.01);
}

TEST(SteeringActuator, PhysicalRateCapsSvel) {
  params::VehicleParams v = vehicle_params();
  v.max_steering_wheel_rate_degps = 200.0;
  SteeringActuator act(v, quiet_sim_params().steering, kDt);
  double max_rate = 0.0;
  for (int i = 0; i < 3000; ++i) {
    act.step(angle_target(400.0, 500.0));
    max_rate = std::max(max_rate, std::abs(act.rate_degps()));
  }
  EXPECT_LE(max_rate, 200.0 + 1e-9);
  EXPECT_GT(max_rate, 199.0);
}

TEST(SteeringActuator, TransportDelayHoldsTheWheelStill) {
  const auto s = quiet_sim_params().steering;
  SteeringActuator act(vehicle_params(), s, kDt);
  const int delay_steps = static_cast<int>(std::lround(s.delay_s / kDt));
  for (int i = 0; i < delay_steps; ++i) {
    act.step(angle_target(10.0));
    ASSERT_EQ(act.angle_deg(), 0.0) << "step " << i;
  }
  act.step(angle_target(10.0));
  EXPECT_GT(act.angle_deg(), 0.0);
}

TEST(SteeringActuator, FirstOrderLagBehindTheSetpoint) {
  params::SimParams::Steering s = quiet_sim_params().steering;
  s.delay_s = 0.0;
  SteeringActuator act(vehicle_params(), s, kDt);
  // 1 deg at 500 deg/s: the setpoint arrives within 2 ms, then the wheel lags by tau.
  const int steps = static_cast<int>(std::lround(s.lag_s / kDt));
  for (int i = 0; i < steps; ++i) act.step(angle_target(1.0));
  EXPECT_NEAR(act.angle_deg(), 1.0 - std::exp(-1.0), 0.03);
}

TEST(SteeringActuator, StopsAt550Degrees) {
  SteeringActuator act(vehicle_params(), quiet_sim_params().steering, kDt);
  SteeringInput manual;
  manual.driver_torque_nm = 10.0;
  for (int i = 0; i < 10000; ++i) act.step(manual);
  EXPECT_EQ(act.angle_deg(), 550.0);
  double lowest = 0.0;
  for (int i = 0; i < 5000; ++i) {
    act.step(angle_target(-900.0));  // clamped to the stop, approached through the lag
    lowest = std::min(lowest, act.angle_deg());
  }
  EXPECT_NEAR(act.angle_deg(), -550.0, 1e-6);
  EXPECT_GE(lowest, -550.0);
}

TEST(SteeringActuator, EngagementStartsFromTheCurrentAngle) {
  SteeringActuator act(vehicle_params(), quiet_sim_params().steering, kDt);
  act.reset(120.0);
  for (int i = 0; i < 500; ++i) {
    act.step(angle_target(120.0));
    ASSERT_DOUBLE_EQ(act.angle_deg(), 120.0);
  }
}

TEST(SteeringActuator, TorqueModeTurnsTheWheelAtTheManualRate) {
  params::SimParams::Steering s = quiet_sim_params().steering;
  s.delay_s = 0.0;
  SteeringActuator act(vehicle_params(), s, kDt);
  SteeringInput in;
  in.mode = SteerMode::kTorque;
  in.torque_cmd_nm = 2.0;
  for (int i = 0; i < 1000; ++i) act.step(in);
  EXPECT_NEAR(act.angle_deg(), s.manual_rate_degps_per_nm * 2.0 * 1.0, 1e-9);
}

}  // namespace
}  // namespace ulc::sim
