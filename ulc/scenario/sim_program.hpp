#pragma once
// A scenario's events carried out by the virtual Pacifica (ulc/sim): the glue between the
// scenario format and the simulator's driver script and fault injector. Library
// ulc::scenario_sim, so that the scenario runner and ulc_node --sim play events the same way.
//
//   driver_steer / driver_brake / driver_throttle   Driver profile: to the value at the start,
//                                                   back to 0 at the end, each in 50 ms
//   driver_shift, ok_button                         Driver::shift / Driver::press_ok
//   drop / delay / corrupt id                       FaultInjector rule on the car's link
//                                                   (Link::kBoth), or on the stack link for
//                                                   0x076 / 0x077, which never touch the car
//   stall_report id                                 FaultInjector::stall_report
//   module_fault                                    FLT1 (steering, brake, throttle), FLTBUS (gear)
//   cut_bus                                         both links cut
//   grade                                           VirtualPacifica::set_grade when it falls due
//                                                   (apply_edge), percent / 100 as rise over run
// command_loss and foreign_* are the player's own (ulc/scenario/player.hpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "ulc/common/can_frame.hpp"
#include "ulc/scenario/player.hpp"
#include "ulc/scenario/scenario.hpp"
#include "ulc/sim/fault_injector.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::scenario {

/// How long a hand or a foot takes to apply or let go.
inline constexpr std::int64_t kDriverRampNs = 50'000'000;

/// The simulator's start state from the scenario's `initial:`.
sim::InitialState initial_state(const Scenario& sc);

/// True for the ids the autonomy stack sends to the ULC (0x076, 0x077): their faults act on the
/// stack link, not on the car's.
bool on_stack_link(std::uint32_t can_id) noexcept;

/// Programs the driver script and the fault rules of every event in advance. `stack_link` gets
/// the faults of frames from the stack to the ULC (the caller passes those frames through it,
/// direction Link::kToCar); it may be null when the caller has no such link, and then a fault
/// on 0x076 / 0x077 throws std::invalid_argument.
void program_simulator(const Scenario& sc, sim::VirtualPacifica& car, sim::FaultInjector* stack_link);

/// What must happen at an edge's own time (the grade). Call after advancing the car to it.
void apply_edge(const EventEdge& edge, sim::VirtualPacifica& car);

/// The link from the autonomy stack to the ULC: the stack's 0x076 / 0x077 pass through the
/// stack-link faults (drop, corrupt, delay) that program_simulator() put in `faults`, and come
/// out in time order when due. Used by the scenario runner and by ulc_node --sim alike.
class StackLink {
 public:
  explicit StackLink(sim::FaultInjector& faults) : faults_(faults) { queue_.reserve(256); }

  /// A frame the stack sends at f.t_ns (a dropped one goes nowhere).
  void send(TimedFrame f) {
    if (!faults_.pass(f, sim::Link::kToCar)) return;
    queue_.insert(std::upper_bound(queue_.begin(), queue_.end(), f,
                                   [](const TimedFrame& a, const TimedFrame& b) { return a.t_ns < b.t_ns; }),
                  f);
  }

  /// Hands every frame due by t_ns to deliver(const TimedFrame&), oldest first.
  template <class Deliver>
  void deliver_until(std::int64_t t_ns, Deliver&& deliver) {
    std::size_t n = 0;
    while (n < queue_.size() && queue_[n].t_ns <= t_ns) deliver(queue_[n++]);
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
  }

 private:
  sim::FaultInjector& faults_;
  std::vector<TimedFrame> queue_;
};

}  // namespace ulc::scenario
