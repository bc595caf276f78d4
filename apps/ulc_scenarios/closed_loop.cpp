#include "apps/ulc_scenarios/closed_loop.hpp"

#include <algorithm>

#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/scenario/player.hpp"
#include "ulc/scenario/sim_program.hpp"
#include "ulc/sim/fault_injector.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::runner {
namespace {

// The car's reports go straight to the controller's receiver.
class ToController final : public sim::FrameSink {
 public:
  explicit ToController(bridge::InputAssembler& rx) : rx_(rx) {}
  void push(const TimedFrame& frame) override { rx_.accept(frame); }

 private:
  bridge::InputAssembler& rx_;
};

bool any_override(const sim::Truth& t) {
  return t.steering.override_latched || t.brake.override_latched || t.throttle.override_latched ||
         t.gear_override;
}

// Spec 7.2: steering keeps responding when the brake or the throttle raised the fault.
bool pedal_source(sim::WatchdogSource s) {
  using W = sim::WatchdogSource;
  return s == W::kOtherBrake || s == W::kOtherThrottle || (s >= W::kBrakeCounter && s <= W::kThrottleReport);
}

}  // namespace

bool RunResult::checks_pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const scenario::CheckResult& c) { return c.pass; });
}

RunResult run_closed_loop(const scenario::Scenario& sc, core::LatLonController& controller,
                          const RunSetup& setup) {
  sim::VirtualPacifica car(setup.vehicle, setup.sim, setup.seed);
  car.reset(scenario::initial_state(sc));
  sim::FaultInjector stack_faults;
  scenario::program_simulator(sc, car, &stack_faults);

  scenario::Player player(sc);
  bridge::InputAssembler rx;
  bridge::OutputEncoder tx;
  ToController to_controller(rx);
  scenario::StackLink stack(stack_faults);
  scenario::Scorer scorer(sc, setup.score);
  controller.reset();

  RunResult result;
  result.scenario = sc.name;
  result.description = sc.description;
  result.controller = controller.name();
  result.fail_safe = sc.fail_safe;
  if (setup.keep_trace) {
    result.trace.reserve(static_cast<std::size_t>(sc.duration_ns / kCycleNs) + 1);
  }

  for (std::int64_t t = 0; t < sc.duration_ns; t += kCycleNs) {
    // 1. Events, each at its own time.
    scenario::EventEdge edge;
    while (player.next_event(t, edge)) {
      car.advance_to(edge.t_ns, to_controller);
      scenario::apply_edge(edge, car);
    }
    // 2. The stack's and the foreign senders' frames.
    scenario::PlayedFrame played;
    while (player.next_frame(t, played)) {
      const TimedFrame f = played.timed();
      if (played.kind == scenario::PlayedFrame::Kind::kUlcCmd ||
          played.kind == scenario::PlayedFrame::Kind::kUlcCfg) {
        stack.send(f);
      } else {
        car.receive(f);
        rx.accept(f);
      }
    }
    // 3. The car up to now; what reached the controller by now.
    car.advance_to(t, to_controller);
    stack.deliver_until(t, [&rx](const TimedFrame& f) { rx.accept(f); });
    // 4. The controller's cycle.
    const core::Outputs out = controller.step(rx.inputs(t), t);
    for (const CanFrame& frame : tx.encode(out)) {
      car.receive(TimedFrame{t, frame});
      player.observe(frame);  // the foreign senders hear the bus too (their COUNT)
    }
    // 5. Score from the truth.
    const sim::Truth& truth = car.truth();
    scenario::Sample s;
    s.t_ns = t;
    s.speed_mps = truth.speed_mps;
    s.accel_mps2 = truth.accel_mps2;
    s.yaw_rate_radps = truth.yaw_rate_radps;
    s.lat_accel_mps2 = truth.lat_accel_mps2;
    s.steering_wheel_angle_deg = truth.steering_wheel_angle_deg;
    s.steering_wheel_rate_degps = truth.steering_wheel_rate_degps;
    s.distance_m = truth.distance_m;
    s.steering_enabled = truth.steering.enabled;
    s.brake_enabled = truth.brake.enabled;
    s.throttle_enabled = truth.throttle.enabled;
    s.override_latched = any_override(truth);
    s.gear = truth.gear;
    s.shifting = truth.shifting;
    s.watchdog_fault = truth.watchdog_fault;
    s.watchdog_blocks_steering = truth.watchdog_fault && !pedal_source(truth.watchdog_source);
    s.sent_steering_en = out.send_steering && out.steering.en;
    s.sent_pedals_en = (out.send_brake && out.brake.en) || (out.send_throttle && out.throttle.en);
    s.reported_pre_st = out.report.pre_st;  // the 0x078 it put on the bus
    const scenario::Reference ref = scorer.add(s);
    if (setup.keep_trace) {
      TraceRow row;
      row.sample = s;
      row.reference = ref;
      row.report = out.report;
      row.steering_cmd_deg = out.send_steering ? out.steering.scmd : 0.0;
      row.throttle_cmd = out.send_throttle ? out.throttle.pcmd : 0.0;
      row.brake_cmd_nm = out.send_brake ? out.brake.pcmd : 0.0;
      row.gear = truth.gear;
      row.loose_reason = out.diag.reference.loose_reason;
      row.lon_state = out.diag.speed.state;
      row.accel_feedback_mps2 = out.diag.speed.feedback_mps2;
      row.integrator_mps2 = out.diag.speed.integrator_mps2;
      row.grade_accel_mps2 = out.diag.grade.grade_accel_mps2;
      row.accel_gain = out.diag.load.accel_gain;
      result.trace.push_back(row);
    }
  }

  result.simulated_s = static_cast<double>(sc.duration_ns) * 1e-9;
  result.scores = scorer.finish();
  result.checks = scenario::evaluate_checks(sc, result.scores);
  result.frames_rejected_by_car = car.counters().frames_rejected;
  result.frames_rejected_by_controller = rx.counters().rejected;
  result.frames_refused_by_encoder = tx.counters().refused;
  result.player_encode_errors = player.encode_errors();
  return result;
}

}  // namespace ulc::runner
