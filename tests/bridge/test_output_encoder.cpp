#include <gtest/gtest.h>

#include <limits>

#include "ulc/bridge/output_encoder.hpp"

namespace ulc::bridge {
namespace {

core::Outputs all_axes() {
  core::Outputs out;
  out.steering.en = true;
  out.steering.scmd = -120.5;
  out.steering.svel_degps = 100.0;
  out.steering.count = 7;
  out.send_steering = true;
  out.brake.en = true;
  out.brake.cmd_type = dbw::BrakeCmdType::kTorque;
  out.brake.pcmd = 1600.0;
  out.brake.count = 9;
  out.send_brake = true;
  out.throttle.en = true;
  out.throttle.cmd_type = dbw::ThrottleCmdType::kPercent;
  out.throttle.pcmd = 0.0;
  out.throttle.count = 255;
  out.send_throttle = true;
  out.gear.gcmd = dbw::Gear::kDrive;
  out.send_gear = true;
  out.report.speed_ref_mps = 3.0;
  out.report.steer = true;
  return out;
}

TEST(OutputEncoder, FlaggedCommandsThenTheReportInIdOrder) {
  OutputEncoder e;
  const CycleFrames f = e.encode(all_axes());
  ASSERT_EQ(f.count, 5U);
  EXPECT_EQ(f.frames[0].id, 0x064U);
  EXPECT_EQ(f.frames[1].id, 0x060U);
  EXPECT_EQ(f.frames[2].id, 0x062U);
  EXPECT_EQ(f.frames[3].id, 0x066U);
  EXPECT_EQ(f.frames[4].id, 0x078U);

  dbw::SteeringCmd s;
  ASSERT_TRUE(dbw::decode(f.frames[0], s).ok());
  EXPECT_TRUE(s.en);
  EXPECT_DOUBLE_EQ(s.scmd, -120.5);
  EXPECT_EQ(s.count, 7);
  dbw::UlcReport r;
  ASSERT_TRUE(dbw::decode(f.frames[4], r).ok());
  EXPECT_DOUBLE_EQ(r.speed_ref_mps, 3.0);
  EXPECT_TRUE(r.steer);
  EXPECT_EQ(e.counters().frames, 5U);
}

TEST(OutputEncoder, TheReportGoesOutEveryCycleEvenWithNoCommand) {
  OutputEncoder e;
  const CycleFrames f = e.encode(core::Outputs{});
  ASSERT_EQ(f.count, 1U);
  EXPECT_EQ(f.frames[0].id, 0x078U);
}

TEST(OutputEncoder, ARefusedCommandIsReplacedByTheSameCommandDisabled) {
  OutputEncoder e;
  core::Outputs out = all_axes();
  out.steering.scmd = std::numeric_limits<double>::quiet_NaN();
  const CycleFrames f = e.encode(out);
  ASSERT_EQ(f.count, 5U);
  dbw::SteeringCmd s;
  ASSERT_TRUE(dbw::decode(f.frames[0], s).ok());
  EXPECT_FALSE(s.en);
  EXPECT_EQ(s.scmd, 0.0);
  EXPECT_EQ(s.count, 7);  // the watchdog still sees a fresh count
  EXPECT_EQ(e.counters().refused, 1U);
  EXPECT_STREQ(e.counters().last_refused.field, "SCMD");
}

TEST(OutputEncoder, SaturatedFieldsAreCountedAndNamed) {
  OutputEncoder e;
  core::Outputs out;
  out.steering.scmd = 600.0;  // beyond the +-550 deg the wire carries
  out.send_steering = true;
  e.encode(out);
  EXPECT_EQ(e.counters().saturated, 1U);
  EXPECT_STREQ(e.counters().last_saturated.field, "SCMD");
}

TEST(OutputEncoder, ReleaseDisablesEveryAxisEverSentWithTheNextCount) {
  OutputEncoder e;
  core::Outputs out = all_axes();
  out.send_throttle = false;  // throttle never sent: nothing to release
  e.encode(out);
  const CycleFrames f = e.release();
  ASSERT_EQ(f.count, 2U);
  dbw::SteeringCmd s;
  ASSERT_TRUE(dbw::decode(f.frames[0], s).ok());
  EXPECT_FALSE(s.en);
  EXPECT_FALSE(s.clear);
  EXPECT_EQ(s.count, 8);
  dbw::BrakeCmd b;
  ASSERT_TRUE(dbw::decode(f.frames[1], b).ok());
  EXPECT_FALSE(b.en);
  EXPECT_EQ(b.pcmd, 0.0);
  EXPECT_EQ(b.count, 10);

  const CycleFrames again = e.release();  // each release frame is a new watchdog step
  ASSERT_TRUE(dbw::decode(again.frames[0], s).ok());
  EXPECT_EQ(s.count, 9);
}

TEST(OutputEncoder, ReleaseCountWrapsAt256) {
  OutputEncoder e;
  e.encode(all_axes());  // throttle COUNT 255
  const CycleFrames f = e.release();
  ASSERT_EQ(f.count, 3U);
  dbw::ThrottleCmd t;
  ASSERT_TRUE(dbw::decode(f.frames[2], t).ok());
  EXPECT_FALSE(t.en);
  EXPECT_EQ(t.count, 0);
}

TEST(OutputEncoder, NothingEverSentNothingToRelease) {
  OutputEncoder e;
  e.encode(core::Outputs{});
  EXPECT_EQ(e.release().count, 0U);
}

}  // namespace
}  // namespace ulc::bridge
