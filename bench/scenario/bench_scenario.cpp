// Speed of the controllers' step and of the closed-loop scenario suite.
//
//   cmake --preset release && cmake --build --preset release --target bench_scenario
//   ./build/release/bench/scenario/bench_scenario      (from any directory: the parameter files
//                                                       come from apps/common/data_dir.hpp)
//
// BM_ScenarioSuite reports sim_s_per_wall_s: simulated seconds of the whole suite (every
// scenario in params/scenarios, one controller) per wall-clock second, traces off (the rate is
// taken over real time: UseRealTime). On a loaded machine read the CPU column too.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "apps/common/data_dir.hpp"
#include "apps/ulc_scenarios/closed_loop.hpp"
#include "ulc/baseline/twist_controller.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"
#include "ulc/scenario/load.hpp"
#include "ulc/scenario/player.hpp"
#include "ulc/scenario/score.hpp"

namespace {

constexpr std::int64_t kCycleNs = 20'000'000;

const std::string& params_dir() {
  static const std::string dir = ulc::apps::default_params_dir();
  return dir;
}

struct Params {
  ulc::params::VehicleParams vehicle = ulc::params::load_vehicle_file(params_dir() + "/pacifica.yaml");
  ulc::params::SimParams sim = ulc::params::load_sim_file(params_dir() + "/pacifica.yaml");
  ulc::params::ControllerParams controller =
      ulc::params::load_controller_file(params_dir() + "/controller.yaml");
};

const Params& params() {
  static const Params p;
  return p;
}

// Fresh inputs of a car cruising at 15 m/s in a gentle curve, every message just received.
// The modules report EN=0: a module reporting EN=1 that no frame of this ULC enabled is the
// sign of a second ULC (supervisor.hpp), which would refuse every axis, and the step measured
// would be the refusing one.
ulc::core::Inputs cruising() {
  ulc::core::Inputs in;
  in.command.msg.lin_vel_mps = 15.0;
  in.command.msg.yaw_cmd = 0.05;
  in.command.msg.steer = in.command.msg.pedals = in.command.msg.shift = true;
  in.command.age_s = 0.0;
  in.config.msg.lin_accel_mps2 = 1.5;
  in.config.age_s = 0.0;
  const double w = 15.0 / 0.365;
  in.wheel_speed.msg = {w, w, w, w};
  in.wheel_speed.age_s = 0.0;
  in.steering.msg.speed_kph = 54.0;
  in.steering.msg.angle_deg = 20.0;
  in.steering.age_s = 0.0;
  in.brake.age_s = in.throttle.age_s = 0.0;
  in.brake_info.age_s = in.throttle_info.age_s = 0.0;
  in.gear.msg.state = ulc::dbw::Gear::kDrive;
  in.gear.age_s = 0.0;
  return in;
}

void step_loop(benchmark::State& state, ulc::core::LatLonController& ctl) {
  ulc::core::Inputs in = cruising();
  std::int64_t now = 0;
  for (auto _ : state) {
    in.command.count++;
    benchmark::DoNotOptimize(ctl.step(in, now));
    now += kCycleNs;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CoreStep(benchmark::State& state) {
  ulc::core::Controller ctl(params().vehicle, params().controller);
  step_loop(state, ctl);
}
BENCHMARK(BM_CoreStep);

void BM_BaselineStep(benchmark::State& state) {
  ulc::baseline::TwistController ctl(params().vehicle);
  step_loop(state, ctl);
}
BENCHMARK(BM_BaselineStep);

// One 20 ms cycle of the player: the frames due (0x076 every cycle, 0x077 every tenth).
void BM_PlayerCycle(benchmark::State& state) {
  const ulc::scenario::Scenario sc = ulc::scenario::load_scenario_file(params_dir() + "/scenarios/demo_drive.yaml");
  ulc::scenario::Player player(sc);
  ulc::scenario::PlayedFrame f;
  std::int64_t t = 0;
  for (auto _ : state) {
    while (player.next_frame(t, f)) benchmark::DoNotOptimize(f);
    t += kCycleNs;
    if (t >= sc.duration_ns) {
      player.reset();
      t = 0;
    }
  }
}
BENCHMARK(BM_PlayerCycle);

void run_suite(benchmark::State& state, bool ulc) {
  ulc::runner::RunSetup setup;
  setup.vehicle = params().vehicle;
  setup.sim = params().sim;
  setup.score.lin_accel_table = params().controller.defaults.lin_accel;
  setup.keep_trace = false;
  std::vector<ulc::scenario::Scenario> suite;
  for (const std::string& n : ulc::scenario::list_scenarios(params_dir() + "/scenarios")) {
    suite.push_back(ulc::scenario::load_scenario_file(params_dir() + "/scenarios/" + n + ".yaml"));
  }
  std::unique_ptr<ulc::core::LatLonController> ctl;
  if (ulc) {
    ctl = std::make_unique<ulc::core::Controller>(params().vehicle, params().controller);
  } else {
    ctl = std::make_unique<ulc::baseline::TwistController>(params().vehicle);
  }
  double simulated_s = 0.0;
  for (auto _ : state) {
    for (const ulc::scenario::Scenario& sc : suite) {
      simulated_s += ulc::runner::run_closed_loop(sc, *ctl, setup).simulated_s;
    }
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["scenarios"] = static_cast<double>(suite.size());
}

void BM_ScenarioSuiteUlc(benchmark::State& state) { run_suite(state, true); }
BENCHMARK(BM_ScenarioSuiteUlc)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

void BM_ScenarioSuiteBaseline(benchmark::State& state) { run_suite(state, false); }
BENCHMARK(BM_ScenarioSuiteBaseline)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
