#pragma once
// --sim: the world around the node on one in-process virtual bus.
//
//   endpoint "car"    the virtual Pacifica (ulc::sim): receives every command, sends its reports
//   endpoint "stack"  the scenario player (ulc::scenario): the autonomy stack's 0x076/0x077
//                     (unless the stack is elsewhere: play_commands false, ulc_node
//                     --command-source lcm) and any foreign sender's 0x064/0x060/0x062; it
//                     hears the node's 0x064/0x060/0x062 (Player::observe, for the foreign
//                     senders' COUNT)
//   endpoint "vcan0"  the node (node_endpoint())
//
// advance_to(t) runs the world in 1 ms ticks (the simulator's step) up to t: at each tick the
// scenario's events due are applied, the player's frames due are sent, the frames the car has
// received are handed to it, and the car advances, sending its reports as they fall due. Every
// frame is stamped on the bus with its own simulated time. The node then drains its endpoint and
// steps; its frames are stamped with the time of the step.
//
// Scenario events are carried out by ulc::scenario_sim, exactly as in the scenario runner: the
// driver's actions and the car's faults are programmed into the simulator's driver script and
// fault injector at construction, each with its window; faults of 0x076 / 0x077 act on the
// stack's own link (scenario::StackLink) before its frames reach the bus; the grade changes when
// its time comes. Command loss and foreign senders are the player's own business.

#include <array>
#include <cstdint>

#include "can_io/virtual_bus.hpp"
#include "ulc/scenario/player.hpp"
#include "ulc/scenario/scenario.hpp"
#include "ulc/scenario/sim_program.hpp"
#include "ulc/sim/fault_injector.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::node {

class SimWorld final : sim::FrameSink {
 public:
  static constexpr std::int64_t kTickNs = sim::VirtualPacifica::kStepNs;

  /// Places the car as the scenario's `initial:` says. play_commands false: the scenario's
  /// 0x076 / 0x077 stay off the bus (its foreign senders, driver and faults still play). Throws
  /// std::invalid_argument for a scenario the simulator cannot play (e.g. a fault it does not
  /// model).
  SimWorld(const params::VehicleParams& vehicle, const params::SimParams& sim,
           const scenario::Scenario& scenario, std::uint64_t seed,
           const can_io::IdFilter& node_filter, bool play_commands = true);

  /// The node's endpoint on the bus.
  can_io::Transport& node_endpoint() { return *node_; }

  /// Runs the world up to t_ns (simulated time). Afterwards the bus clock reads t_ns, so what
  /// the node sends next is stamped t_ns.
  void advance_to(std::int64_t t_ns);
  /// When advance_to() next has work: the next 1 ms tick.
  std::int64_t next_tick_ns() const { return tick_ns_ + kTickNs; }

  const sim::VirtualPacifica& car() const { return car_; }
  const scenario::Player& player() const { return player_; }

 private:
  void push(const TimedFrame& frame) override;  // the car's reports onto the bus

  std::int64_t bus_now_ns_ = 0;
  can_io::VirtualBus bus_;
  can_io::VirtualBus::Endpoint* car_ep_;
  can_io::VirtualBus::Endpoint* stack_ep_;
  can_io::VirtualBus::Endpoint* node_;
  sim::VirtualPacifica car_;
  scenario::Player player_;
  sim::FaultInjector stack_faults_;  // faults of the stack's 0x076 / 0x077 (program_simulator)
  scenario::StackLink stack_;
  bool play_commands_;
  std::int64_t tick_ns_ = -kTickNs;  // the last tick run
  std::array<TimedFrame, 64> rx_{};
};

}  // namespace ulc::node
