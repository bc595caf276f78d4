#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "apps/lcm/lcm_open.hpp"
#include "apps/ulc_node/ulc_node.hpp"
#include "can_io/candump.hpp"
#include "can_io/virtual_bus.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Test double: remembers the Inputs of each step and answers with prepared Outputs.
class ScriptedController final : public core::LatLonController {
 public:
  const core::Outputs& step(const core::Inputs& in, std::int64_t now_ns) noexcept override {
    seen.push_back(in);
    times.push_back(now_ns);
    return answer;
  }
  void reset() noexcept override {}
  const char* name() const noexcept override { return "scripted"; }

  core::Outputs answer;
  std::vector<core::Inputs> seen;
  std::vector<std::int64_t> times;
};

struct Rig {
  std::int64_t now = 0;
  can_io::VirtualBus bus{[this] { return now; }};
  can_io::VirtualBus::Endpoint& car = bus.attach("car");
  can_io::VirtualBus::Endpoint& node_ep = bus.attach("vcan0");
  ScriptedController controller;
  LoopTiming timing{20 * kMs};

  template <class Msg>
  void car_sends(std::int64_t t, const Msg& m) {
    CanFrame f;
    ASSERT_TRUE(dbw::encode(m, f).ok());
    now = t;
    car.send(f);
  }
  std::vector<TimedFrame> car_receives() {
    std::vector<TimedFrame> out(64);
    out.resize(car.receive(out.data(), out.size()));
    return out;
  }
  void cycle(UlcNode& node, std::int64_t t, bool letting_go = false) {
    now = t;
    timing.begin(t, t);
    node.cycle(t, timing, letting_go);
    timing.end(0, 0);
  }
};

core::Outputs steering_and_report() {
  core::Outputs out;
  out.steering.en = true;
  out.steering.scmd = 15.0;
  out.steering.count = 41;
  out.send_steering = true;
  out.report.steer = true;
  return out;
}

TEST(UlcNode, DrainedFramesReachTheStepWithTheirAges) {
  Rig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr);
  dbw::UlcCmd cmd;
  cmd.lin_vel_mps = 10.0;
  cmd.steer = true;
  rig.car_sends(5 * kMs, cmd);
  EXPECT_EQ(node.drain(), 1U);
  rig.cycle(node, 20 * kMs);
  ASSERT_EQ(rig.controller.seen.size(), 1U);
  const core::Inputs& in = rig.controller.seen[0];
  EXPECT_DOUBLE_EQ(in.command.msg.lin_vel_mps, 10.0);
  EXPECT_NEAR(in.command.age_s, 0.015, 1e-12);
  EXPECT_EQ(rig.controller.times[0], 20 * kMs);
  EXPECT_EQ(node.bus_counts().frames_used, 1U);
}

TEST(UlcNode, TheStepsFramesGoOutOnTheBus) {
  Rig rig;
  rig.controller.answer = steering_and_report();
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr);
  rig.cycle(node, 20 * kMs);
  const std::vector<TimedFrame> got = rig.car_receives();
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].frame.id, 0x064U);
  EXPECT_EQ(got[0].t_ns, 20 * kMs);
  EXPECT_EQ(got[1].frame.id, 0x078U);
  EXPECT_EQ(node.bus_counts().frames_sent, 2U);
}

TEST(UlcNode, LettingGoClearsTheEnableBitsTheControllerSees) {
  Rig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr);
  dbw::UlcCmd cmd;
  cmd.steer = cmd.pedals = cmd.shift = cmd.park = cmd.clear = true;
  cmd.lin_vel_mps = 3.0;
  rig.car_sends(0, cmd);
  node.drain();
  rig.cycle(node, 20 * kMs, /*letting_go=*/true);
  const dbw::UlcCmd& seen = rig.controller.seen.at(0).command.msg;
  EXPECT_FALSE(seen.steer || seen.pedals || seen.shift || seen.park || seen.clear);
  EXPECT_DOUBLE_EQ(seen.lin_vel_mps, 3.0);  // the rest of the command is untouched
}

TEST(UlcNode, ReleaseSendsEnZeroOnEveryAxisEverCommanded) {
  Rig rig;
  rig.controller.answer = steering_and_report();
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr);
  rig.cycle(node, 20 * kMs);
  rig.car_receives();
  node.release(40 * kMs);
  const std::vector<TimedFrame> got = rig.car_receives();
  ASSERT_EQ(got.size(), 1U);
  dbw::SteeringCmd s;
  ASSERT_TRUE(dbw::decode(got[0].frame, s).ok());
  EXPECT_FALSE(s.en);
  EXPECT_EQ(s.count, 42);
}

TEST(UlcNode, TheRecordHoldsEveryFrameSentAndReceivedWithItsDirection) {
  const std::string path = testing::TempDir() + "ulc_node_record.log";
  {
    Rig rig;
    rig.controller.answer = steering_and_report();
    FrameRecorder rec(path, "vcan0", 0);
    UlcNode node(rig.node_ep, rig.controller, &rec, nullptr);
    dbw::WheelSpeedReport ws;
    rig.car_sends(3 * kMs, ws);
    node.drain();
    rig.cycle(node, 20 * kMs);
    EXPECT_TRUE(rec.flush());
    EXPECT_EQ(rec.frames_written(), 3U);
  }
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(lines[0].substr(0, 28), "(0000000000.003000) vcan0 06");
  EXPECT_EQ(lines[0].back(), 'R');
  EXPECT_EQ(lines[1].substr(0, 29), "(0000000000.020000) vcan0 064");
  EXPECT_EQ(lines[1].back(), 'T');
  EXPECT_EQ(lines[2].substr(26, 3), "078");
  std::remove(path.c_str());
}

// LCM command input, in-process on memq://.
struct LcmRig : Rig {
  std::unique_ptr<lcm::LCM> lcm = lcm_io::open_lcm("memq://");
  lcm_io::LcmCommandInput input{*lcm, "ULC_COMMAND", "ULC_CONFIG"};

  void stack_sends(double lin_vel_mps, bool steer = true) {
    ulc_lcm::ulc_command_t c{};
    c.lin_vel_mps = lin_vel_mps;
    c.steer = steer ? 1 : 0;
    lcm->publish("ULC_COMMAND", &c);
  }
};

TEST(UlcNode, AnLcmCommandReachesTheStepWithItsAgeLikeAFrame) {
  LcmRig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr, &rig.input, CommandSource::kLcm);
  EXPECT_EQ(node.lcm_fd(), rig.input.fd());
  rig.stack_sends(10.0);
  EXPECT_EQ(node.handle_lcm(5 * kMs), 1U);  // handled at 5 ms: its receive time
  rig.cycle(node, 20 * kMs);
  const core::Inputs& in = rig.controller.seen.at(0);
  EXPECT_DOUBLE_EQ(in.command.msg.lin_vel_mps, 10.0);
  EXPECT_TRUE(in.command.msg.steer);
  EXPECT_NEAR(in.command.age_s, 0.015, 1e-12);  // as for the frame in DrainedFrames... above
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_EQ(node.command_counts().lcm_cmd.used, 1U);
  EXPECT_EQ(node.bus_counts().frames_used, 0U);  // not a frame
}

TEST(UlcNode, WithLcmCommandsA0x076OnTheBusIsIgnoredAndCounted) {
  LcmRig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr, &rig.input, CommandSource::kLcm);
  rig.stack_sends(4.0);
  node.handle_lcm(0);
  dbw::UlcCmd on_bus;
  on_bus.lin_vel_mps = 30.0;
  on_bus.steer = on_bus.pedals = true;
  rig.car_sends(10 * kMs, on_bus);
  rig.car_sends(10 * kMs, dbw::UlcCfg{});
  node.drain();
  rig.cycle(node, 20 * kMs);
  const core::Inputs& in = rig.controller.seen.at(0);
  EXPECT_DOUBLE_EQ(in.command.msg.lin_vel_mps, 4.0);
  EXPECT_EQ(in.command.count, 1U);
  EXPECT_EQ(in.config.count, 0U);
  const CommandCounts c = node.command_counts();
  EXPECT_EQ(c.can_cmd_ignored, 1U);
  EXPECT_EQ(c.can_cfg_ignored, 1U);
  EXPECT_EQ(node.bus_counts().frames_received, 2U);
  EXPECT_EQ(node.bus_counts().frames_rejected, 0U);
}

TEST(UlcNode, WithCanCommandsLcmCommandsAreIgnoredAndCounted) {
  LcmRig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr, &rig.input, CommandSource::kCan);
  dbw::UlcCmd on_bus;
  on_bus.lin_vel_mps = 8.0;
  rig.car_sends(0, on_bus);
  node.drain();
  rig.stack_sends(2.0);
  node.handle_lcm(5 * kMs);
  rig.cycle(node, 20 * kMs);
  EXPECT_DOUBLE_EQ(rig.controller.seen.at(0).command.msg.lin_vel_mps, 8.0);
  EXPECT_NEAR(rig.controller.seen.at(0).command.age_s, 0.020, 1e-12);
  EXPECT_EQ(node.command_counts().lcm_cmd.ignored, 1U);
  EXPECT_EQ(node.command_counts().can_cmd_ignored, 0U);
}

TEST(UlcNode, ANaNLcmCommandIsRejectedAndThePreviousOneTimesOut) {
  LcmRig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr, &rig.input, CommandSource::kLcm);
  rig.stack_sends(5.0);
  node.handle_lcm(0);
  for (std::int64_t t = 20 * kMs; t <= 120 * kMs; t += 20 * kMs) {
    rig.stack_sends(std::numeric_limits<double>::quiet_NaN());
    node.handle_lcm(t);
    rig.cycle(node, t);
  }
  const core::Inputs& last = rig.controller.seen.back();
  EXPECT_DOUBLE_EQ(last.command.msg.lin_vel_mps, 5.0);  // never a NaN, never half a message
  EXPECT_EQ(last.command.count, 1U);
  EXPECT_NEAR(last.command.age_s, 0.120, 1e-12);  // past the 100 ms command timeout
  EXPECT_EQ(node.command_counts().lcm_cmd.rejected, 6U);
}

TEST(UlcNode, WithoutAnLcmInputThereIsNoLcmDescriptor) {
  Rig rig;
  UlcNode node(rig.node_ep, rig.controller, nullptr, nullptr);
  EXPECT_EQ(node.lcm_fd(), -1);
  EXPECT_EQ(node.handle_lcm(0), 0U);
}

}  // namespace
}  // namespace ulc::node
