// Cost of simulating the Pacifica: one simulated second (1000 steps of 1 ms, every report
// encoded, 50 Hz steering and throttle commands decoded) per iteration. Real-time factor =
// 1 s / time per iteration.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>

#include "ulc/dbw/codec.hpp"
#include "ulc/params/load.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace {

using ulc::TimedFrame;
using ulc::sim::FrameSink;
using ulc::sim::VirtualPacifica;

constexpr std::int64_t kMs = 1'000'000;

class CountingSink : public FrameSink {
 public:
  void push(const TimedFrame& f) override {
    last_ = f;
    ++n_;
  }
  std::size_t n_ = 0;
  TimedFrame last_;
};

void BM_SimulatedSecond(benchmark::State& state) {
  const std::string file = std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml";
  VirtualPacifica car(ulc::params::load_vehicle_file(file), ulc::params::load_sim_file(file), 1);
  car.reset(ulc::sim::InitialState{0, 0, 0, 15.0, 0.0, ulc::dbw::Gear::kDrive});
  CountingSink sink;
  ulc::dbw::SteeringCmd steer;
  steer.en = true;
  ulc::dbw::ThrottleCmd throttle;
  throttle.en = true;
  throttle.cmd_type = ulc::dbw::ThrottleCmdType::kPercent;
  throttle.pcmd = 0.2;
  std::uint8_t count = 0;
  for (auto _ : state) {
    for (int k = 0; k < 50; ++k) {
      const std::int64_t t = car.now_ns();
      steer.scmd = 30.0 * std::sin(1e-9 * static_cast<double>(t));
      steer.count = throttle.count = count++;
      TimedFrame f;
      f.t_ns = t;
      if (!ulc::dbw::encode(steer, f.frame).ok()) state.SkipWithError("encode");
      car.receive(f);
      if (!ulc::dbw::encode(throttle, f.frame).ok()) state.SkipWithError("encode");
      car.receive(f);
      car.advance_to(t + 20 * kMs, sink);
    }
  }
  benchmark::DoNotOptimize(sink.last_);
  state.counters["frames_per_sim_s"] =
      static_cast<double>(sink.n_) / static_cast<double>(state.iterations());
  state.SetLabel("one simulated second per iteration");
}
BENCHMARK(BM_SimulatedSecond)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
