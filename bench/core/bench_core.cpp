// Google Benchmark of one Controller::step(): cruising with steering and pedals active (the
// common case), at standstill holding, and with everything timed out (the cheapest path).
// allocs_per_step counts the operator new calls made inside the timed loop (must be 0: the
// step is real-time safe).
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>

namespace {
std::atomic<std::uint64_t> g_allocations{0};

void* allocate(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

// As tests/core/test_no_alloc.cpp: every allocation of the process is counted.
void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"

namespace {

using ulc::core::Controller;
using ulc::core::Inputs;

Controller make() {
  const std::string root = ULC_SOURCE_DIR;
  return Controller(ulc::params::load_vehicle_file(root + "/params/pacifica.yaml"),
                    ulc::params::load_controller_file(root + "/params/controller.yaml"));
}

Inputs inputs(double speed_mps, double lin_vel_mps) {
  Inputs in;
  in.command.msg.lin_vel_mps = lin_vel_mps;
  in.command.msg.yaw_cmd = 0.05;
  in.command.msg.steer = true;
  in.command.msg.pedals = true;
  in.command.age_s = 0.005;
  in.config.age_s = 0.05;
  const double w = speed_mps / 0.365;
  in.wheel_speed.msg = {w, w, w, w};
  in.wheel_speed.age_s = 0.002;
  in.steering.msg.speed_kph = speed_mps * 3.6;
  in.steering.age_s = 0.01;
  in.brake_info.age_s = 0.01;
  in.throttle_info.age_s = 0.005;
  in.brake.age_s = 0.01;
  in.throttle.age_s = 0.01;
  in.gear.msg.state = ulc::dbw::Gear::kDrive;
  in.gear.age_s = 0.01;
  return in;
}

void run(benchmark::State& state, Inputs in) {
  Controller ulc = make();
  std::int64_t now = 1'000'000'000;
  std::uint64_t allocations = 0;
  for (auto _ : state) {
    ++in.command.count;
    now += 20'000'000;
    const std::uint64_t before = g_allocations.load(std::memory_order_relaxed);
    benchmark::DoNotOptimize(ulc.step(in, now));
    allocations += g_allocations.load(std::memory_order_relaxed) - before;
  }
  state.counters["allocs_per_step"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
}

void BM_StepCruising(benchmark::State& state) { run(state, inputs(20.0, 25.0)); }
void BM_StepHolding(benchmark::State& state) { run(state, inputs(0.0, 0.0)); }
void BM_StepTimedOut(benchmark::State& state) {
  Inputs in = inputs(20.0, 25.0);
  in.command.age_s = 1.0;
  run(state, in);
}

BENCHMARK(BM_StepCruising);
BENCHMARK(BM_StepHolding);
BENCHMARK(BM_StepTimedOut);

}  // namespace

BENCHMARK_MAIN();
