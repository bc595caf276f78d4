// ulc_node benchmarks (Google Benchmark; not part of the test run).
//
//   BM_NodeCycle  one full node cycle at full bus load: drain the 90 frames a 500 kbit/s bus
//                 carries in 20 ms (the car's reports at their rates, the stack's 0x076/0x077,
//                 other ECUs' traffic), decode what the controller reads, step the real
//                 controller, encode and send. Manual time: the node's work only.
//   BM_LoadRun    the node loop (run_loop, real time, CLOCK_MONOTONIC) for 60 s while another
//                 thread feeds the same traffic at 4,500 frames/s in 1 ms batches: CPU share of
//                 the node thread, dropped frames, loop-period jitter, receive-to-transmit
//                 latency (newest 0x076 received -> the cycle's frames sent).
// Both run on the in-process virtual bus (this machine's kernel has no CAN); no telemetry
// publisher and no record, so they measure the node itself.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "apps/ulc_node/deadline_loop.hpp"
#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/node_params.hpp"
#include "apps/ulc_node/ulc_node.hpp"
#include "can_io/virtual_bus.hpp"
#include "ulc/core/controller.hpp"

namespace {

using namespace ulc;
using namespace ulc::node;

constexpr std::int64_t kMs = 1'000'000;
constexpr int kFramesPer20Ms = 90;  // 4,500 frames/s

template <class Msg>
CanFrame enc(const Msg& m) {
  CanFrame f;
  if (!dbw::encode(m, f).ok()) std::abort();
  return f;
}

/// 20 ms of bus traffic, slot k = the frames of millisecond k (0..19).
std::vector<std::vector<CanFrame>> traffic_20ms() {
  std::vector<std::vector<CanFrame>> ms(20);
  dbw::UlcCmd cmd;
  cmd.lin_vel_mps = 10.0;
  cmd.yaw_cmd = 0.05;
  cmd.steer = cmd.pedals = true;
  dbw::UlcCfg cfg;
  cfg.lin_accel_mps2 = 1.5;
  cfg.lin_decel_mps2 = 1.5;
  dbw::SteeringReport st;
  st.angle_deg = 12.0;
  st.speed_kph = 36.0;
  st.en = true;
  dbw::WheelSpeedReport ws;
  ws.fl_radps = ws.fr_radps = ws.rl_radps = ws.rr_radps = 27.4;
  dbw::BrakeReport br;
  br.enabled = true;
  dbw::ThrottleReport th;
  th.enabled = true;
  dbw::GearReport gr;
  gr.state = dbw::Gear::kDrive;
  gr.ready = true;
  dbw::BrakeInfoReport bi;
  dbw::ThrottleInfoReport ti;
  ms[0].push_back(enc(cmd));
  ms[0].push_back(enc(cfg));  // every 200 ms on the car; every window here (a little more load)
  ms[1].push_back(enc(st));
  ms[2].push_back(enc(ws));
  ms[12].push_back(enc(ws));
  ms[3].push_back(enc(br));
  ms[4].push_back(enc(ti));
  ms[14].push_back(enc(ti));
  ms[5].push_back(enc(th));
  ms[7].push_back(enc(gr));
  ms[11].push_back(enc(bi));
  int n = 0;
  for (const auto& v : ms) n += static_cast<int>(v.size());
  // Other ECUs fill the bus: 8-byte frames on ids the ULC does not read.
  for (int i = 0; n < kFramesPer20Ms; ++i, ++n) {
    CanFrame f;
    f.id = 0x100 + static_cast<std::uint32_t>((i * 37) % 0x600);
    f.len = 8;
    for (int b = 0; b < 8; ++b) f.data[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(i + b);
    ms[static_cast<std::size_t>(i % 20)].push_back(f);
  }
  return ms;
}

NodeParams params() { return load_node_params(ULC_SOURCE_DIR "/params", false); }

void BM_NodeCycle(benchmark::State& state) {
  const NodeParams p = params();
  core::Controller controller(p.vehicle, p.controller);
  std::int64_t now = 0;
  can_io::VirtualBus bus([&now] { return now; });
  auto& feeder = bus.attach("car");
  auto& node_ep = bus.attach("vcan0");
  UlcNode node(node_ep, controller, nullptr, nullptr);
  LoopTiming timing(kCyclePeriodNs);
  const auto traffic = traffic_20ms();
  std::vector<TimedFrame> sink(64);
  for (auto _ : state) {
    for (std::size_t k = 0; k < traffic.size(); ++k) {
      now += kMs;
      for (const CanFrame& f : traffic[k]) feeder.send(f);
    }
    const std::int64_t t0 = monotonic_now_ns();
    node.drain();
    timing.begin(now, now);
    node.cycle(now, timing);
    const std::int64_t t1 = monotonic_now_ns();
    timing.end(t1 - t0, 0);
    state.SetIterationTime(static_cast<double>(t1 - t0) * 1e-9);
    while (feeder.receive(sink.data(), sink.size()) == sink.size()) {
    }
  }
  state.counters["frames_per_cycle"] = static_cast<double>(kFramesPer20Ms);
  state.counters["rejected"] = static_cast<double>(node.bus_counts().frames_rejected);
}
BENCHMARK(BM_NodeCycle)->UseManualTime()->Unit(benchmark::kMicrosecond);

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Receive-to-transmit latency: the newest 0x076's receive time to the end of the cycle's sends.
class LatencyObserver final : public CycleObserver {
 public:
  void after_cycle(std::int64_t now_ns, const UlcNode& node, bool) override {
    const double age_s = node.inputs().command.age_s;
    if (!std::isfinite(age_s)) return;
    const std::int64_t received = now_ns - static_cast<std::int64_t>(age_s * 1e9);
    latency_ns.push_back(monotonic_now_ns() - received);
  }
  std::vector<std::int64_t> latency_ns;
};

double quantile_us(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return static_cast<double>(v[std::min(i, v.size() - 1)]) / 1000.0;
}

void BM_LoadRun(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  const NodeParams p = params();
  for (auto _ : state) {
    core::Controller controller(p.vehicle, p.controller);
    can_io::VirtualBus bus(monotonic_now_ns);
    auto& feeder = bus.attach("car");
    auto& node_ep = bus.attach("vcan0", can_io::VirtualEndpointOptions{1024, {}});
    UlcNode node(node_ep, controller, nullptr, nullptr);
    ShutdownSignals signals;
    LatencyObserver latency;
    latency.latency_ns.reserve(static_cast<std::size_t>(seconds * 60));

    const auto traffic = traffic_20ms();
    std::atomic<bool> stop{false};
    std::thread feed([&] {
      std::int64_t t = monotonic_now_ns();
      std::size_t k = 0;
      std::vector<TimedFrame> sink(64);
      while (!stop.load(std::memory_order_relaxed)) {
        t += kMs;
        wait_until(t, nullptr, 0);
        for (const CanFrame& f : traffic[k]) feeder.send(f);
        k = (k + 1) % traffic.size();
        while (feeder.receive(sink.data(), sink.size()) == sink.size()) {
        }
      }
    });

    LoopOptions options;
    options.first_deadline_ns = monotonic_now_ns() + kCyclePeriodNs;
    options.duration_ns = static_cast<std::int64_t>(seconds * 1e9);
    options.release_cycles = p.controller.supervisor.release_cycles;
    const std::int64_t cpu0 = thread_cpu_ns();
    const LoopOutcome out = run_loop(node, signals, nullptr, nullptr, &latency, options);
    const std::int64_t cpu = thread_cpu_ns() - cpu0;
    stop = true;
    feed.join();

    const BusCounts b = node.bus_counts();
    state.counters["cpu_share_pct"] = 100.0 * static_cast<double>(cpu) * 1e-9 / out.wall_s;
    state.counters["frames_rx"] = static_cast<double>(b.frames_received);
    state.counters["rx_per_s"] = static_cast<double>(b.frames_received) / out.wall_s;
    state.counters["dropped"] = static_cast<double>(b.rx_dropped);
    state.counters["overruns"] = static_cast<double>(out.timing.overruns);
    state.counters["jitter_p50_us"] = static_cast<double>(out.timing.period_jitter.p50_ns) / 1e3;
    state.counters["jitter_p99_us"] = static_cast<double>(out.timing.period_jitter.p99_ns) / 1e3;
    state.counters["jitter_max_us"] = static_cast<double>(out.timing.period_jitter.max_ns) / 1e3;
    state.counters["cycle_p99_us"] = static_cast<double>(out.timing.cycle.p99_ns) / 1e3;
    state.counters["rx_tx_p50_us"] = quantile_us(latency.latency_ns, 0.50);
    state.counters["rx_tx_p99_us"] = quantile_us(latency.latency_ns, 0.99);
    state.counters["rx_tx_max_us"] = quantile_us(latency.latency_ns, 1.0);
  }
}
BENCHMARK(BM_LoadRun)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
