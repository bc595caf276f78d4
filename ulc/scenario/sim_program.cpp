#include "ulc/scenario/sim_program.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "ulc/dbw/messages.hpp"

namespace ulc::scenario {
namespace {

sim::Module module_of(Event::Module m) {
  switch (m) {
    case Event::Module::kSteering: return sim::Module::kSteering;
    case Event::Module::kBrake: return sim::Module::kBrake;
    case Event::Module::kThrottle: return sim::Module::kThrottle;
    case Event::Module::kGear: return sim::Module::kGear;
  }
  throw std::invalid_argument("scenario: unknown module");
}

}  // namespace

sim::InitialState initial_state(const Scenario& sc) {
  sim::InitialState s;
  s.speed_mps = sc.initial.speed_mps;
  s.gear = sc.initial.gear;
  return s;
}

bool on_stack_link(std::uint32_t can_id) noexcept {
  return can_id == dbw::id::kUlcCmd || can_id == dbw::id::kUlcCfg;
}

void program_simulator(const Scenario& sc, sim::VirtualPacifica& car, sim::FaultInjector* stack_link) {
  Player edges(sc);
  EventEdge e;
  sim::Driver& driver = car.driver();
  while (edges.next_event(std::numeric_limits<std::int64_t>::max(), e)) {
    const Event& ev = *e.event;
    const double value = e.start ? ev.value : 0.0;
    using T = Event::Type;
    switch (ev.type) {
      case T::kDriverSteer: driver.steering_torque(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverBrake: driver.brake_pedal(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverThrottle: driver.throttle_pedal(e.t_ns, value, kDriverRampNs); break;
      case T::kDriverShift: driver.shift(e.t_ns, ev.gear); break;
      case T::kOkButton: driver.press_ok(e.t_ns); break;
      default: break;
    }
    if (!e.start) continue;
    const sim::TimeWindow window{ev.t_ns, ev.t_ns + ev.duration_ns};
    const bool stack = (ev.type == T::kDrop || ev.type == T::kDelay || ev.type == T::kCorrupt) &&
                       on_stack_link(ev.can_id);
    if (stack && stack_link == nullptr) {
      throw std::invalid_argument(std::string("scenario ") + sc.name + ": a " + to_string(ev.type) +
                                  " fault on the stack's frames needs a stack link");
    }
    sim::FaultInjector& faults = stack ? *stack_link : car.faults();
    switch (ev.type) {
      case T::kDrop: faults.drop(ev.can_id, sim::Link::kBoth, window); break;
      case T::kDelay:
        faults.delay(ev.can_id, sim::Link::kBoth, window, static_cast<std::int64_t>(ev.value * 1e9));
        break;
      case T::kCorrupt: faults.corrupt(ev.can_id, sim::Link::kBoth, window, ev.byte, ev.xor_mask); break;
      case T::kStallReport: car.faults().stall_report(ev.can_id, window); break;
      case T::kModuleFault:
        car.faults().module_fault(module_of(ev.module),
                                  ev.module == Event::Module::kGear ? sim::ModuleFault::kFltBus
                                                                    : sim::ModuleFault::kFlt1,
                                  window);
        break;
      case T::kFirmwareUlc: car.faults().firmware_ulc(window, ev.reports); break;
      case T::kCutBus:
        car.faults().cut_bus(window);
        if (stack_link != nullptr) stack_link->cut_bus(window);
        break;
      default: break;
    }
  }
}

void apply_edge(const EventEdge& edge, sim::VirtualPacifica& car) {
  if (edge.start && edge.event->type == Event::Type::kGrade) {
    car.set_grade(edge.event->value / 100.0);
  }
}

}  // namespace ulc::scenario
