#include <gtest/gtest.h>

#include <vector>

#include "ulc/dbw/codec.hpp"
#include "ulc/scenario/load.hpp"
#include "ulc/scenario/player.hpp"

namespace ulc::scenario {
namespace {

constexpr std::int64_t ms(std::int64_t v) { return v * 1'000'000; }

Scenario from_text(const std::string& yaml) { return load_scenario(YAML::Load(yaml), "t.yaml"); }

std::vector<PlayedFrame> frames_until(Player& p, std::int64_t now_ns) {
  std::vector<PlayedFrame> out;
  PlayedFrame f;
  while (p.next_frame(now_ns, f)) out.push_back(f);
  return out;
}

std::vector<PlayedFrame> frames_of(const std::vector<PlayedFrame>& all, PlayedFrame::Kind kind) {
  std::vector<PlayedFrame> out;
  for (const PlayedFrame& f : all) {
    if (f.kind == kind) out.push_back(f);
  }
  return out;
}

TEST(Player, SendsCommandsEvery20msFromTheFirstEntryUntilTheEnd) {
  const Scenario sc = from_text("scenario: {duration_s: 1, commands: [{t_s: 0.5, lin_vel_mps: 2}]}");
  Player p(sc);
  const auto all = frames_until(p, ms(2000));
  ASSERT_EQ(all.size(), 25u);  // 0.50, 0.52, ..., 0.98
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].kind, PlayedFrame::Kind::kUlcCmd);
    EXPECT_EQ(all[k].t_ns, ms(500) + static_cast<std::int64_t>(k) * ms(20));
    EXPECT_DOUBLE_EQ(all[k].ulc_cmd.lin_vel_mps, 2.0);
  }
  EXPECT_TRUE(p.finished());
}

TEST(Player, SendsConfigsEvery200msAndBeforeTheCommandDueAtTheSameTime) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  commands: [{t_s: 0}]
  configs: [{t_s: 0, lat_accel_mps2: 2.5}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(1000));
  const auto cfgs = frames_of(all, PlayedFrame::Kind::kUlcCfg);
  ASSERT_EQ(cfgs.size(), 5u);
  for (std::size_t k = 0; k < cfgs.size(); ++k) {
    EXPECT_EQ(cfgs[k].t_ns, static_cast<std::int64_t>(k) * ms(200));
    EXPECT_DOUBLE_EQ(cfgs[k].ulc_cfg.lat_accel_mps2, 2.5);
  }
  EXPECT_EQ(frames_of(all, PlayedFrame::Kind::kUlcCmd).size(), 50u);
  EXPECT_EQ(all[0].kind, PlayedFrame::Kind::kUlcCfg);
  EXPECT_EQ(all[1].kind, PlayedFrame::Kind::kUlcCmd);
  EXPECT_EQ(all[1].t_ns, 0);
}

TEST(Player, HandsOutOnlyWhatIsDueAndStampsItWithItsDueTime) {
  const Scenario sc = from_text("scenario: {duration_s: 1, commands: [{t_s: 0}]}");
  Player p(sc);
  EXPECT_EQ(frames_until(p, ms(0)).size(), 1u);
  EXPECT_EQ(frames_until(p, ms(19)).size(), 0u);
  const auto late = frames_until(p, ms(65));  // a slow poll gets 20, 40, 60 in order
  ASSERT_EQ(late.size(), 3u);
  EXPECT_EQ(late[0].t_ns, ms(20));
  EXPECT_EQ(late[2].t_ns, ms(60));
}

TEST(Player, EachFrameCarriesTheCommandAtItsOwnTime) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 2
  commands:
    - {t_s: 0, lin_vel_mps: 0, steer: true}
    - {t_s: 1, lin_vel_mps: {ramp: {to: 10, duration_s: 1}}, yaw_rate_radps: 0.2}
)");
  Player p(sc);
  const auto all = frames_until(p, ms(2000));
  ASSERT_EQ(all.size(), 100u);
  EXPECT_DOUBLE_EQ(all[50].ulc_cmd.lin_vel_mps, 0.0);   // t = 1.00 s, ramp start
  EXPECT_DOUBLE_EQ(all[75].ulc_cmd.lin_vel_mps, 5.0);   // t = 1.50 s
  EXPECT_DOUBLE_EQ(all[75].ulc_cmd.yaw_cmd, 0.2);
  EXPECT_TRUE(all[75].ulc_cmd.steer);
  EXPECT_DOUBLE_EQ(all[49].ulc_cmd.yaw_cmd, 0.0);
}

TEST(Player, CommandLossSilencesTheStackAndSendingResumesOnTheGrid) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 2
  commands: [{t_s: 0}]
  configs: [{t_s: 0}]
  events: [{t_s: 0.51, type: command_loss, duration_s: 0.5}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(2000));
  const auto cmds = frames_of(all, PlayedFrame::Kind::kUlcCmd);
  const auto cfgs = frames_of(all, PlayedFrame::Kind::kUlcCfg);
  // Commands at 0..500 ms (26), none in [510, 1010), again at 1020..1980 ms (49).
  ASSERT_EQ(cmds.size(), 26u + 49u);
  EXPECT_EQ(cmds[25].t_ns, ms(500));
  EXPECT_EQ(cmds[26].t_ns, ms(1020));
  // Configs at 0, 200, 400, then 1200, 1400, ... (600, 800, 1000 fall in the loss).
  ASSERT_EQ(cfgs.size(), 3u + 4u);
  EXPECT_EQ(cfgs[3].t_ns, ms(1200));
}

TEST(Player, ForeignSteeringIsSentEnabledWithACountingWatchdogWhileItLasts) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 3
  events: [{t_s: 1, type: foreign_steering, angle_deg: -30, duration_s: 0.1}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(3000));
  ASSERT_EQ(all.size(), 6u);  // enabled at 1.00 .. 1.08, the release at 1.10
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].kind, PlayedFrame::Kind::kSteering);
    EXPECT_EQ(all[k].t_ns, ms(1000) + static_cast<std::int64_t>(k) * ms(20));
    EXPECT_EQ(all[k].steering.cmd_type, dbw::SteerCmdType::kAngle);
    EXPECT_EQ(all[k].steering.count, k);
  }
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_TRUE(all[k].steering.en);
    EXPECT_DOUBLE_EQ(all[k].steering.scmd, -30.0);
  }
  EXPECT_FALSE(all[5].steering.en);  // the sender lets go with one disabling frame
  EXPECT_DOUBLE_EQ(all[5].steering.scmd, 0.0);
}

TEST(Player, ForeignSenderStillActiveAtTheEndSendsNoReleaseAfterIt) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1.05
  events: [{t_s: 1, type: foreign_steering, angle_deg: 5, duration_s: 1}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(5000));
  ASSERT_EQ(all.size(), 3u);  // 1.00, 1.02, 1.04; nothing at or after 1.05
  EXPECT_TRUE(all[2].steering.en);
}

TEST(Player, ForeignPedalsUseTorqueBrakeAndPercentThrottle) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events:
    - {t_s: 0, type: foreign_brake, torque_nm: 800, duration_s: 0.02}
    - {t_s: 0, type: foreign_throttle, pedal: 0.2, duration_s: 0.02}
)");
  Player p(sc);
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 4u);  // each: one enabled frame at 0, its release at 20 ms
  EXPECT_FALSE(all[2].brake.en);
  EXPECT_FALSE(all[3].throttle.en);
  EXPECT_EQ(all[0].kind, PlayedFrame::Kind::kBrake);
  EXPECT_EQ(all[0].brake.cmd_type, dbw::BrakeCmdType::kTorque);
  EXPECT_DOUBLE_EQ(all[0].brake.pcmd, 800.0);
  EXPECT_TRUE(all[0].brake.en);
  EXPECT_EQ(all[1].kind, PlayedFrame::Kind::kThrottle);
  EXPECT_EQ(all[1].throttle.cmd_type, dbw::ThrottleCmdType::kPercent);
  EXPECT_DOUBLE_EQ(all[1].throttle.pcmd, 0.2);
}

TEST(Player, EventsStartAndEndInTimeOrderWithEndsFirstAtEqualTimes) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  events:
    - {t_s: 1, type: driver_brake, pedal: 0.3, duration_s: 1}
    - {t_s: 2, type: driver_brake, pedal: 0.6, duration_s: 1}
    - {t_s: 0.5, type: grade, percent: 10}
)");
  Player p(sc);
  EventEdge e;
  std::vector<EventEdge> got;
  while (p.next_event(ms(10000), e)) got.push_back(e);
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[0].event->type, Event::Type::kGrade);
  EXPECT_TRUE(got[0].start);
  EXPECT_EQ(got[1].t_ns, ms(1000));
  EXPECT_TRUE(got[1].start);
  EXPECT_EQ(got[2].t_ns, ms(2000));
  EXPECT_FALSE(got[2].start);  // the 0.3 press ends...
  EXPECT_DOUBLE_EQ(got[2].event->value, 0.3);
  EXPECT_TRUE(got[3].start);   // ...before the 0.6 press starts
  EXPECT_DOUBLE_EQ(got[3].event->value, 0.6);
  EXPECT_EQ(got[4].t_ns, ms(3000));
  EXPECT_FALSE(got[4].start);
}

TEST(Player, EventsAreNotHandedOutEarly) {
  const Scenario sc = from_text("scenario: {duration_s: 10, events: [{t_s: 1, type: ok_button}]}");
  Player p(sc);
  EventEdge e;
  EXPECT_FALSE(p.next_event(ms(999), e));
  EXPECT_FALSE(p.finished());
  EXPECT_TRUE(p.next_event(ms(1000), e));
  EXPECT_EQ(e.t_ns, ms(1000));
  EXPECT_FALSE(p.next_event(ms(10000), e));
  EXPECT_TRUE(p.finished());
}

TEST(Player, ResetReplaysTheSameSequence) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  commands: [{t_s: 0, lin_vel_mps: {sine: {mean: 1, amplitude: 1, period_s: 0.3}}}]
  configs: [{t_s: 0.1}]
  events: [{t_s: 0.2, type: foreign_steering, angle_deg: 5, duration_s: 0.3}]
)");
  Player p(sc);
  const auto first = frames_until(p, ms(1000));
  p.reset();
  std::vector<PlayedFrame> second;
  PlayedFrame f;
  for (std::int64_t t = 0; t <= ms(1000); t += ms(7)) {  // a different polling pattern
    while (p.next_frame(t, f)) second.push_back(f);
  }
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].t_ns, second[k].t_ns);
    EXPECT_EQ(first[k].kind, second[k].kind);
    EXPECT_DOUBLE_EQ(first[k].ulc_cmd.lin_vel_mps, second[k].ulc_cmd.lin_vel_mps);
    EXPECT_EQ(first[k].steering.count, second[k].steering.count);
  }
}

}  // namespace
}  // namespace ulc::scenario

namespace ulc::scenario {
namespace {

// Expected bytes from the spec's own examples (spec 4.2.1 / 4.2.2 with NOTES).
TEST(PlayerEncoding, CommandFrameCarriesLinVelYawAndBitsAsTheSpecLaysThemOut) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  commands:
    - {t_s: 0, lin_vel_mps: 45, yaw_rate_radps: 8.19175, steer: true, pedals: true}
    - {t_s: 0.5, lin_vel_mps: -7, curvature_1pm: -0.1998848, shift: true, park: true, clear: true}
)");
  Player p(sc);
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 50u);
  const CanFrame& a = all[0].frame;
  EXPECT_EQ(a.id, 0x076u);
  EXPECT_EQ(a.len, 8u);
  EXPECT_EQ(a.data[0], 0x50);  // LIN_VEL 0x4650 = 45 m/s
  EXPECT_EQ(a.data[1], 0x46);
  EXPECT_EQ(a.data[2], 0xFF);  // YAW_CMD 0x7FFF = 8.19175 rad/s
  EXPECT_EQ(a.data[3], 0x7F);
  EXPECT_EQ(a.data[4], 0x18);  // STEER bit 35, PEDALS bit 36; CURV 0
  const CanFrame& b = all[25].frame;
  EXPECT_EQ(b.data[0], 0x10);  // LIN_VEL 0xF510 = -7 m/s
  EXPECT_EQ(b.data[1], 0xF5);
  EXPECT_EQ(b.data[2], 0x00);  // YAW_CMD 0x8000, full right in curvature mode
  EXPECT_EQ(b.data[3], 0x80);
  EXPECT_EQ(b.data[4], 0x3F);  // CURV, PARK, SHIFT, STEER, PEDALS, CLEAR: bits 32..37
  EXPECT_EQ(all[25].timed().t_ns, ms(500));
  EXPECT_EQ(p.encode_errors(), 0u);
}

TEST(PlayerEncoding, ConfigFrameCarriesTheSaturationExamplesOfTheSpec) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 0.1
  configs: [{t_s: 0, lin_accel_mps2: 3.0, lin_decel_mps2: 6.0, lat_accel_mps2: 1.0, ang_accel_radps2: 0.5}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(100));
  ASSERT_EQ(all.size(), 1u);
  const CanFrame& f = all[0].frame;
  EXPECT_EQ(f.id, 0x077u);
  EXPECT_EQ(f.data[0], 0x78);  // LIN_ACCEL 3.0 m/s^2
  EXPECT_EQ(f.data[1], 0xF0);  // LIN_DECEL 6.0 m/s^2
  EXPECT_EQ(f.data[2], 0x14);  // LAT_ACCEL 1.0 m/s^2
  EXPECT_EQ(f.data[3], 0x19);  // ANG_ACCEL 0.5 rad/s^2
}

TEST(PlayerEncoding, ForeignSteeringFrameIsAnEnabledAngleCommandWithItsCount) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events: [{t_s: 0, type: foreign_steering, angle_deg: -550, duration_s: 0.04}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 3u);
  const CanFrame& f = all[1].frame;
  EXPECT_EQ(f.id, 0x064u);
  EXPECT_EQ(f.data[0], 0x84);  // SCMD 0xEA84 = 550 deg right
  EXPECT_EQ(f.data[1], 0xEA);
  EXPECT_EQ(f.data[2], 0x01);  // EN, angle mode
  EXPECT_EQ(f.data[3], 0xFA);  // SVEL 500 deg/s
  EXPECT_EQ(f.data[7], 0x01);  // COUNT of the second frame
}

// Foreign senders' watchdog COUNT: one sequence per id on the bus (spec 7.1).

CanFrame steering_frame_with_count(std::uint8_t count) {
  dbw::SteeringCmd m;
  m.en = true;
  m.count = count;
  CanFrame f;
  EXPECT_TRUE(dbw::encode(m, f).ok());
  return f;
}

TEST(PlayerCounter, AContinuingSenderCarriesOnFromTheLastCountOnTheId) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events: [{t_s: 0.1, type: foreign_steering, angle_deg: 5, duration_s: 0.04}]
)");
  EXPECT_EQ(sc.events[0].counter, Event::Counter::kContinue);  // the default
  Player p(sc);
  p.observe(steering_frame_with_count(254));  // the ULC's last frame before the takeover
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 3u);  // 0.10, 0.12 enabled, 0.14 the release
  EXPECT_EQ(all[0].steering.count, 255);
  EXPECT_EQ(all[1].steering.count, 0);  // mod 256
  EXPECT_EQ(all[2].steering.count, 1);
}

TEST(PlayerCounter, AContinuingSenderWithNothingSeenStartsAtZero) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events: [{t_s: 0, type: foreign_steering, angle_deg: 5, duration_s: 0.02}]
)");
  Player p(sc);
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].steering.count, 0);
  EXPECT_EQ(all[1].steering.count, 1);
}

TEST(PlayerCounter, ANaiveSenderCountsOnItsOwnWhateverIsOnTheBus) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events: [{t_s: 0.1, type: foreign_steering, angle_deg: 5, duration_s: 0.04, counter: own}]
)");
  EXPECT_EQ(sc.events[0].counter, Event::Counter::kOwn);
  Player p(sc);
  p.observe(steering_frame_with_count(254));
  const auto all = frames_until(p, ms(1000));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].steering.count, 0);
  EXPECT_EQ(all[1].steering.count, 1);
  EXPECT_EQ(all[2].steering.count, 2);
}

TEST(PlayerCounter, ObserveKeepsEachIdApartAndIgnoresOtherFrames) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 1
  events:
    - {t_s: 0.1, type: foreign_brake, torque_nm: 100, duration_s: 0.02}
    - {t_s: 0.1, type: foreign_throttle, pedal: 0.1, duration_s: 0.02}
)");
  Player p(sc);
  dbw::BrakeCmd b;
  b.count = 40;
  CanFrame fb;
  ASSERT_TRUE(dbw::encode(b, fb).ok());
  p.observe(fb);
  p.observe(steering_frame_with_count(9));  // another id: not the throttle's sequence
  CanFrame junk;
  junk.id = dbw::id::kThrottleCmd;
  junk.len = 3;  // too short for 0x062: rejected, never half-used
  p.observe(junk);
  const auto all = frames_until(p, ms(1000));
  const auto brakes = frames_of(all, PlayedFrame::Kind::kBrake);
  const auto throttles = frames_of(all, PlayedFrame::Kind::kThrottle);
  ASSERT_EQ(brakes.size(), 2u);
  ASSERT_EQ(throttles.size(), 2u);
  EXPECT_EQ(brakes[0].brake.count, 41);
  EXPECT_EQ(throttles[0].throttle.count, 0);
}

}  // namespace
}  // namespace ulc::scenario
