#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "apps/lcm/command_input.hpp"
#include "apps/lcm/lcm_open.hpp"

namespace ulc::lcm_io {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ulc_lcm::ulc_command_t command(double lin_vel_mps, double yaw_cmd = 0.0) {
  ulc_lcm::ulc_command_t c{};
  c.lin_vel_mps = lin_vel_mps;
  c.yaw_cmd = yaw_cmd;
  c.steer = c.pedals = 1;
  return c;
}

ulc_lcm::ulc_config_t config(double lin_accel, double lin_decel, double lat_accel,
                             double ang_accel) {
  ulc_lcm::ulc_config_t c{};
  c.lin_accel_mps2 = lin_accel;
  c.lin_decel_mps2 = lin_decel;
  c.lat_accel_mps2 = lat_accel;
  c.ang_accel_radps2 = ang_accel;
  return c;
}

TEST(ToUlcCmd, CarriesEveryFieldInEngineeringUnits) {
  ulc_lcm::ulc_command_t in = command(12.3456, -0.0123);
  in.curv = 1;
  in.steer = 0;
  in.shift = in.park = in.clear = 1;
  dbw::UlcCmd out;
  ASSERT_TRUE(to_ulc_cmd(in, out).ok());
  EXPECT_EQ(out.lin_vel_mps, 12.3456);  // not quantised to the wire's 0.0025 m/s
  EXPECT_EQ(out.yaw_cmd, -0.0123);
  EXPECT_TRUE(out.curv);
  EXPECT_FALSE(out.steer);
  EXPECT_TRUE(out.pedals);
  EXPECT_TRUE(out.shift);
  EXPECT_TRUE(out.park);
  EXPECT_TRUE(out.clear);
}

TEST(ToUlcCmd, OutOfRangeSpeedsPassForTheControllersSaturation) {
  dbw::UlcCmd out;
  EXPECT_TRUE(to_ulc_cmd(command(80.0), out).ok());  // the core saturates to 45 m/s
  EXPECT_EQ(out.lin_vel_mps, 80.0);
  EXPECT_TRUE(to_ulc_cmd(command(-30.0), out).ok());
}

TEST(ToUlcCmd, ANonFiniteNumberIsRejectedByNameAndNothingIsWritten) {
  dbw::UlcCmd out;
  out.lin_vel_mps = 7.0;
  const LcmRejection nan_speed = to_ulc_cmd(command(kNaN), out);
  EXPECT_EQ(nan_speed.why, LcmRejection::Why::kNotFinite);
  EXPECT_STREQ(nan_speed.field, "lin_vel_mps");
  EXPECT_EQ(to_string(nan_speed, "ulc_command_t"),
            "ulc_command_t.lin_vel_mps = nan: must be a finite number");
  const LcmRejection inf_yaw = to_ulc_cmd(command(3.0, -kInf), out);
  EXPECT_STREQ(inf_yaw.field, "yaw_cmd");
  EXPECT_EQ(to_string(inf_yaw, "ulc_command_t"),
            "ulc_command_t.yaw_cmd = -inf: must be a finite number");
  EXPECT_EQ(out.lin_vel_mps, 7.0);
}

TEST(ToUlcCmd, ABooleanByteOtherThanZeroOrOneIsRejected) {
  ulc_lcm::ulc_command_t in = command(3.0);
  in.pedals = 2;
  dbw::UlcCmd out;
  const LcmRejection r = to_ulc_cmd(in, out);
  EXPECT_EQ(r.why, LcmRejection::Why::kNotBoolean);
  EXPECT_EQ(to_string(r, "ulc_command_t"), "ulc_command_t.pedals = 2: a boolean must be 0 or 1");
  EXPECT_FALSE(out.steer);  // untouched
}

TEST(ToUlcCfg, ZeroStaysZeroForTheDefaults) {
  dbw::UlcCfg out;
  ASSERT_TRUE(to_ulc_cfg(config(0.0, 2.5, 0.0, 1.2), out).ok());
  EXPECT_EQ(out.lin_accel_mps2, 0.0);
  EXPECT_EQ(out.lin_decel_mps2, 2.5);
  EXPECT_EQ(out.lat_accel_mps2, 0.0);
  EXPECT_EQ(out.ang_accel_radps2, 1.2);
}

TEST(ToUlcCfg, ANegativeOrNonFiniteLimitIsRejectedByName) {
  dbw::UlcCfg out;
  out.lat_accel_mps2 = 4.0;
  const LcmRejection neg = to_ulc_cfg(config(1.0, 1.0, -2.0, 1.0), out);
  EXPECT_EQ(neg.why, LcmRejection::Why::kNegative);
  EXPECT_EQ(to_string(neg, "ulc_config_t"),
            "ulc_config_t.lat_accel_mps2 = -2: must be >= 0 (0 asks for the default)");
  const LcmRejection nan = to_ulc_cfg(config(1.0, 1.0, 1.0, kNaN), out);
  EXPECT_EQ(nan.why, LcmRejection::Why::kNotFinite);
  EXPECT_STREQ(nan.field, "ang_accel_radps2");
  EXPECT_EQ(out.lat_accel_mps2, 4.0);
}

// In-process on memq://: what is published on the channels reaches the assembler.
struct MemqRig {
  std::unique_ptr<lcm::LCM> lcm = open_lcm("memq://");
  LcmCommandInput input{*lcm, "ULC_COMMAND", "ULC_CONFIG"};
  bridge::DirectInputAssembler assembler;
};

TEST(LcmCommandInput, APublishedCommandReachesTheAssemblerStampedWhenHandled) {
  MemqRig rig;
  EXPECT_GE(rig.input.fd(), 0);
  ulc_lcm::ulc_command_t c = command(4.5, 0.1);
  rig.lcm->publish("ULC_COMMAND", &c);
  const ulc_lcm::ulc_config_t cfg = config(1.5, 2.0, 3.0, 1.0);
  rig.lcm->publish("ULC_CONFIG", &cfg);
  EXPECT_EQ(rig.input.handle(5 * kMs, &rig.assembler), 2U);
  const core::Inputs in = rig.assembler.inputs(20 * kMs);
  EXPECT_EQ(in.command.msg.lin_vel_mps, 4.5);
  EXPECT_EQ(in.command.msg.yaw_cmd, 0.1);
  EXPECT_TRUE(in.command.msg.steer);
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_NEAR(in.command.age_s, 0.015, 1e-12);
  EXPECT_EQ(in.config.msg.lat_accel_mps2, 3.0);
  EXPECT_NEAR(in.config.age_s, 0.015, 1e-12);
  EXPECT_EQ(rig.input.command_counts().received, 1U);
  EXPECT_EQ(rig.input.command_counts().used, 1U);
  EXPECT_EQ(rig.input.config_counts().used, 1U);
  EXPECT_EQ(rig.input.handle(6 * kMs, &rig.assembler), 0U);  // nothing left: never blocks
}

TEST(LcmCommandInput, ARejectedCommandLeavesThePreviousOneToAge) {
  MemqRig rig;
  ulc_lcm::ulc_command_t good = command(6.0);
  rig.lcm->publish("ULC_COMMAND", &good);
  rig.input.handle(0, &rig.assembler);
  ulc_lcm::ulc_command_t bad = command(kNaN);
  rig.lcm->publish("ULC_COMMAND", &bad);
  rig.input.handle(40 * kMs, &rig.assembler);
  const core::Inputs in = rig.assembler.inputs(120 * kMs);
  EXPECT_EQ(in.command.msg.lin_vel_mps, 6.0);
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_NEAR(in.command.age_s, 0.120, 1e-12);  // past the 100 ms command timeout
  EXPECT_EQ(rig.input.command_counts().received, 2U);
  EXPECT_EQ(rig.input.command_counts().rejected, 1U);
  EXPECT_EQ(rig.input.last_rejection(),
            "ULC_COMMAND: ulc_command_t.lin_vel_mps = nan: must be a finite number");
}

TEST(LcmCommandInput, AnotherTypeOnTheChannelIsRejectedAsUndecodable) {
  MemqRig rig;
  const ulc_lcm::ulc_config_t cfg = config(1.0, 1.0, 1.0, 1.0);
  rig.lcm->publish("ULC_COMMAND", &cfg);
  const std::uint8_t garbage[3] = {1, 2, 3};
  rig.lcm->publish("ULC_CONFIG", garbage, sizeof garbage);
  rig.input.handle(0, &rig.assembler);
  EXPECT_EQ(rig.input.command_counts().rejected, 1U);
  EXPECT_EQ(rig.input.config_counts().rejected, 1U);
  EXPECT_EQ(rig.input.last_rejection(),
            "ULC_CONFIG: a message of 3 bytes that does not decode as ulc_lcm.ulc_config_t "
            "(another type on the channel, or damaged)");
  EXPECT_EQ(rig.assembler.inputs(0).command.count, 0U);
  EXPECT_EQ(rig.assembler.inputs(0).config.count, 0U);
}

TEST(LcmCommandInput, TrailingBytesMakeAMessageUndecodable) {
  MemqRig rig;
  const ulc_lcm::ulc_command_t c = command(2.0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(c.getEncodedSize()) + 1, 0);
  ASSERT_EQ(c.encode(bytes.data(), 0, c.getEncodedSize()), c.getEncodedSize());
  rig.lcm->publish("ULC_COMMAND", bytes.data(), static_cast<unsigned>(bytes.size()));
  rig.input.handle(0, &rig.assembler);
  EXPECT_EQ(rig.input.command_counts().rejected, 1U);
  EXPECT_EQ(rig.assembler.inputs(0).command.count, 0U);
}

TEST(LcmCommandInput, WithTheBusAsSourceValidMessagesAreCountedAsIgnored) {
  MemqRig rig;
  ulc_lcm::ulc_command_t c = command(3.0);
  rig.lcm->publish("ULC_COMMAND", &c);
  ulc_lcm::ulc_command_t bad = command(kInf);
  rig.lcm->publish("ULC_COMMAND", &bad);
  rig.input.handle(0, nullptr);  // the command source is the bus
  const LcmChannelCounts& n = rig.input.command_counts();
  EXPECT_EQ(n.received, 2U);
  EXPECT_EQ(n.ignored, 1U);
  EXPECT_EQ(n.rejected, 1U);
  EXPECT_EQ(n.used, 0U);
}

TEST(LcmCommandInput, OneCallHandlesAtMostABatchAndTheRestWaits) {
  MemqRig rig;
  const std::size_t n = LcmCommandInput::kBatch + 5;
  for (std::size_t i = 0; i < n; ++i) {
    ulc_lcm::ulc_command_t c = command(static_cast<double>(i));
    rig.lcm->publish("ULC_COMMAND", &c);
  }
  EXPECT_EQ(rig.input.handle(0, &rig.assembler), LcmCommandInput::kBatch);
  EXPECT_EQ(rig.input.handle(1, &rig.assembler), 5U);
  EXPECT_EQ(rig.assembler.inputs(1).command.msg.lin_vel_mps, static_cast<double>(n - 1));
  EXPECT_EQ(rig.input.command_counts().used, n);
}

TEST(LcmCommandInput, OtherChannelsAreNotItsBusiness) {
  MemqRig rig;
  ulc_lcm::ulc_command_t c = command(3.0);
  rig.lcm->publish("ULC_COMMAND_2", &c);  // a subscription's channel is matched whole
  rig.lcm->publish("ULC_TELEMETRY", &c);
  EXPECT_EQ(rig.input.handle(0, &rig.assembler), 0U);
  EXPECT_EQ(rig.input.command_counts().received, 0U);
}

}  // namespace
}  // namespace ulc::lcm_io
