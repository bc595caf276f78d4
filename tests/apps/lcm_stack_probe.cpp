// Test helper for the cross-process test of ulc_node's LCM command input (node_e2e_test.sh
// lcm_commands_netns): an autonomy stack that speaks LCM.
//
//   lcm_stack_probe URL LIN_VEL_MPS MAX_S READY
//
// Publishes ulc_lcm::ulc_command_t on ULC_COMMAND every 20 ms (STEER, PEDALS, SHIFT, PARK;
// LIN_VEL_MPS, yaw rate 0) and ulc_config_t on ULC_CONFIG every 200 ms, plus one command with a
// NaN speed after 1 s, until SIGTERM or SIGINT (at most MAX_S seconds); creates the file READY once
// subscribed. Meanwhile it reads ulc_node's ULC_TELEMETRY. Exit status 0 if it has seen
//   - 50 messages echoing its command: source "lcm", lin_vel_mps = LIN_VEL_MPS, the command
//     younger than the 100 ms timeout, steering and pedals active; and
//   - one reporting the NaN command rejected (lcm_cmd_rejected >= 1);
// 1 with a message on stderr otherwise.

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <string>

#include "ulc_lcm/telemetry_t.hpp"
#include "ulc_lcm/ulc_command_t.hpp"
#include "ulc_lcm/ulc_config_t.hpp"

namespace {

constexpr int kEchoesNeeded = 50;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct TelemetryCheck {
  double lin_vel_mps = 0.0;
  int telemetry = 0;
  int echoes = 0;
  bool rejection_seen = false;

  void on_message(const lcm::ReceiveBuffer*, const std::string&, const ulc_lcm::telemetry_t* m) {
    ++telemetry;
    const ulc_lcm::command_t& c = m->command;
    if (c.source == "lcm" && c.lin_vel_mps == lin_vel_mps && c.cmd_age_s < 0.1 &&
        m->modes.steering_reason == "active" && m->modes.pedals_reason == "active") {
      ++echoes;
    }
    if (c.lcm_cmd_rejected >= 1) rejection_seen = true;
  }
  bool done() const { return echoes >= kEchoesNeeded && rejection_seen; }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: lcm_stack_probe URL LIN_VEL_MPS MAX_S READY\n");
    return 2;
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  lcm::LCM lcm(argv[1]);
  if (!lcm.good()) {
    std::fprintf(stderr, "stack: LCM cannot open %s\n", argv[1]);
    return 1;
  }
  TelemetryCheck check;
  check.lin_vel_mps = std::atof(argv[2]);
  const double max_s = std::atof(argv[3]);
  lcm.subscribe("ULC_TELEMETRY", &TelemetryCheck::on_message, &check);
  std::ofstream(argv[4]) << "ready\n";

  ulc_lcm::ulc_command_t cmd{};
  cmd.lin_vel_mps = check.lin_vel_mps;
  cmd.steer = cmd.pedals = cmd.shift = cmd.park = 1;
  ulc_lcm::ulc_config_t cfg{};
  cfg.lin_accel_mps2 = 1.5;
  cfg.lin_decel_mps2 = 1.5;
  cfg.lat_accel_mps2 = 4.0;
  cfg.ang_accel_radps2 = 1.0;

  const double start = now_s();
  double next_cmd = start;
  double next_cfg = start;
  bool nan_sent = false;
  int sent = 0;
  while (g_stop == 0 && now_s() - start < max_s) {
    const double t = now_s();
    if (t >= next_cfg) {
      lcm.publish("ULC_CONFIG", &cfg);
      next_cfg += 0.2;
    }
    if (t >= next_cmd) {
      if (!nan_sent && t - start >= 1.0) {
        ulc_lcm::ulc_command_t bad = cmd;
        bad.lin_vel_mps = std::numeric_limits<double>::quiet_NaN();
        lcm.publish("ULC_COMMAND", &bad);
        nan_sent = true;
      }
      lcm.publish("ULC_COMMAND", &cmd);
      ++sent;
      next_cmd += 0.02;
    }
    const double wait_s = std::min(next_cmd, next_cfg) - now_s();
    lcm.handleTimeout(wait_s > 0 ? static_cast<int>(std::ceil(wait_s * 1000)) : 0);
  }
  std::fprintf(stderr, "stack: sent %d commands; %d telemetry messages, %d echoing them%s\n", sent,
               check.telemetry, check.echoes,
               check.rejection_seen ? ", the NaN command reported rejected" : "");
  return check.done() ? 0 : 1;
}
