// ulc_node --sim's world carries out a scenario's stack-link faults the way the scenario runner
// does: faults on 0x076 act on the link from the stack, before its frames reach the node.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/ulc_node/sim_world.hpp"
#include "ulc/dbw/messages.hpp"
#include "ulc/params/load.hpp"
#include "ulc/scenario/load.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kCycleNs = 20'000'000;
const std::string kPacifica = std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml";

// Times (ns) at which the node received a 0x076, over the first 2 s of the scenario.
std::vector<std::int64_t> ulc_cmd_times(const std::string& events) {
  const scenario::Scenario sc = scenario::load_scenario(YAML::Load(R"(
scenario:
  description: "stack-link fault"
  duration_s: 3
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0}
  configs:
    - {t_s: 0, lin_accel_mps2: 1.0}
  events:
)" + events), "t.yaml");
  SimWorld world(params::load_vehicle_file(kPacifica), params::load_sim_file(kPacifica), sc, 1,
                 can_io::IdFilter{});
  std::vector<std::int64_t> times;
  TimedFrame rx[256];
  for (std::int64_t t = 0; t <= 2'000'000'000; t += kCycleNs) {
    world.advance_to(t);
    const std::size_t n = world.node_endpoint().receive(rx, 256);
    for (std::size_t i = 0; i < n; ++i) {
      if (rx[i].frame.id == dbw::id::kUlcCmd) times.push_back(rx[i].t_ns);
    }
  }
  return times;
}

TEST(SimWorld, DropOfUlcCommandSilencesTheStackLinkForItsWindow) {
  const auto times = ulc_cmd_times("    - {t_s: 1.0, type: drop, id: 0x076, duration_s: 0.5}\n");
  std::size_t before = 0, inside = 0, after = 0;
  for (const std::int64_t t : times) {
    if (t < 1'000'000'000) ++before;
    else if (t < 1'500'000'000) ++inside;
    else ++after;
  }
  EXPECT_EQ(inside, 0u);
  EXPECT_GE(before, 45u);  // 0x076 every 20 ms
  EXPECT_GE(after, 20u);
}

TEST(SimWorld, DelayOfUlcCommandDeliversItLate) {
  const auto plain = ulc_cmd_times("    - {t_s: 2.5, type: ok_button}\n");
  const auto delayed =
      ulc_cmd_times("    - {t_s: 0.5, type: delay, id: 0x076, delay_ms: 100, duration_s: 1.0}\n");
  ASSERT_FALSE(plain.empty());
  ASSERT_FALSE(delayed.empty());
  // The first command sent inside the window arrives 100 ms after its send time.
  std::int64_t first_plain = 0, first_delayed = 0;
  for (const std::int64_t t : plain) if (t >= 500'000'000) { first_plain = t; break; }
  for (const std::int64_t t : delayed) if (t >= 500'000'000) { first_delayed = t; break; }
  EXPECT_GE(first_delayed - first_plain, 100'000'000 - 1'000'000);
}

}  // namespace
}  // namespace ulc::node
