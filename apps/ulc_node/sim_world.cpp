#include "apps/ulc_node/sim_world.hpp"

#include "ulc/scenario/sim_program.hpp"

namespace ulc::node {

SimWorld::SimWorld(const params::VehicleParams& vehicle, const params::SimParams& sim,
                   const scenario::Scenario& scenario, std::uint64_t seed,
                   const can_io::IdFilter& node_filter, bool play_commands)
    : bus_([this] { return bus_now_ns_; }),
      car_ep_(&bus_.attach("car")),
      stack_ep_(&bus_.attach("stack", can_io::VirtualEndpointOptions{
                                          64, can_io::IdFilter({{dbw::id::kSteeringCmd},
                                                                {dbw::id::kBrakeCmd},
                                                                {dbw::id::kThrottleCmd}})})),
      node_(&bus_.attach("vcan0", can_io::VirtualEndpointOptions{1024, node_filter})),
      car_(vehicle, sim, seed),
      player_(scenario),
      stack_(stack_faults_),
      play_commands_(play_commands) {
  car_.reset(scenario::initial_state(scenario));
  scenario::program_simulator(scenario, car_, &stack_faults_);
}

void SimWorld::push(const TimedFrame& frame) {
  bus_now_ns_ = frame.t_ns;
  car_ep_->send(frame.frame);
}

void SimWorld::advance_to(std::int64_t t_ns) {
  while (tick_ns_ + kTickNs <= t_ns) {
    tick_ns_ += kTickNs;
    const std::int64_t t = tick_ns_;
    scenario::EventEdge edge;
    while (player_.next_event(t, edge)) scenario::apply_edge(edge, car_);
    // The foreign senders hear the node's commands (their COUNT continues the id's sequence).
    for (;;) {
      const std::size_t n = stack_ep_->receive(rx_.data(), rx_.size());
      for (std::size_t i = 0; i < n; ++i) player_.observe(rx_[i].frame);
      if (n < rx_.size()) break;
    }
    scenario::PlayedFrame played;
    while (player_.next_frame(t, played)) {
      using Kind = scenario::PlayedFrame::Kind;
      if (!play_commands_ && (played.kind == Kind::kUlcCmd || played.kind == Kind::kUlcCfg)) {
        continue;
      }
      if (played.kind == Kind::kUlcCmd || played.kind == Kind::kUlcCfg) {
        stack_.send(played.timed());  // through the stack-link faults
      } else {
        bus_now_ns_ = played.t_ns;
        stack_ep_->send(played.frame);
      }
    }
    stack_.deliver_until(t, [this](const TimedFrame& f) {
      bus_now_ns_ = f.t_ns;
      stack_ep_->send(f.frame);
    });
    for (;;) {
      const std::size_t n = car_ep_->receive(rx_.data(), rx_.size());
      for (std::size_t i = 0; i < n; ++i) car_.receive(rx_[i]);
      if (n < rx_.size()) break;
    }
    car_.advance_to(t, *this);
  }
  bus_now_ns_ = t_ns;
}

}  // namespace ulc::node
