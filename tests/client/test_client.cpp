// ulc::client: commands into 0x076/0x077 bit for bit at their rates, 0x078 into a report,
// each expectation taken from the spec's own values (spec 4.2, NOTES.md).

#include "ulc/client/client.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/dbw/frames.hpp"

namespace ulc::client {
namespace {

using dbw::test::at;
using dbw::test::frame_of;
using dbw::test::payload_of;

constexpr std::int64_t kMs = 1'000'000;

Command driving() {
  Command c;
  c.speed_mps = 10.0;
  c.yaw_rate_radps = 0.1;
  c.enable_pedals = true;
  c.enable_steering = true;
  return c;
}

/// Every frame poll() gives out from `from` to `to` (inclusive) polled every millisecond.
std::vector<TimedFrame> run(Client& client, std::int64_t from_ns, std::int64_t to_ns) {
  std::vector<TimedFrame> sent;
  for (std::int64_t t = from_ns; t <= to_ns; t += kMs) {
    for (const CanFrame& f : client.poll(t)) sent.push_back(TimedFrame{t, f});
  }
  return sent;
}

std::vector<std::int64_t> times_of(const std::vector<TimedFrame>& frames, std::uint32_t id) {
  std::vector<std::int64_t> t;
  for (const TimedFrame& f : frames) {
    if (f.frame.id == id) t.push_back(f.t_ns);
  }
  return t;
}

CanFrame command_frame_for(const Command& c) {
  Client client;
  EXPECT_TRUE(client.set_command(c, 0).ok());
  return client.command_frame();
}

CanFrame config_frame_for(const Limits& l) {
  Command c;
  c.limits = l;
  Client client;
  EXPECT_TRUE(client.set_command(c, 0).ok());
  return client.config_frame();
}

// ---------------------------------------------------------------------------------------------
// 0x076 and 0x077 from the spec's values.

TEST(ClientCommandFrame, SpeedAtTheSpecSaturationLimitsIsTheSpecRawValue) {
  Command c;
  c.speed_mps = 45.0;
  EXPECT_EQ(payload_of(command_frame_for(c)) & 0xFFFF, 0x4650U);
  c.speed_mps = -7.0;
  EXPECT_EQ(payload_of(command_frame_for(c)) & 0xFFFF, 0xF510U);
  EXPECT_EQ(command_frame_for(c).id, 0x076U);
  EXPECT_EQ(command_frame_for(c).len, 8);
}

TEST(ClientCommandFrame, YawRateFullLeftAndRightAreTheSpecExtremes) {
  Command c;
  c.yaw_rate_radps = 8.19175;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(16, 0x7FFF));
  c.yaw_rate_radps = -8.192;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(16, 0x8000));
  c.yaw_rate_radps = 2.5e-4;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(16, 0x0001));
}

TEST(ClientCommandFrame, CurvatureModeSetsCurvAndScalesBy61e6) {
  Command c;
  c.steer_mode = SteerMode::kCurvature;
  c.curvature_1pm = 32767 * 6.1e-6;
  c.yaw_rate_radps = 5.0;  // not the mode in use: not sent
  EXPECT_EQ(payload_of(command_frame_for(c)), at(16, 0x7FFF) | at(32, 1));
  c.curvature_1pm = -32768 * 6.1e-6;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(16, 0x8000) | at(32, 1));
}

TEST(ClientCommandFrame, EnablesAndClearSitAtTheirSpecBits) {
  Command c;
  c.allow_park_exit = true;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(33, 1));
  c = Command{};
  c.enable_shifting = true;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(34, 1));
  c = Command{};
  c.enable_steering = true;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(35, 1));
  c = Command{};
  c.enable_pedals = true;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(36, 1));
  c = Command{};
  c.clear_override = true;
  EXPECT_EQ(payload_of(command_frame_for(c)), at(37, 1));
}

TEST(ClientConfigFrame, LimitsAtTheSpecSaturationBoundsAreTheSpecRawValues) {
  Limits lo{0.3, 0.3, 1.0, 0.5};
  EXPECT_EQ(payload_of(config_frame_for(lo)), 0x0CU | at(8, 0x0C) | at(16, 0x14) | at(24, 0x19));
  Limits hi{3.0, 6.0, 12.75, 5.1};
  EXPECT_EQ(payload_of(config_frame_for(hi)), 0x78U | at(8, 0xF0) | at(16, 0xFF) | at(24, 0xFF));
  EXPECT_EQ(config_frame_for(hi).id, 0x077U);
}

TEST(ClientConfigFrame, ZeroLimitsAskForTheDefaultsAsRawZero) {
  EXPECT_EQ(payload_of(config_frame_for(Limits{})), 0U);
}

// ---------------------------------------------------------------------------------------------
// Refused commands.

struct Refusal {
  const char* field;
  Command command;
};

std::vector<Refusal> refusals() {
  std::vector<Refusal> r;
  auto add = [&r](const char* field, auto change) {
    Command c;
    change(c);
    r.push_back({field, c});
  };
  add("speed_mps", [](Command& c) { c.speed_mps = 45.01; });
  add("speed_mps", [](Command& c) { c.speed_mps = -7.01; });
  add("speed_mps", [](Command& c) { c.speed_mps = std::nan(""); });
  add("yaw_rate_radps", [](Command& c) { c.yaw_rate_radps = 8.2; });
  add("yaw_rate_radps", [](Command& c) { c.yaw_rate_radps = -INFINITY; });
  add("curvature_1pm", [](Command& c) {
    c.steer_mode = SteerMode::kCurvature;
    c.curvature_1pm = 0.2;
  });
  add("limits.lin_accel_mps2", [](Command& c) { c.limits.lin_accel_mps2 = 0.2; });
  add("limits.lin_accel_mps2", [](Command& c) { c.limits.lin_accel_mps2 = 3.1; });
  add("limits.lin_decel_mps2", [](Command& c) { c.limits.lin_decel_mps2 = 6.1; });
  add("limits.lin_decel_mps2", [](Command& c) { c.limits.lin_decel_mps2 = -1.0; });
  add("limits.lat_accel_mps2", [](Command& c) { c.limits.lat_accel_mps2 = 0.9; });
  add("limits.lat_accel_mps2", [](Command& c) { c.limits.lat_accel_mps2 = 12.8; });
  add("limits.ang_accel_radps2", [](Command& c) { c.limits.ang_accel_radps2 = 0.4; });
  add("limits.ang_accel_radps2", [](Command& c) { c.limits.ang_accel_radps2 = std::nan(""); });
  return r;
}

TEST(ClientCheck, RefusesEveryOutOfRangeOrNonFiniteFieldNamingIt) {
  for (const Refusal& r : refusals()) {
    const CommandStatus s = check(r.command);
    ASSERT_FALSE(s.ok()) << r.field;
    EXPECT_STREQ(s.field, r.field);
  }
}

TEST(ClientCheck, DescribeNamesTheFieldTheValueAndTheRange) {
  Command c;
  c.speed_mps = 50.0;
  EXPECT_EQ(describe(check(c)), "speed_mps = 50 is outside -7 .. 45");
  c = Command{};
  c.limits.lin_accel_mps2 = 0.1;
  EXPECT_EQ(describe(check(c)),
            "limits.lin_accel_mps2 = 0.1 is neither 0 (the ULC's default) nor within 0.3 .. 3");
}

TEST(ClientCheck, AcceptsTheRangeEnds) {
  Command c;
  c.speed_mps = 45.0;
  c.yaw_rate_radps = -8.192;
  c.limits = Limits{3.0, 6.0, 12.75, 5.1};
  EXPECT_TRUE(check(c).ok());
}

TEST(ClientSetCommand, ARefusedCommandLeavesThePreviousOneInForce) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  const CanFrame before = client.command_frame();
  Command bad = driving();
  bad.speed_mps = 100.0;
  EXPECT_FALSE(client.set_command(bad, 10 * kMs).ok());
  EXPECT_EQ(client.command_frame(), before);
  EXPECT_EQ(client.report(10 * kMs).refused, 1U);
  EXPECT_DOUBLE_EQ(client.report(10 * kMs).command_age_s, 0.01);  // the refusal is no refresh
}

// ---------------------------------------------------------------------------------------------
// Rates.

TEST(ClientSchedule, SendsTheCommandEvery20msAndTheConfigEvery200ms) {
  Client client;
  std::vector<TimedFrame> sent;
  for (std::int64_t t = 0; t < 1000 * kMs; t += kMs) {
    if (t % (10 * kMs) == 0) {  // a 100 Hz stack
      ASSERT_TRUE(client.set_command(driving(), t).ok());
    }
    for (const CanFrame& f : client.poll(t)) sent.push_back(TimedFrame{t, f});
  }
  const std::vector<std::int64_t> cmd = times_of(sent, 0x076);
  const std::vector<std::int64_t> cfg = times_of(sent, 0x077);
  ASSERT_EQ(cmd.size(), 50U);
  ASSERT_EQ(cfg.size(), 5U);
  for (std::size_t i = 0; i < cmd.size(); ++i) EXPECT_EQ(cmd[i], static_cast<std::int64_t>(i) * 20 * kMs);
  for (std::size_t i = 0; i < cfg.size(); ++i) EXPECT_EQ(cfg[i], static_cast<std::int64_t>(i) * 200 * kMs);
}

TEST(ClientSchedule, ALimitChangeSendsTheConfigAtOnceAndRestartsIts200ms) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  (void)run(client, 0, 49 * kMs);
  Command changed = driving();
  changed.limits.lin_decel_mps2 = 3.0;
  ASSERT_TRUE(client.set_command(changed, 50 * kMs).ok());
  std::vector<TimedFrame> sent;
  for (std::int64_t t = 50 * kMs; t <= 460 * kMs; t += kMs) {
    if (t % (20 * kMs) == 10 * kMs) {
      ASSERT_TRUE(client.set_command(changed, t).ok());
    }
    for (const CanFrame& f : client.poll(t)) sent.push_back(TimedFrame{t, f});
  }
  const std::vector<std::int64_t> cfg = times_of(sent, 0x077);
  ASSERT_EQ(cfg.size(), 3U);
  EXPECT_EQ(cfg[0], 50 * kMs);
  EXPECT_EQ(cfg[1], 250 * kMs);
  EXPECT_EQ(cfg[2], 450 * kMs);
  ASSERT_EQ(sent.front().frame.id, 0x077U);
  EXPECT_EQ(payload_of(sent.front().frame), at(8, 120));  // LIN_DECEL 3.0 / 0.025
}

TEST(ClientSchedule, AnUnchangedCommandSentAgainDoesNotSendTheConfigEarly) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  (void)run(client, 0, 49 * kMs);
  ASSERT_TRUE(client.set_command(driving(), 50 * kMs).ok());
  const std::vector<TimedFrame> sent = run(client, 50 * kMs, 90 * kMs);
  EXPECT_TRUE(times_of(sent, 0x077).empty());
}

TEST(ClientSchedule, StopsSendingWhenTheCommandIsOlderThan100msAndResumesAtOnce) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  const std::vector<TimedFrame> sent = run(client, 0, 300 * kMs);
  const std::vector<std::int64_t> cmd = times_of(sent, 0x076);
  ASSERT_FALSE(cmd.empty());
  EXPECT_EQ(cmd.back(), 100 * kMs);  // 100 ms old: still fresh; 120 ms: stale
  EXPECT_FALSE(client.report(300 * kMs).sending);
  ASSERT_TRUE(client.set_command(driving(), 305 * kMs).ok());
  const DueFrames due = client.poll(305 * kMs);
  ASSERT_EQ(due.count, 2U);
  EXPECT_EQ(due.frames[0].id, 0x076U);
  EXPECT_EQ(due.frames[1].id, 0x077U);
}

TEST(ClientSchedule, NothingIsSentBeforeTheFirstCommand) {
  Client client;
  EXPECT_TRUE(run(client, 0, 500 * kMs).empty());
  EXPECT_FALSE(client.report(500 * kMs).sending);
  EXPECT_TRUE(std::isinf(client.report(500 * kMs).command_sent_age_s));
}

TEST(ClientSchedule, ALatePollKeepsTheScheduleAndAVeryLateOneRestartsItWithoutABurst) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  EXPECT_EQ(client.poll(0).count, 2U);
  ASSERT_TRUE(client.set_command(driving(), 35 * kMs).ok());
  EXPECT_EQ(client.poll(35 * kMs).count, 1U);  // due at 20, sent late
  EXPECT_EQ(client.poll(39 * kMs).count, 0U);
  EXPECT_EQ(client.poll(40 * kMs).count, 1U);  // the 20 ms schedule holds
  ASSERT_TRUE(client.set_command(driving(), 95 * kMs).ok());
  EXPECT_EQ(client.poll(95 * kMs).count, 1U);  // 60 and 80 missed: one frame, not three
  EXPECT_EQ(client.poll(114 * kMs).count, 0U);
  EXPECT_EQ(client.poll(115 * kMs).count, 1U);  // restarted from 95
}

// ---------------------------------------------------------------------------------------------
// 0x078 into the report.

TEST(ClientReport, DecodesTheSpecFieldsInTheirUnits) {
  Client client;
  // SPEED_REF 500 (10 m/s), PEDALS, MODE; SPEED_MEAS 495 (9.9 m/s), STEER; ACCEL_REF 10
  // (0.5 m/s^2), ACCEL_MEAS -4 (-0.2 m/s^2); MAX_ANG 90 (450 deg), MAX_RATE 25 (200 deg/s),
  // PRE_ST.
  const std::uint64_t p = 500 | at(14, 1) | at(15, 1) | at(16, 495) | at(30, 1) | at(32, 10) |
                          at(40, 0xFC) | at(48, 90) | at(56, 25) | at(62, 1);
  EXPECT_EQ(client.receive(TimedFrame{1000 * kMs, frame_of(0x078, 8, p)}), Received::kReport);
  const Report r = client.report(1050 * kMs);
  EXPECT_TRUE(r.received);
  EXPECT_FALSE(r.stale);
  EXPECT_DOUBLE_EQ(r.age_s, 0.05);
  EXPECT_DOUBLE_EQ(r.ulc.speed_ref_mps, 10.0);
  EXPECT_DOUBLE_EQ(r.ulc.speed_meas_mps, 9.9);
  EXPECT_DOUBLE_EQ(r.ulc.accel_ref_mps2, 0.5);
  EXPECT_DOUBLE_EQ(r.ulc.accel_meas_mps2, -0.2);
  EXPECT_DOUBLE_EQ(r.ulc.max_ang_deg, 450.0);
  EXPECT_DOUBLE_EQ(r.ulc.max_rate_degps, 200.0);
  EXPECT_TRUE(r.ulc.pedals);
  EXPECT_TRUE(r.ulc.mode);
  EXPECT_TRUE(r.ulc.steer);
  EXPECT_TRUE(r.ulc.pre_st);
  EXPECT_FALSE(r.ulc.tmout);
  EXPECT_FALSE(r.ulc.override);
  EXPECT_FALSE(r.ulc.pre_pd);
  EXPECT_EQ(r.reports, 1U);
}

TEST(ClientReport, IsStaleBeforeTheFirstReportAndWhenOlderThan100ms) {
  Client client;
  EXPECT_TRUE(client.report(0).stale);
  EXPECT_TRUE(std::isinf(client.report(0).age_s));
  ASSERT_EQ(client.receive(TimedFrame{0, frame_of(0x078, 8, 0)}), Received::kReport);
  EXPECT_FALSE(client.report(100 * kMs).stale);
  EXPECT_TRUE(client.report(101 * kMs).stale);
}

TEST(ClientReport, AMalformedReportIsCountedAndTheLastGoodOneStays) {
  Client client;
  ASSERT_EQ(client.receive(TimedFrame{0, frame_of(0x078, 8, 500)}), Received::kReport);
  EXPECT_EQ(client.receive(TimedFrame{20 * kMs, frame_of(0x078, 7, 100)}), Received::kRejected);
  const Report r = client.report(20 * kMs);
  EXPECT_EQ(r.rejected, 1U);
  EXPECT_EQ(r.last_error, dbw::DecodeError::kShortLength);
  EXPECT_DOUBLE_EQ(r.ulc.speed_ref_mps, 10.0);
  EXPECT_DOUBLE_EQ(r.age_s, 0.02);  // the age of the good one
}

TEST(ClientReport, CountsAnotherSendersCommandsAndIgnoresOtherFrames) {
  Client client;
  EXPECT_EQ(client.receive(TimedFrame{0, frame_of(0x076, 8, 0)}), Received::kForeignCommand);
  EXPECT_EQ(client.receive(TimedFrame{0, frame_of(0x065, 8, 0)}), Received::kIgnored);
  CanFrame extended = frame_of(0x078, 8, 0);
  extended.extended = true;
  EXPECT_EQ(client.receive(TimedFrame{0, extended}), Received::kIgnored);
  EXPECT_EQ(client.report(0).foreign_commands, 1U);
  EXPECT_FALSE(client.report(0).received);
}

TEST(ClientReport, CountsWhatWasSentAndHowLongAgo) {
  Client client;
  ASSERT_TRUE(client.set_command(driving(), 0).ok());
  (void)run(client, 0, 45 * kMs);
  const Report r = client.report(45 * kMs);
  EXPECT_EQ(r.commands_sent, 3U);  // 0, 20, 40
  EXPECT_EQ(r.configs_sent, 1U);
  EXPECT_DOUBLE_EQ(r.command_sent_age_s, 0.005);
  EXPECT_DOUBLE_EQ(r.config_sent_age_s, 0.045);
  EXPECT_TRUE(r.sending);
}

}  // namespace
}  // namespace ulc::client
