#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>
#include <utility>

#include "ulc/bridge/input_assembler.hpp"

namespace ulc::bridge {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

TimedFrame raw(std::int64_t t_ns, std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  TimedFrame f;
  f.t_ns = t_ns;
  f.frame.id = id;
  f.frame.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (std::uint8_t b : bytes) f.frame.data[i++] = b;
  return f;
}

template <class Msg>
TimedFrame encoded(std::int64_t t_ns, const Msg& msg) {
  TimedFrame f;
  f.t_ns = t_ns;
  EXPECT_TRUE(dbw::encode(msg, f.frame).ok());
  return f;
}

// Spec 4.2.1: LIN_VEL 0x4650 = 45 m/s (saturated maximum), YAW_CMD 0x7FFF = 8.19175 rad/s
// (full left), STEER (bit 35) and PEDALS (bit 36) set.
TEST(InputAssembler, UlcCommandFromTheSpecsExampleValues) {
  InputAssembler a;
  EXPECT_EQ(a.accept(raw(2 * kS, 0x076, {0x50, 0x46, 0xFF, 0x7F, 0x18, 0, 0, 0})),
            FrameUse::kUsed);
  const core::Inputs in = a.inputs(2 * kS + 12'000'000);
  EXPECT_DOUBLE_EQ(in.command.msg.lin_vel_mps, 45.0);
  EXPECT_DOUBLE_EQ(in.command.msg.yaw_cmd, 8.19175);
  EXPECT_FALSE(in.command.msg.curv);
  EXPECT_TRUE(in.command.msg.steer);
  EXPECT_TRUE(in.command.msg.pedals);
  EXPECT_FALSE(in.command.msg.shift);
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_NEAR(in.command.age_s, 0.012, 1e-12);
}

TEST(InputAssembler, MessagesNeverReceivedHaveInfiniteAgeAndCountZero) {
  InputAssembler a;
  const core::Inputs in = a.inputs(5 * kS);
  EXPECT_TRUE(std::isinf(in.command.age_s));
  EXPECT_TRUE(std::isinf(in.steering.age_s));
  EXPECT_TRUE(std::isinf(in.foreign.steering.age_s));
  EXPECT_EQ(in.wheel_speed.count, 0U);
}

TEST(InputAssembler, AFrameStampedAfterTheStepHasAgeZero) {
  InputAssembler a;
  dbw::WheelSpeedReport ws;
  ws.fl_radps = 10.0;
  a.accept(encoded(kS + 5, ws));
  EXPECT_EQ(a.inputs(kS).wheel_speed.age_s, 0.0);
}

TEST(InputAssembler, TheLatestFrameWinsAndEachOneIsCounted) {
  InputAssembler a;
  dbw::SteeringReport r;
  r.angle_deg = 10.0;
  a.accept(encoded(1 * kS, r));
  r.angle_deg = -12.5;
  a.accept(encoded(1 * kS + 20'000'000, r));
  const core::Inputs in = a.inputs(1 * kS + 30'000'000);
  EXPECT_DOUBLE_EQ(in.steering.msg.angle_deg, -12.5);
  EXPECT_EQ(in.steering.count, 2U);
  EXPECT_NEAR(in.steering.age_s, 0.010, 1e-12);
  EXPECT_EQ(a.stats(Slot::kSteeringReport).used, 2U);
}

TEST(InputAssembler, AMalformedFrameIsCountedAndNeverHalfUsed) {
  InputAssembler a;
  dbw::SteeringReport r;
  r.angle_deg = 33.3;
  r.speed_kph = 50.0;
  a.accept(encoded(kS, r));
  // The same id, four bytes only: ANGLE and CMD would fit, SPEED would not.
  EXPECT_EQ(a.accept(raw(kS + 20'000'000, 0x065, {0x10, 0x00, 0x00, 0x00})),
            FrameUse::kRejected);
  const core::Inputs in = a.inputs(kS + 40'000'000);
  EXPECT_DOUBLE_EQ(in.steering.msg.angle_deg, 33.3);
  EXPECT_DOUBLE_EQ(in.steering.msg.speed_kph, 50.0);
  EXPECT_EQ(in.steering.count, 1U);
  EXPECT_NEAR(in.steering.age_s, 0.040, 1e-12);  // the age of the last good frame
  const SlotStats& st = a.stats(Slot::kSteeringReport);
  EXPECT_EQ(st.rejected, 1U);
  EXPECT_EQ(st.last_error, dbw::DecodeError::kShortLength);
  EXPECT_EQ(a.counters().rejected, 1U);
}

TEST(InputAssembler, AUlcCommandWithReservedBitsSetIsRejected) {
  InputAssembler a;
  // A newer ULC interface's watchdog counter in byte 7: not a command this ULC can read.
  EXPECT_EQ(a.accept(raw(kS, 0x076, {0x50, 0x46, 0, 0, 0x18, 0, 0, 0x01})), FrameUse::kRejected);
  EXPECT_EQ(a.inputs(kS).command.count, 0U);
  EXPECT_EQ(a.stats(Slot::kUlcCmd).last_error, dbw::DecodeError::kReservedBitsSet);
}

TEST(InputAssembler, ReportsWithReservedBitsAreUsedAndFlagged) {
  InputAssembler a;
  // 0x075 bits 24-30 carry gear_num/ign_stat on newer firmware: accepted by policy.
  EXPECT_EQ(a.accept(raw(kS, 0x075, {0, 0, 0, 0x7F, 0, 0, 0, 0})), FrameUse::kUsed);
  EXPECT_EQ(a.stats(Slot::kThrottleInfo).reserved_bits, 1U);
}

TEST(InputAssembler, CommandsFromOtherSendersGoToForeign) {
  InputAssembler a;
  dbw::SteeringCmd s;
  s.en = true;
  s.scmd = 90.0;
  dbw::BrakeCmd b;
  b.en = true;
  b.cmd_type = dbw::BrakeCmdType::kTorque;
  b.pcmd = 800.0;
  dbw::ThrottleCmd t;
  t.en = true;
  t.cmd_type = dbw::ThrottleCmdType::kPercent;
  t.pcmd = 0.25;
  a.accept(encoded(kS, s));
  a.accept(encoded(kS, b));
  a.accept(encoded(kS, t));
  const core::Inputs in = a.inputs(kS);
  EXPECT_TRUE(in.foreign.steering.msg.en);
  EXPECT_DOUBLE_EQ(in.foreign.steering.msg.scmd, 90.0);
  EXPECT_DOUBLE_EQ(in.foreign.brake.msg.pcmd, 800.0);
  EXPECT_NEAR(in.foreign.throttle.msg.pcmd, 0.25, 1.0 / 65535);
  EXPECT_EQ(in.foreign.throttle.count, 1U);
}

TEST(InputAssembler, AUlcReportOnTheBusIsAForeignUlcs) {
  InputAssembler a;
  EXPECT_TRUE(std::isinf(a.inputs(kS).foreign.ulc_report.age_s));
  dbw::UlcReport r;
  r.steer = true;
  EXPECT_EQ(a.accept(encoded(kS, r)), FrameUse::kUsed);
  const core::Inputs in = a.inputs(kS + kS / 2);
  EXPECT_DOUBLE_EQ(in.foreign.ulc_report.age_s, 0.5);
  EXPECT_EQ(in.foreign.ulc_report.count, 1U);
  EXPECT_TRUE(in.foreign.ulc_report.msg.steer);
  EXPECT_EQ(slot_id(Slot::kForeignUlcReport), 0x078U);
  EXPECT_STREQ(slot_name(Slot::kForeignUlcReport), "foreign UlcReport 0x078");
}

TEST(InputAssembler, OtherIdsAndFormatsAreIgnored) {
  InputAssembler a;
  EXPECT_EQ(a.accept(raw(kS, 0x123, {1, 2})), FrameUse::kIgnored);
  EXPECT_EQ(a.accept(raw(kS, 0x07F, {0, 0, 0, 0, 0, 0, 0, 0})), FrameUse::kIgnored);
  TimedFrame ext = raw(kS, 0x065, {0, 0, 0, 0, 0, 0, 0, 0});
  ext.frame.extended = true;
  EXPECT_EQ(a.accept(ext), FrameUse::kIgnored);
  EXPECT_EQ(a.counters().ignored, 3U);
  EXPECT_EQ(a.inputs(kS).steering.count, 0U);
}

TEST(InputAssembler, ResetForgetsEverything) {
  InputAssembler a;
  a.accept(raw(kS, 0x076, {0, 0, 0, 0, 0, 0, 0, 0}));
  a.reset();
  EXPECT_EQ(a.inputs(kS).command.count, 0U);
  EXPECT_EQ(a.counters().frames, 0U);
}

TEST(InputAssembler, ResetKeepsTheCommandSource) {
  DirectInputAssembler a;
  a.reset();
  EXPECT_EQ(a.accept(raw(kS, 0x076, {0, 0, 0, 0, 0, 0, 0, 0})), FrameUse::kOtherSource);
  a.put_command(dbw::UlcCmd{}, kS);
  EXPECT_EQ(a.inputs(kS).command.count, 1U);
}

// The command source is the assembler's type: a command in engineering units cannot be given to
// the assembler that takes 0x076 from the bus (it would not use it), and one given to the
// direct assembler is always used, so there is no status to forget to check.
template <class A, class = void>
struct TakesDirectCommands : std::false_type {};
template <class A>
struct TakesDirectCommands<A, std::void_t<decltype(std::declval<A&>().put_command(
                                  dbw::UlcCmd{}, std::int64_t{}))>> : std::true_type {};
template <class A, class = void>
struct TakesDirectConfigs : std::false_type {};
template <class A>
struct TakesDirectConfigs<A, std::void_t<decltype(std::declval<A&>().put_config(
                                 dbw::UlcCfg{}, std::int64_t{}))>> : std::true_type {};
static_assert(!TakesDirectCommands<InputAssembler>::value);
static_assert(!TakesDirectConfigs<InputAssembler>::value);
static_assert(!TakesDirectCommands<AssemblerBase>::value);
static_assert(TakesDirectCommands<DirectInputAssembler>::value);
static_assert(TakesDirectConfigs<DirectInputAssembler>::value);
static_assert(std::is_void_v<decltype(std::declval<DirectInputAssembler&>().put_command(
                  dbw::UlcCmd{}, std::int64_t{}))>);
static_assert(!std::is_default_constructible_v<AssemblerBase>);

// A command given directly and the same command decoded from its 0x076 frame (each with the
// source that takes it) reach the controller identically: the same message, count and age.
TEST(InputAssembler, ADirectCommandIsSeenExactlyLikeItsDecodedFrame) {
  dbw::UlcCmd cmd;
  cmd.lin_vel_mps = 12.5;
  cmd.yaw_cmd = -0.25;
  cmd.steer = cmd.pedals = cmd.clear = true;
  dbw::UlcCfg cfg;
  cfg.lin_accel_mps2 = 1.5;
  cfg.lat_accel_mps2 = 4.0;

  InputAssembler bus;
  ASSERT_EQ(bus.accept(encoded(kS, cmd)), FrameUse::kUsed);
  ASSERT_EQ(bus.accept(encoded(kS + 3, cfg)), FrameUse::kUsed);
  DirectInputAssembler direct;
  direct.put_command(cmd, kS);
  direct.put_config(cfg, kS + 3);

  const std::int64_t now = kS + 90'000'000;
  const core::Inputs b = bus.inputs(now);
  const core::Inputs d = direct.inputs(now);
  EXPECT_DOUBLE_EQ(d.command.msg.lin_vel_mps, b.command.msg.lin_vel_mps);
  EXPECT_DOUBLE_EQ(d.command.msg.yaw_cmd, b.command.msg.yaw_cmd);
  EXPECT_EQ(d.command.msg.steer, b.command.msg.steer);
  EXPECT_EQ(d.command.msg.pedals, b.command.msg.pedals);
  EXPECT_EQ(d.command.msg.clear, b.command.msg.clear);
  EXPECT_EQ(d.command.msg.shift, b.command.msg.shift);
  EXPECT_EQ(d.command.count, b.command.count);
  EXPECT_DOUBLE_EQ(d.command.age_s, b.command.age_s);
  EXPECT_DOUBLE_EQ(d.config.msg.lin_accel_mps2, b.config.msg.lin_accel_mps2);
  EXPECT_DOUBLE_EQ(d.config.msg.lat_accel_mps2, b.config.msg.lat_accel_mps2);
  EXPECT_DOUBLE_EQ(d.config.msg.lin_decel_mps2, 0.0);  // 0 = the default, as on the wire
  EXPECT_DOUBLE_EQ(d.config.age_s, b.config.age_s);
  EXPECT_EQ(direct.stats(Slot::kUlcCmd).used, 1U);
}

TEST(InputAssembler, WithTheDirectSourceBusCommandsAreCountedAndIgnored) {
  DirectInputAssembler a;
  dbw::UlcCmd direct;
  direct.lin_vel_mps = 3.0;
  a.put_command(direct, kS);
  dbw::UlcCmd on_bus;
  on_bus.lin_vel_mps = 20.0;
  on_bus.steer = true;
  EXPECT_EQ(a.accept(encoded(kS + 10'000'000, on_bus)), FrameUse::kOtherSource);
  EXPECT_EQ(a.accept(encoded(kS + 10'000'000, dbw::UlcCfg{})), FrameUse::kOtherSource);
  // Not even decoded: a malformed one is ignored the same way, not rejected.
  EXPECT_EQ(a.accept(raw(kS, 0x076, {1, 2})), FrameUse::kOtherSource);
  const core::Inputs in = a.inputs(kS + 20'000'000);
  EXPECT_DOUBLE_EQ(in.command.msg.lin_vel_mps, 3.0);
  EXPECT_FALSE(in.command.msg.steer);
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_NEAR(in.command.age_s, 0.020, 1e-12);
  EXPECT_EQ(in.config.count, 0U);
  EXPECT_EQ(a.stats(Slot::kUlcCmd).other_source, 2U);
  EXPECT_EQ(a.stats(Slot::kUlcCfg).other_source, 1U);
  EXPECT_EQ(a.counters().other_source, 3U);
  EXPECT_EQ(a.counters().rejected, 0U);
  EXPECT_EQ(a.counters().frames, 3U);
}

TEST(InputAssembler, WithTheDirectSourceReportsStillComeFromTheBus) {
  DirectInputAssembler a;
  dbw::SteeringReport r;
  r.angle_deg = 7.5;
  EXPECT_EQ(a.accept(encoded(kS, r)), FrameUse::kUsed);
  dbw::SteeringCmd foreign;
  foreign.en = true;
  EXPECT_EQ(a.accept(encoded(kS, foreign)), FrameUse::kUsed);
  EXPECT_DOUBLE_EQ(a.inputs(kS).steering.msg.angle_deg, 7.5);
  EXPECT_TRUE(a.inputs(kS).foreign.steering.msg.en);
}

// Random frames on every id the controller reads, valid or not: each frame is used exactly
// when the codec decodes it, the kept value is always the last decodable one, and the counts
// add up.
TEST(InputAssembler, RandomFramesAreUsedExactlyWhenTheyDecode) {
  std::mt19937 rng(20261214);
  const std::uint32_t ids[] = {0x060, 0x061, 0x062, 0x063, 0x064, 0x065, 0x067, 0x06A,
                               0x074, 0x075, 0x076, 0x077, 0x078, 0x07F, 0x100};
  InputAssembler a;
  dbw::GearReport last_gear{};
  std::uint32_t gear_frames = 0;
  std::uint64_t used = 0;
  std::uint64_t rejected = 0;
  std::uint64_t ignored = 0;
  for (int i = 0; i < 20'000; ++i) {
    TimedFrame f;
    f.t_ns = i * 1'000'000LL;
    f.frame.id = ids[rng() % std::size(ids)];
    f.frame.len = static_cast<std::uint8_t>(rng() % 9);
    for (std::size_t b = 0; b < f.frame.len; ++b) f.frame.data[b] = static_cast<std::uint8_t>(rng());
    f.frame.remote = rng() % 50 == 0;
    const FrameUse use = a.accept(f);
    const bool ours = f.frame.id != 0x07F && f.frame.id != 0x100;
    if (!ours) {
      EXPECT_EQ(use, FrameUse::kIgnored);
      ++ignored;
      continue;
    }
    bool decodes = false;
    if (f.frame.id == 0x067) {
      dbw::GearReport g;
      decodes = dbw::decode(f.frame, g).ok();
      if (decodes) {
        last_gear = g;
        ++gear_frames;
      }
    } else {
      dbw::DecodeStatus s;
      switch (f.frame.id) {
        case 0x060: { dbw::BrakeCmd m; s = dbw::decode(f.frame, m); break; }
        case 0x061: { dbw::BrakeReport m; s = dbw::decode(f.frame, m); break; }
        case 0x062: { dbw::ThrottleCmd m; s = dbw::decode(f.frame, m); break; }
        case 0x063: { dbw::ThrottleReport m; s = dbw::decode(f.frame, m); break; }
        case 0x064: { dbw::SteeringCmd m; s = dbw::decode(f.frame, m); break; }
        case 0x065: { dbw::SteeringReport m; s = dbw::decode(f.frame, m); break; }
        case 0x06A: { dbw::WheelSpeedReport m; s = dbw::decode(f.frame, m); break; }
        case 0x074: { dbw::BrakeInfoReport m; s = dbw::decode(f.frame, m); break; }
        case 0x075: { dbw::ThrottleInfoReport m; s = dbw::decode(f.frame, m); break; }
        case 0x076: { dbw::UlcCmd m; s = dbw::decode(f.frame, m); break; }
        case 0x077: { dbw::UlcCfg m; s = dbw::decode(f.frame, m); break; }
        case 0x078: { dbw::UlcReport m; s = dbw::decode(f.frame, m); break; }
        default: FAIL() << f.frame.id;
      }
      decodes = s.ok();
    }
    EXPECT_EQ(use, decodes ? FrameUse::kUsed : FrameUse::kRejected) << "frame " << i;
    ++(decodes ? used : rejected);
  }
  ASSERT_GT(gear_frames, 0U);
  const core::Inputs in = a.inputs(30 * kS);
  EXPECT_EQ(in.gear.count, gear_frames);
  EXPECT_EQ(in.gear.msg.state, last_gear.state);
  EXPECT_EQ(in.gear.msg.reject, last_gear.reject);
  EXPECT_EQ(in.gear.msg.ready, last_gear.ready);
  EXPECT_EQ(a.counters().used, used);
  EXPECT_EQ(a.counters().rejected, rejected);
  EXPECT_EQ(a.counters().ignored, ignored);
  EXPECT_EQ(a.counters().frames, used + rejected + ignored);
  EXPECT_GT(rejected, 0U);
  EXPECT_GT(used, 0U);
}

}  // namespace
}  // namespace ulc::bridge
