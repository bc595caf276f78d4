// ulc_node benchmarks (Google Benchmark; not part of the test run).
//
//   BM_NodeCycle  one full node cycle at full bus load: drain the 90 frames a 500 kbit/s bus
//                 carries in 20 ms (the car's reports at their rates, the stack's 0x076/0x077,
//                 other ECUs' traffic), decode what the controller reads, step the real
//                 controller, encode and send. Manual time: the node's work only.
//   BM_SleepFloor the platform's floor: a bare clock_nanosleep loop on the same 20 ms grid
//                 (CPU per wake-up, wake-up lateness), to read BM_LoadRun against.
//   BM_IoFloor    the node's I/O alone on BM_LoadRun's bus 2: the same loop, then at every
//                 deadline the node's receive (recvmmsg until drained) and its 4 frames in one
//                 sendmmsg, nothing decoded or stepped: the wake-up plus the kernel's work.
//   BM_LoadRun    the node loop (run_loop, real time, CLOCK_MONOTONIC) for N s while another
//                 thread feeds the same traffic at 4,505 frames/s (a full 500 kbit/s bus of
//                 8-byte frames) in 1 ms batches: CPU share and voluntary context switches
//                 (wake-ups) per second of the node thread, frames it dequeued, dropped frames,
//                 loop-period jitter, latency from the cycle's deadline to the end of its sends,
//                 and from the newest 0x076's receive to the end of the sends, wake-up lateness
//                 (cyclictest's latency, to compare with the platform's floor), CPU per cycle and
//                 the kernel's share of it (getrusage), frames sent per cycle. Under SCHED_FIFO
//                 the feeder runs one priority below the node. Args: seconds, bus:
//                   0  the in-process virtual bus (its filter passes only the ids the node reads);
//                   1  the SocketCAN transport over an AF_UNIX datagram socketpair, which carries
//                      struct can_frame datagrams with SO_TIMESTAMPNS as a raw CAN socket does
//                      (the node's real receive path, recvmmsg included), with no kernel filter:
//                      the node reads all 4,505 frames/s and filters them itself (a worst case);
//                   2  the same socketpair with the kernel filter a raw CAN socket has: a classic
//                      BPF socket filter with CAN_RAW_FILTER's rule built from the node's
//                      kernel_filters(), so frames on other ids are dropped by the kernel on the
//                      sending side and never queued to the node, as on the car.
//                 The feeder's send buffer is the node's receive buffer (kReceiveBufferBytes): an
//                 AF_UNIX datagram is charged to its sender, so a full socket refuses the feeder
//                 (counted in "dropped" with the node's own SO_RXQ_OVFL count) where a CAN socket
//                 would drop the frame.
// This machine's kernel has no CAN; no telemetry publisher and no record, so they measure the
// node itself. Options of this program besides Google Benchmark's: --lock-memory (mlockall
// before the runs, as ulc_node --lock-memory; for the SCHED_FIFO run under chrt).

#include <benchmark/benchmark.h>
#include <linux/filter.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "apps/ulc_node/deadline_loop.hpp"
#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/node_params.hpp"
#include "apps/ulc_node/realtime.hpp"
#include "apps/ulc_node/ulc_node.hpp"
#include "can_io/socketcan.hpp"
#include "can_io/virtual_bus.hpp"
#include "ulc/core/controller.hpp"

namespace {

using namespace ulc;
using namespace ulc::node;

constexpr std::int64_t kMs = 1'000'000;
constexpr int kFramesPer20Ms = 90;  // 4,500 frames/s; the load run adds one per 200 ms: 4,505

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
  // The modules report EN=0: a module enabled by nothing on the bus is the sign of another ULC
  // (core/supervisor.hpp), which would keep this one from engaging. Engaged, the node sends what
  // it sends while driving: 0x064, 0x060, 0x062 and 0x078 every cycle.
  dbw::SteeringReport st;
  st.angle_deg = 12.0;
  st.speed_kph = 36.0;
  dbw::WheelSpeedReport ws;
  ws.fl_radps = ws.fr_radps = ws.rl_radps = ws.rr_radps = 27.4;
  dbw::BrakeReport br;
  dbw::ThrottleReport th;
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
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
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

// Latency to the end of the cycle's sends: from the cycle's deadline (on the 20 ms grid from the
// first deadline), and from the newest 0x076's receive time.
class LatencyObserver final : public CycleObserver {
 public:
  explicit LatencyObserver(std::int64_t first_deadline_ns) : first_ns_(first_deadline_ns) {}
  void after_cycle(std::int64_t now_ns, const UlcNode& node, bool) override {
    const std::int64_t sent = monotonic_now_ns();
    const std::int64_t deadline =
        first_ns_ + (now_ns - first_ns_) / kCyclePeriodNs * kCyclePeriodNs;
    deadline_ns.push_back(sent - deadline);
    const double age_s = node.inputs().command.age_s;
    if (!std::isfinite(age_s)) return;
    const std::int64_t received = now_ns - static_cast<std::int64_t>(age_s * 1e9);
    latency_ns.push_back(sent - received);
  }
  std::vector<std::int64_t> latency_ns;
  std::vector<std::int64_t> deadline_ns;

 private:
  std::int64_t first_ns_;
};

double quantile_us(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return static_cast<double>(v[std::min(i, v.size() - 1)]) / 1000.0;
}

/// The counters NAME_p50_us, NAME_p99_us and NAME_max_us of a loop-timing distribution.
void put_quantiles_us(benchmark::State& state, const std::string& name, const Quantiles& q) {
  state.counters[name + "_p50_us"] = static_cast<double>(q.p50_ns) / 1e3;
  state.counters[name + "_p99_us"] = static_cast<double>(q.p99_ns) / 1e3;
  state.counters[name + "_max_us"] = static_cast<double>(q.max_ns) / 1e3;
}

struct ThreadUsage {
  std::int64_t cpu_ns;
  std::int64_t user_ns;    ///< getrusage's split of cpu_ns (tick-sampled, scaled to the total)
  std::int64_t system_ns;
  long voluntary_switches;
  long involuntary_switches;
};

std::int64_t to_ns(const timeval& tv) {
  return static_cast<std::int64_t>(tv.tv_sec) * 1'000'000'000 + static_cast<std::int64_t>(tv.tv_usec) * 1000;
}

ThreadUsage thread_usage() {
  rusage ru{};
  getrusage(RUSAGE_THREAD, &ru);
  return {thread_cpu_ns(), to_ns(ru.ru_utime), to_ns(ru.ru_stime), ru.ru_nvcsw, ru.ru_nivcsw};
}

/// The counters of a loop that slept to `cycles` deadlines of kCyclePeriodNs between u0 and u1:
/// cycles, cpu_share_pct, cpu_per_cycle_us and wakeups_per_s. Returns the loop's wall time, s.
double put_floor_usage(benchmark::State& state, std::int64_t cycles, const ThreadUsage& u0,
                       const ThreadUsage& u1) {
  const double wall_s = static_cast<double>(cycles) * static_cast<double>(kCyclePeriodNs) * 1e-9;
  const double cpu_s = static_cast<double>(u1.cpu_ns - u0.cpu_ns) * 1e-9;
  state.counters["cycles"] = static_cast<double>(cycles);
  state.counters["cpu_share_pct"] = 100.0 * cpu_s / wall_s;
  state.counters["cpu_per_cycle_us"] = cpu_s * 1e6 / static_cast<double>(cycles);
  state.counters["wakeups_per_s"] =
      static_cast<double>(u1.voluntary_switches - u0.voluntary_switches) / wall_s;
  return wall_s;
}

/// Under SCHED_FIFO (the bench run under chrt) the feeder runs one priority below the node: the
/// bus's frames arrive on the car by interrupt, never by a task the node's wake-up must wait for
/// at its own priority. Returns the feeder's policy priority (0: normal scheduling).
int lower_feeder_priority() {
  int policy = 0;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) != 0 || policy != SCHED_FIFO) return 0;
  param.sched_priority = std::max(param.sched_priority - 1, sched_get_priority_min(SCHED_FIFO));
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) != 0) std::abort();
  return param.sched_priority;
}

// CAN_RAW_FILTER's rule as a classic BPF socket filter, for the socketpair stand-in: a datagram
// (one struct can_frame) passes when its can_id matches one (id, mask) of `filters`, as the kernel
// matches (received & mask) == (id & mask), or when it is an error frame (CAN_RAW_ERR_FILTER all
// classes, the transport's default); otherwise the kernel drops it before it is queued. BPF loads
// words in network byte order, so the constants are byte-swapped (bswap distributes over AND).
std::vector<sock_filter> can_raw_filter_program(const std::vector<can_filter>& filters) {
  const auto swap = [](std::uint32_t v) { return __builtin_bswap32(v); };
  const auto load_id = sock_filter BPF_STMT(BPF_LD | BPF_W | BPF_ABS, 0);
  std::vector<sock_filter> prog;
  // [0] load, [1] error frame -> accept, then 3 per filter, then drop, accept.
  const std::size_t accept = 2 + 3 * filters.size() + 1;
  const auto to_accept = [&](std::size_t at) {
    const std::size_t jump = accept - (at + 1);
    if (jump > 255) std::abort();  // BPF's 8-bit jump; the node's filter has a dozen ids
    return static_cast<std::uint8_t>(jump);
  };
  prog.push_back(load_id);
  prog.push_back(sock_filter BPF_JUMP(BPF_JMP | BPF_JSET | BPF_K, swap(CAN_ERR_FLAG), to_accept(1), 0));
  for (const can_filter& f : filters) {
    prog.push_back(load_id);
    prog.push_back(sock_filter BPF_STMT(BPF_ALU | BPF_AND | BPF_K, swap(f.can_mask)));
    prog.push_back(sock_filter BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, swap(f.can_id & f.can_mask),
                                        to_accept(prog.size()), 0));
  }
  prog.push_back(sock_filter BPF_STMT(BPF_RET | BPF_K, 0));           // drop
  prog.push_back(sock_filter BPF_STMT(BPF_RET | BPF_K, 0xFFFFFFFFu));  // accept, whole datagram
  return prog;
}

/// Attaches that program for `filters` to fd (the kernel keeps its own copy).
void attach_can_raw_filter(int fd, const std::vector<can_filter>& filters) {
  std::vector<sock_filter> prog = can_raw_filter_program(filters);
  const sock_fprog fprog{static_cast<unsigned short>(prog.size()), prog.data()};
  if (::setsockopt(fd, SOL_SOCKET, SO_ATTACH_FILTER, &fprog, sizeof fprog) != 0) {
    std::perror("bench_node: setsockopt(SO_ATTACH_FILTER)");
    std::abort();
  }
}

/// The far end of the node's bus, for the feeder thread.
class FeedEnd {
 public:
  virtual ~FeedEnd() = default;
  virtual void send(const CanFrame& f) = 0;
  virtual void discard_received() = 0;  ///< what the node sent
  virtual std::uint64_t refused() const { return 0; }  ///< sends the node's full socket refused
};

class VirtualFeed final : public FeedEnd {
 public:
  explicit VirtualFeed(can_io::Transport& ep) : ep_(ep) {}
  void send(const CanFrame& f) override { ep_.send(f); }
  void discard_received() override {
    while (ep_.receive(sink_.data(), sink_.size()) == sink_.size()) {
    }
  }

 private:
  can_io::Transport& ep_;
  std::vector<TimedFrame> sink_ = std::vector<TimedFrame>(64);
};

class SocketpairFeed final : public FeedEnd {
 public:
  explicit SocketpairFeed(int fd) : fd_(fd) {}
  ~SocketpairFeed() override { ::close(fd_); }
  SocketpairFeed(const SocketpairFeed&) = delete;
  SocketpairFeed& operator=(const SocketpairFeed&) = delete;
  void send(const CanFrame& f) override {
    const can_frame raw = can_io::to_can_frame(f);
    if (::send(fd_, &raw, sizeof raw, MSG_DONTWAIT) != static_cast<ssize_t>(sizeof raw)) ++refused_;
  }
  void discard_received() override {
    can_frame raw{};
    while (::recv(fd_, &raw, sizeof raw, MSG_DONTWAIT) > 0) {
    }
  }
  std::uint64_t refused() const override { return refused_; }

 private:
  int fd_;
  std::uint64_t refused_ = 0;
};

/// The socketpair stand-in for the node's CAN socket (bench_node's buses 1 and 2): the node's end
/// as a SocketCanTransport (receive buffer, SO_TIMESTAMPNS, SO_RXQ_OVFL as on a CAN socket, the
/// node's id filter in user space), with the kernel filter a raw CAN socket has when
/// kernel_filter, and the feeder's end.
struct SocketpairBus {
  std::unique_ptr<can_io::Transport> node;
  std::unique_ptr<FeedEnd> feed;
};

SocketpairBus socketpair_bus(bool kernel_filter) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0, fds) != 0) std::abort();
  can_io::enable_receive_metadata(fds[0], "pair", can_io::kReceiveBufferBytes);
  // The feeder's datagrams are charged to its send buffer: as large as the node's receive
  // buffer, the pair holds what a CAN socket would before it drops.
  const int sndbuf = can_io::kReceiveBufferBytes / 2;  // the kernel doubles it
  if (::setsockopt(fds[1], SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf) != 0) std::abort();
  if (kernel_filter) attach_can_raw_filter(fds[0], controller_id_filter().kernel_filters());
  can_io::SocketCanOptions opt;
  opt.filter = controller_id_filter();  // the kernel's filter on a real socket
  return {std::make_unique<can_io::SocketCanTransport>(fds[0], "pair", opt),
          std::make_unique<SocketpairFeed>(fds[1])};
}

/// The feeder thread of the load runs: traffic_20ms() in 1 ms batches plus one more frame every
/// 200 ms (4,505 frames/s) to `end` until `stop`; what the node sent is discarded after each
/// batch. `fed` counts the frames sent, `priority` gets lower_feeder_priority()'s.
class Feeder {
 public:
  explicit Feeder(FeedEnd& end) : end_(end), thread_([this] { run(); }) {}
  ~Feeder() {
    stop_ = true;
    thread_.join();
  }
  Feeder(const Feeder&) = delete;
  Feeder& operator=(const Feeder&) = delete;
  std::uint64_t fed() const { return fed_.load(); }
  int priority() const { return priority_.load(); }

 private:
  void run() {
    priority_ = lower_feeder_priority();
    const auto traffic = traffic_20ms();
    CanFrame extra;  // the 4,505th frame of each second, one per 200 ms
    extra.id = 0x7F0;
    extra.len = 8;
    std::int64_t t = monotonic_now_ns();
    std::size_t k = 0;
    while (!stop_.load(std::memory_order_relaxed)) {
      t += kMs;
      wait_until(t, nullptr, 0);
      const auto& batch = traffic[k % traffic.size()];
      for (const CanFrame& f : batch) end_.send(f);
      std::uint64_t n = batch.size();
      if (k % 200 == 0) {
        end_.send(extra);
        ++n;
      }
      fed_.fetch_add(n, std::memory_order_relaxed);
      ++k;
      end_.discard_received();
    }
  }

  FeedEnd& end_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> fed_{0};
  std::atomic<int> priority_{0};
  std::thread thread_;  // last: started once the members it uses exist
};

void BM_LoadRun(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  const std::int64_t bus_kind = state.range(1);  // 0 virtual, 1 socketpair, 2 socketpair + filter
  const NodeParams p = params();
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    core::Controller controller(p.vehicle, p.controller);
    can_io::VirtualBus bus(monotonic_now_ns);
    SocketpairBus pair;
    can_io::Transport* node_bus = nullptr;
    std::unique_ptr<FeedEnd> virtual_feed;
    FeedEnd* feed_end = nullptr;
    if (bus_kind != 0) {
      pair = socketpair_bus(bus_kind == 2);
      node_bus = pair.node.get();
      feed_end = pair.feed.get();
    } else {
      auto& feeder = bus.attach("car");
      node_bus = &bus.attach("vcan0", can_io::VirtualEndpointOptions{1024, controller_id_filter()});
      virtual_feed = std::make_unique<VirtualFeed>(feeder);
      feed_end = virtual_feed.get();
    }
    UlcNode node(*node_bus, controller, nullptr, nullptr);
    ShutdownSignals signals;
    auto feed = std::make_unique<Feeder>(*feed_end);

    LoopOptions options;
    options.first_deadline_ns = monotonic_now_ns() + kCyclePeriodNs;
    options.duration_ns = static_cast<std::int64_t>(seconds * 1e9);
    options.release_cycles = p.controller.supervisor.release_cycles;
    LatencyObserver latency(options.first_deadline_ns);
    latency.latency_ns.reserve(static_cast<std::size_t>(seconds * 60));
    latency.deadline_ns.reserve(static_cast<std::size_t>(seconds * 60));
    const ThreadUsage u0 = thread_usage();
    const std::uint64_t fed0 = feed->fed();
    const LoopOutcome out = run_loop(node, signals, nullptr, nullptr, &latency, options);
    const ThreadUsage u1 = thread_usage();
    const std::uint64_t fed1 = feed->fed();
    const int feeder_priority = feed->priority();
    feed.reset();  // stops the feeder

    const BusCounts b = node.bus_counts();
    const can_io::TransportCounters& tc = node_bus->counters();
    const double cpu_s = static_cast<double>(u1.cpu_ns - u0.cpu_ns) * 1e-9;
    state.counters["cpu_share_pct"] = 100.0 * cpu_s / out.wall_s;
    const double ticks_s = static_cast<double>(u1.user_ns - u0.user_ns + u1.system_ns - u0.system_ns) * 1e-9;
    const double system_share =
        ticks_s > 0 ? static_cast<double>(u1.system_ns - u0.system_ns) * 1e-9 / ticks_s : 0.0;
    state.counters["system_share_pct"] = 100.0 * system_share;
    state.counters["cpu_per_cycle_us"] =
        out.timing.cycles > 0 ? cpu_s * 1e6 / static_cast<double>(out.timing.cycles) : 0.0;
    state.counters["tx_per_cycle"] =
        out.timing.cycles > 0 ? static_cast<double>(b.frames_sent) / static_cast<double>(out.timing.cycles) : 0.0;
    state.counters["feeder_priority"] = static_cast<double>(feeder_priority);
    state.counters["wakeups_per_s"] =
        static_cast<double>(u1.voluntary_switches - u0.voluntary_switches) / out.wall_s;
    state.counters["preempted_per_s"] =
        static_cast<double>(u1.involuntary_switches - u0.involuntary_switches) / out.wall_s;
    state.counters["frames_rx"] = static_cast<double>(b.frames_received);
    // Frames the node dequeued per second: what passed the kernel's filter (bus 2, and the
    // virtual bus's), or every frame (bus 1, then filtered in user space: rx_filtered).
    state.counters["node_read_per_s"] =
        static_cast<double>(tc.rx_frames + tc.rx_filtered) / out.wall_s;
    // Frames on the bus per second (the virtual bus's filter passes only the ids the node reads,
    // as the kernel's would; over the socketpair the node reads them all and filters itself).
    state.counters["bus_frames_per_s"] = static_cast<double>(fed1 - fed0) / out.wall_s;
    state.counters["dropped"] = static_cast<double>(b.rx_dropped + feed_end->refused());
    state.counters["cycles"] = static_cast<double>(out.timing.cycles);
    state.counters["overruns"] = static_cast<double>(out.timing.overruns);
    put_quantiles_us(state, "jitter", out.timing.period_jitter);
    // Wake-up lateness (the cycle's start minus its deadline): cyclictest's "latency".
    put_quantiles_us(state, "lateness", out.timing.lateness);
    state.counters["cycle_p99_us"] = static_cast<double>(out.timing.cycle.p99_ns) / 1e3;
    state.counters["deadline_tx_p50_us"] = quantile_us(latency.deadline_ns, 0.50);
    state.counters["deadline_tx_p99_us"] = quantile_us(latency.deadline_ns, 0.99);
    state.counters["deadline_tx_max_us"] = quantile_us(latency.deadline_ns, 1.0);
    state.counters["rx_tx_p50_us"] = quantile_us(latency.latency_ns, 0.50);
    state.counters["rx_tx_p99_us"] = quantile_us(latency.latency_ns, 0.99);
    state.counters["rx_tx_max_us"] = quantile_us(latency.latency_ns, 1.0);
  }
}
// The platform's floor under BM_LoadRun: a bare clock_nanosleep(TIMER_ABSTIME) loop on the same
// 20 ms grid for N s, nothing else: the CPU of one wake-up per cycle (thread CPU time) and how
// late the wake-ups come (lateness p50/p99/max, as BM_LoadRun's), on this machine, under the
// scheduling the program runs with. Arg: seconds.
void BM_SleepFloor(benchmark::State& state) {
  const auto seconds = state.range(0);
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    LoopTiming timing(kCyclePeriodNs);
    const std::int64_t first = monotonic_now_ns() + kCyclePeriodNs;
    const std::int64_t cycles = seconds * 1'000'000'000 / kCyclePeriodNs;
    const ThreadUsage u0 = thread_usage();
    for (std::int64_t k = 0; k < cycles; ++k) {
      const std::int64_t deadline = first + k * kCyclePeriodNs;
      const timespec ts{static_cast<time_t>(deadline / 1'000'000'000), static_cast<long>(deadline % 1'000'000'000)};
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
      }
      timing.begin(deadline, monotonic_now_ns());
      timing.end(0, 0);
    }
    const ThreadUsage u1 = thread_usage();
    const LoopTimingSummary t = timing.summary();
    put_floor_usage(state, cycles, u0, u1);
    put_quantiles_us(state, "lateness", t.lateness);
    state.counters["jitter_p99_us"] = static_cast<double>(t.period_jitter.p99_ns) / 1e3;
    state.counters["jitter_max_us"] = static_cast<double>(t.period_jitter.max_ns) / 1e3;
  }
}
// The node's input and output alone, over the bus of BM_LoadRun/bus:2 (the socketpair with the
// kernel filter, fed by the same thread at 4,505 frames/s): the bare loop of BM_SleepFloor plus,
// at every deadline, the node's receive (SocketCanTransport::receive until the socket is
// drained: recvmmsg, SO_TIMESTAMPNS and SO_RXQ_OVFL control messages, the user-space id filter)
// and the 4 frames it sends while engaged in one send_batch (sendmmsg), with no decode, step or
// encode. Read against BM_SleepFloor and BM_LoadRun/bus:2, it splits the node's CPU into the
// wake-up, the kernel's work on its frames, and the node's own work. Arg: seconds.
void BM_IoFloor(benchmark::State& state) {
  const auto seconds = state.range(0);
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    SocketpairBus pair = socketpair_bus(true);
    auto feed = std::make_unique<Feeder>(*pair.feed);
    std::array<TimedFrame, UlcNode::kRxBatch> rx{};
    std::array<CanFrame, 4> tx{};
    const std::array<std::uint32_t, 4> tx_ids{0x060, 0x062, 0x064, 0x078};
    for (std::size_t i = 0; i < tx.size(); ++i) {
      tx[i].id = tx_ids[i];
      tx[i].len = 8;
    }
    std::array<can_io::SendResult, 4> results{};
    const std::int64_t first = monotonic_now_ns() + kCyclePeriodNs;
    const std::int64_t cycles = seconds * 1'000'000'000 / kCyclePeriodNs;
    const ThreadUsage u0 = thread_usage();
    for (std::int64_t k = 0; k < cycles; ++k) {
      wait_until(first + k * kCyclePeriodNs, nullptr, 0);
      while (pair.node->receive(rx.data(), rx.size()) == rx.size()) {
      }
      pair.node->send_batch(tx.data(), tx.size(), results.data());
    }
    const ThreadUsage u1 = thread_usage();
    feed.reset();
    const can_io::TransportCounters& tc = pair.node->counters();
    const double wall_s = put_floor_usage(state, cycles, u0, u1);
    state.counters["node_read_per_s"] = static_cast<double>(tc.rx_frames + tc.rx_filtered) / wall_s;
    state.counters["tx_per_cycle"] = static_cast<double>(tc.tx_frames) / static_cast<double>(cycles);
    state.counters["dropped"] = static_cast<double>(tc.rx_dropped + pair.feed->refused());
  }
}
BENCHMARK(BM_IoFloor)->Arg(60)->Arg(2)->ArgName("s")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK(BM_SleepFloor)->Arg(60)->Arg(2)->ArgName("s")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// Args: seconds, bus (above). 60 s for the numbers, 2 s for scripts/bench.sh --quick.
BENCHMARK(BM_LoadRun)
    ->ArgsProduct({{60}, {0, 1, 2}})
    ->ArgNames({"s", "bus"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_LoadRun)
    ->ArgsProduct({{2}, {0, 1, 2}})
    ->ArgNames({"s", "bus"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // --lock-memory (ours, taken out before Google Benchmark reads the rest).
  int kept = 1;
  bool lock = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--lock-memory") == 0) {
      lock = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (lock) {
    const RealtimeResult r = lock_memory();
    (void)std::fprintf(stderr, "bench_node: %s\n", r.message.c_str());
    if (!r.applied) return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
