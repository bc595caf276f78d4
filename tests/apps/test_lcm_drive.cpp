// Whole drives on the virtual Pacifica with the autonomy stack on LCM (memq://, in-process)
// instead of CAN: the stack's commands and configs, published on ULC_COMMAND / ULC_CONFIG, drive
// the controller exactly as the same messages on the bus do.

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "apps/lcm/lcm_open.hpp"
#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/node_params.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/scenario/load.hpp"
#include "ulc/scenario/player.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kCycleNs = 20'000'000;

// The autonomy stack on LCM: a second player of the same scenario whose 0x076 / 0x077 go out as
// ulc_command_t / ulc_config_t, each published one cycle ahead so that the node handles it at
// the deadline it falls due (the cycle grid and the scenario's command grid coincide). The
// values are the decoded frame's, so both runs give the controller the very same numbers.
class LcmStack final : public CycleObserver {
 public:
  LcmStack(const scenario::Scenario& sc, lcm::LCM& lcm) : player_(sc), lcm_(lcm) {}

  void publish_due(std::int64_t t_ns) {
    scenario::PlayedFrame f;
    while (player_.next_frame(t_ns, f)) {
      if (f.kind == scenario::PlayedFrame::Kind::kUlcCmd) {
        dbw::UlcCmd m;
        ASSERT_TRUE(dbw::decode(f.frame, m).ok());
        ulc_lcm::ulc_command_t c{};
        c.lin_vel_mps = m.lin_vel_mps;
        c.yaw_cmd = m.yaw_cmd;
        c.curv = m.curv;
        c.park = m.park;
        c.shift = m.shift;
        c.steer = m.steer;
        c.pedals = m.pedals;
        c.clear = m.clear;
        lcm_.publish("ULC_COMMAND", &c);
        ++commands;
      } else if (f.kind == scenario::PlayedFrame::Kind::kUlcCfg) {
        dbw::UlcCfg m;
        ASSERT_TRUE(dbw::decode(f.frame, m).ok());
        ulc_lcm::ulc_config_t c{};
        c.lin_accel_mps2 = m.lin_accel_mps2;
        c.lin_decel_mps2 = m.lin_decel_mps2;
        c.lat_accel_mps2 = m.lat_accel_mps2;
        c.ang_accel_radps2 = m.ang_accel_radps2;
        lcm_.publish("ULC_CONFIG", &c);
      }
      // Foreign senders are the world's, in both runs.
    }
  }
  void after_cycle(std::int64_t now_ns, const UlcNode&, bool) override {
    publish_due(now_ns + kCycleNs);
  }

  std::uint64_t commands = 0;

 private:
  scenario::Player player_;
  lcm::LCM& lcm_;
};

struct Drive {
  std::vector<std::string> sent;  // the record's T lines: every frame the node sent
  core::Counters counters;
  CommandCounts commands;
  std::uint64_t stack_commands = 0;
  double distance_m = 0.0;
};

Drive drive(const std::string& scenario_name, CommandSource source) {
  const NodeParams p = load_node_params(ULC_SOURCE_DIR "/params", true);
  const scenario::Scenario sc = scenario::load_scenario_file(
      scenario::resolve_scenario_path(scenario_name, p.scenario_dir));
  const bool via_lcm = source == CommandSource::kLcm;
  core::Controller controller(p.vehicle, p.controller);
  SimWorld world(p.vehicle, p.sim, sc, 1, controller_id_filter(), /*play_commands=*/!via_lcm);
  const std::unique_ptr<lcm::LCM> lcm = lcm_io::open_lcm("memq://");
  lcm_io::LcmCommandInput input(*lcm, "ULC_COMMAND", "ULC_CONFIG");
  LcmStack stack(sc, *lcm);
  const std::string path = testing::TempDir() + "lcm_drive_" + scenario_name + ".log";
  Drive d;
  {
    FrameRecorder record(path, "vcan0", 0);
    UlcNode node(world.node_endpoint(), controller, &record, nullptr, &input, source);
    ShutdownSignals signals;
    LoopOptions loop;
    loop.fast = true;
    loop.duration_ns = sc.duration_ns;
    loop.release_cycles = p.controller.supervisor.release_cycles;
    if (via_lcm) stack.publish_due(0);
    run_loop(node, signals, &world, &record, via_lcm ? &stack : nullptr, loop);
    d.counters = node.outputs().diag.counters;
    d.commands = node.command_counts();
  }
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == 'T') d.sent.push_back(line);
  }
  d.stack_commands = stack.commands;
  d.distance_m = world.car().truth().distance_m;
  return d;
}

void expect_same_drive(const std::string& scenario_name) {
  const Drive can = drive(scenario_name, CommandSource::kCan);
  const Drive lcm = drive(scenario_name, CommandSource::kLcm);
  ASSERT_GT(can.sent.size(), 1000U);
  ASSERT_EQ(lcm.sent.size(), can.sent.size());
  for (std::size_t i = 0; i < can.sent.size(); ++i) {
    ASSERT_EQ(lcm.sent[i], can.sent[i]) << "sent frame " << i << " differs";
  }
  EXPECT_EQ(lcm.counters.command_timeouts, can.counters.command_timeouts);
  EXPECT_EQ(lcm.counters.config_timeouts, can.counters.config_timeouts);
  EXPECT_EQ(lcm.distance_m, can.distance_m);
  EXPECT_GT(can.distance_m, 100.0);
  // Every LCM command reached the controller; the scenario's own frames stayed off the bus.
  EXPECT_EQ(lcm.commands.lcm_cmd.used, lcm.stack_commands);
  EXPECT_EQ(lcm.commands.lcm_cmd.rejected, 0U);
  EXPECT_EQ(lcm.commands.can_cmd_ignored, 0U);
  EXPECT_GT(lcm.commands.lcm_cfg.used, 0U);
  // In the CAN run nothing was published on LCM: nothing to ignore.
  EXPECT_EQ(can.commands.lcm_cmd.received, 0U);
}

TEST(LcmDrive, TheDemoDriveOnLcmSendsExactlyTheFramesOfTheDriveOnCan) {
  expect_same_drive("demo_drive");
}

// The stack falls silent for 3 s at 20 m/s: the command times out after 100 ms on LCM exactly
// as on CAN (the same TMOUT reports, the same releases, the same take-over afterwards).
TEST(LcmDrive, CommandLossTimesOutOnLcmExactlyAsOnCan) {
  const Drive can = drive("command_loss", CommandSource::kCan);
  ASSERT_GT(can.counters.command_timeouts, 0U);
  expect_same_drive("command_loss");
}

}  // namespace
}  // namespace ulc::node
