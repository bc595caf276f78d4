#pragma once
// One scenario, one controller, the virtual Pacifica, in simulated time.
//
// Wiring (what is on the one bus, who hears it):
//   scenario player  --0x076/0x077-->  [stack link faults]  --> controller (bridge InputAssembler)
//   scenario player  --foreign 0x064/0x060/0x062-->  car, and controller (preemption)
//   controller (bridge OutputEncoder)  --0x064/0x060/0x062/0x066-->  car (car link faults),
//                                      and the player (its foreign senders' COUNT, observe())
//   car reports 0x061..0x07F  -->  controller
// A controller never hears its own frames (as on SocketCAN and the virtual bus).
//
// Each 20 ms cycle at time t, in this order:
//   1. event edges due at or before t: the car is advanced to each edge's time, then the edge is
//      applied (the grade; everything else was programmed into the simulator in advance);
//   2. the player's frames due at or before t go out (stack frames through the stack link);
//   3. the car advances to t; its reports go to the controller;
//   4. the controller steps at t on the bridge's Inputs; its frames go to the car stamped t;
//   5. the simulator's truth at t and the controller's frames of this cycle are scored.
// Deterministic: the simulator is seeded, nothing reads a clock.

#include <cstdint>
#include <string>
#include <vector>

#include "ulc/core/lat_lon_controller.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"
#include "ulc/scenario/scenario.hpp"
#include "ulc/scenario/score.hpp"

namespace ulc::runner {

inline constexpr std::int64_t kCycleNs = 20'000'000;

struct RunSetup {
  params::VehicleParams vehicle;
  params::SimParams sim;
  scenario::ScoreParams score;
  std::uint64_t seed = 1;
  bool keep_trace = true;  ///< fill RunResult::trace (one row per cycle)
};

/// One cycle for the CSV traces and plots.
struct TraceRow {
  scenario::Sample sample;        ///< the truth and the controller's frames
  scenario::Reference reference;  ///< ideal references and scoring flags
  dbw::UlcReport report;          ///< what the controller reported (0x078)
  double steering_cmd_deg = 0.0;  ///< SCMD it sent (0 when it sent none)
  double throttle_cmd = 0.0;      ///< throttle fraction it sent
  double brake_cmd_nm = 0.0;      ///< brake torque it sent
  dbw::Gear gear = dbw::Gear::kNone;  ///< true gear
  // The controller's own diagnostics (core::Diagnostics), for tuning; never scored. In the CSV
  // the two enums are their numeric values (core/io.hpp).
  core::LooseReason loose_reason = core::LooseReason::kNone;
  core::LonState lon_state = core::LonState::kInactive;
  double accel_feedback_mps2 = 0.0;  ///< kp e + I
  double integrator_mps2 = 0.0;
  double grade_accel_mps2 = 0.0;     ///< its grade estimate, g sin(theta)
  double accel_gain = 1.0;           ///< its acceleration gain k = m / m_t (LoadEstimator)
};

struct RunResult {
  std::string scenario;
  std::string description;
  std::string controller;
  bool fail_safe = false;  ///< Scenario::fail_safe: judged by its checks, not by the ratios
  double simulated_s = 0.0;
  scenario::Scores scores;
  std::vector<scenario::CheckResult> checks;
  std::vector<TraceRow> trace;
  // Plumbing counters: all should stay 0; the runner reports them.
  std::uint64_t frames_rejected_by_car = 0;         ///< malformed frames the car refused
  std::uint64_t frames_rejected_by_controller = 0;  ///< frames the bridge could not decode
  std::uint64_t frames_refused_by_encoder = 0;      ///< controller outputs the codec refused
  std::uint32_t player_encode_errors = 0;

  bool checks_pass() const;
};

/// Runs the scenario to its end. Throws std::invalid_argument for a scenario the simulator
/// cannot play (e.g. a moving start in Park).
RunResult run_closed_loop(const scenario::Scenario& sc, core::LatLonController& controller,
                          const RunSetup& setup);

}  // namespace ulc::runner
