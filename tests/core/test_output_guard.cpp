// The output guard (output_guard.hpp): its rules one by one, and through step() the bug that
// made it (issue 10, defect 1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/core/fixtures.hpp"
#include "ulc/core/output_guard.hpp"

namespace ulc::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

GuardBounds bounds() { return {12000.0, 1600.0, 500.0, 500.0}; }

TEST(OutputGuardRules, BrakeTorqueStaysWithinZeroAndTheMaximum) {
  EXPECT_EQ(guard_brake_nm(12282.0, bounds()).value, 12000.0);
  EXPECT_TRUE(guard_brake_nm(12282.0, bounds()).acted);
  EXPECT_EQ(guard_brake_nm(-5.0, bounds()).value, 0.0);
  EXPECT_EQ(guard_brake_nm(800.0, bounds()).value, 800.0);
  EXPECT_FALSE(guard_brake_nm(800.0, bounds()).acted);
  EXPECT_FALSE(guard_brake_nm(12000.0, bounds()).acted);
}

TEST(OutputGuardRules, ANonFiniteBrakeTorqueBecomesTheHoldTorque) {
  EXPECT_EQ(guard_brake_nm(kNaN, bounds()).value, 1600.0);
  EXPECT_EQ(guard_brake_nm(kInf, bounds()).value, 1600.0);
  EXPECT_TRUE(guard_brake_nm(kNaN, bounds()).acted);
}

TEST(OutputGuardRules, ThrottleStaysAFractionAndNaNBecomesZero) {
  EXPECT_EQ(guard_throttle(1.2).value, 1.0);
  EXPECT_EQ(guard_throttle(-0.1).value, 0.0);
  EXPECT_EQ(guard_throttle(kNaN).value, 0.0);
  EXPECT_TRUE(guard_throttle(kNaN).acted);
  EXPECT_FALSE(guard_throttle(0.4).acted);
}

TEST(OutputGuardRules, SvelStaysWithinThePhysicalRate) {
  EXPECT_EQ(guard_svel(504.0, bounds()).value, 500.0);
  EXPECT_EQ(guard_svel(kNaN, bounds()).value, 500.0);
  EXPECT_FALSE(guard_svel(208.3, bounds()).acted);
}

TEST(OutputGuardRules, ScmdStaysInsideTheStopAndNaNBecomesZero) {
  EXPECT_EQ(guard_scmd(505.0, bounds()).value, 500.0);
  EXPECT_EQ(guard_scmd(-505.0, bounds()).value, -500.0);
  EXPECT_TRUE(guard_scmd(505.0, bounds()).acted);
  EXPECT_EQ(guard_scmd(kNaN, bounds()).value, 0.0);
  EXPECT_TRUE(guard_scmd(kNaN, bounds()).acted);
  EXPECT_FALSE(guard_scmd(-499.0, bounds()).acted);
}

TEST(OutputGuardRules, BrakeAndThrottleDoNotBothPushOutsideALaunch) {
  dbw::SteeringCmd st;
  dbw::BrakeCmd b;
  b.en = true;
  b.pcmd = 300.0;
  dbw::ThrottleCmd t;
  t.en = true;
  t.pcmd = 0.2;
  GuardResult r = guard_frames(st, false, b, true, t, true, false, bounds());
  EXPECT_TRUE(r.pedal_overlap);
  EXPECT_EQ(t.pcmd, 0.0);
  EXPECT_EQ(b.pcmd, 300.0);

  // Launching: the hold hands over to the drive, at most the hold torque.
  b.pcmd = 1500.0;
  t.pcmd = 0.3;
  r = guard_frames(st, false, b, true, t, true, true, bounds());
  EXPECT_FALSE(r.any());
  EXPECT_EQ(t.pcmd, 0.3);
  b.pcmd = 5000.0;
  r = guard_frames(st, false, b, true, t, true, true, bounds());
  EXPECT_TRUE(r.pedal_overlap);
  EXPECT_EQ(b.pcmd, 1600.0);
}

TEST(OutputGuardRules, DisabledFramesAreLeftAsTheyAre) {
  dbw::SteeringCmd st;
  st.scmd = 900.0;  // EN = 0: the module ignores SCMD
  st.svel_degps = 100.0;
  dbw::BrakeCmd b;
  b.pcmd = 20000.0;
  dbw::ThrottleCmd t;
  t.pcmd = 3.0;
  const GuardResult r = guard_frames(st, true, b, true, t, true, false, bounds());
  EXPECT_FALSE(r.any());
  EXPECT_EQ(st.scmd, 900.0);
  EXPECT_EQ(b.pcmd, 20000.0);
}

// Issue 10, defect 1: with the driver holding the brake above the maximum (the wire carries up
// to 12282 N-m) when the pedals engage at standstill, the hold started from the driver's torque
// and sent 12202, 12122, 12042 N-m as it ramped down.
TEST(OutputGuardInStep, DriverBrakeAboveTheMaximumAtEngagementNeverReachesTheWire) {
  const params::VehicleParams vehicle = test::pacifica();
  for (const double lin_vel_mps : {0.0, 2.0}) {  // holding, and launching
    Controller ulc(vehicle, test::shipped());
    test::Stepper s(ulc);
    Inputs in = test::healthy(0.0, lin_vel_mps);
    in.brake_info.msg.brktrqa_nm = 12282.0;
    in.brake_info.msg.statnry = true;
    bool guarded = false;
    for (int i = 0; i < 200; ++i) {
      const Outputs o = s.step(in);
      ASSERT_TRUE(o.send_brake);
      ASSERT_LE(o.brake.pcmd, vehicle.max_brake_torque_nm) << "step " << i << " LIN_VEL " << lin_vel_mps;
      guarded = guarded || o.diag.limits[Limit::kOutputGuard];
      if (i == 0) {
        EXPECT_GT(o.brake.pcmd, 0.0);
      }
    }
    if (lin_vel_mps == 0.0) {
      EXPECT_TRUE(guarded) << "the hold path relies on the guard";
    }
  }
}

TEST(OutputGuardInStep, ActsAreCountedAsALimit) {
  Controller ulc(test::pacifica(), test::shipped());
  test::Stepper s(ulc);
  Inputs in = test::healthy(0.0, 0.0);
  in.brake_info.msg.brktrqa_nm = 12282.0;
  in.brake_info.msg.statnry = true;
  const Outputs o = s.step(in);
  EXPECT_TRUE(o.diag.guard.brake);
  EXPECT_TRUE(o.diag.limits[Limit::kOutputGuard]);
  EXPECT_EQ(o.diag.counters.limits[static_cast<std::size_t>(Limit::kOutputGuard)], 1u);
  EXPECT_EQ(o.brake.pcmd, 12000.0);
}

}  // namespace
}  // namespace ulc::core
