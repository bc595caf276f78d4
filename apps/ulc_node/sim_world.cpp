#include "apps/ulc_node/sim_world.hpp"

#include <stdexcept>

namespace ulc::node {

namespace {

constexpr std::int64_t kDriverRampNs = 50'000'000;  // a hand or foot takes 50 ms to apply

sim::Module module_of(scenario::Event::Module m) {
  switch (m) {
    case scenario::Event::Module::kSteering: return sim::Module::kSteering;
    case scenario::Event::Module::kBrake: return sim::Module::kBrake;
    case scenario::Event::Module::kThrottle: return sim::Module::kThrottle;
    case scenario::Event::Module::kGear: return sim::Module::kGear;
  }
  throw std::invalid_argument("scenario: unknown module");
}

// Programs the simulator's driver script and fault injector with the events they carry out.
// The player hands out edges in time order (ends before starts at equal times), the order the
// driver script needs.
void program(const scenario::Scenario& sc, sim::VirtualPacifica& car) {
  scenario::Player edges(sc);
  scenario::EventEdge e;
  sim::Driver& driver = car.driver();
  sim::FaultInjector& faults = car.faults();
  while (edges.next_event(INT64_MAX, e)) {
    const scenario::Event& ev = *e.event;
    const double value = e.start ? ev.value : 0.0;
    const sim::TimeWindow window{ev.t_ns, ev.t_ns + ev.duration_ns};
    using T = scenario::Event::Type;
    switch (ev.type) {
      case T::kDriverSteer: driver.steering_torque(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverBrake: driver.brake_pedal(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverThrottle: driver.throttle_pedal(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverShift: driver.shift(e.t_ns, ev.gear); break;
      case T::kOkButton: driver.press_ok(e.t_ns); break;
      default: break;
    }
    if (!e.start) continue;
    switch (ev.type) {
      case T::kDrop: faults.drop(ev.can_id, sim::Link::kBoth, window); break;
      case T::kDelay:
        faults.delay(ev.can_id, sim::Link::kBoth, window,
                     static_cast<std::int64_t>(ev.value * 1e9));
        break;
      // A faulty sender garbles the first byte of every frame of the id.
      case T::kCorrupt: faults.corrupt(ev.can_id, sim::Link::kBoth, window, 0, 0xFF); break;
      case T::kStallReport: faults.stall_report(ev.can_id, window); break;
      case T::kModuleFault:
        faults.module_fault(module_of(ev.module),
                            ev.module == scenario::Event::Module::kGear ? sim::ModuleFault::kFltBus
                                                                        : sim::ModuleFault::kFlt1,
                            window);
        break;
      case T::kCutBus: faults.cut_bus(window); break;
      default: break;
    }
  }
}

}  // namespace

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
      play_commands_(play_commands) {
  sim::InitialState initial;
  initial.speed_mps = scenario.initial.speed_mps;
  initial.gear = scenario.initial.gear;
  car_.reset(initial);
  program(scenario, car_);
}

void SimWorld::push(const TimedFrame& frame) {
  bus_now_ns_ = frame.t_ns;
  car_ep_->send(frame.frame);
}

void SimWorld::apply(const scenario::EventEdge& edge) {
  if (edge.event->type == scenario::Event::Type::kGrade) {
    car_.set_grade(edge.event->value / 100.0);
  }
}

void SimWorld::advance_to(std::int64_t t_ns) {
  while (tick_ns_ + kTickNs <= t_ns) {
    tick_ns_ += kTickNs;
    const std::int64_t t = tick_ns_;
    scenario::EventEdge edge;
    while (player_.next_event(t, edge)) apply(edge);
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
      bus_now_ns_ = played.t_ns;
      stack_ep_->send(played.frame);
    }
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
