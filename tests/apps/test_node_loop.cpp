// run_loop in real time on the SocketCAN transport (over a socketpair, as tests/can_io does: this
// kernel has no CAN): the loop wakes once per cycle and drains the socket at the deadline, and
// the frames reach the step with ages from their kernel receive times, not from the drain.

#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "apps/ulc_node/deadline_loop.hpp"
#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/ulc_node.hpp"
#include "can_io/socketcan.hpp"

namespace ulc::node {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class RecordingController final : public core::LatLonController {
 public:
  const core::Outputs& step(const core::Inputs& in, std::int64_t) noexcept override {
    seen.push_back(in);
    return none;
  }
  void reset() noexcept override {}
  const char* name() const noexcept override { return "recording"; }
  core::Outputs none;
  std::vector<core::Inputs> seen;
};

struct PairRig {
  int bus = -1;  // the far end: "the CAN bus"
  std::unique_ptr<can_io::SocketCanTransport> transport;
  PairRig() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0, fds) != 0) throw std::runtime_error("socketpair");
    can_io::enable_receive_metadata(fds[0], "pair", can_io::kReceiveBufferBytes);
    transport = std::make_unique<can_io::SocketCanTransport>(fds[0], "pair", can_io::SocketCanOptions{});
    bus = fds[1];
  }
  ~PairRig() { ::close(bus); }
  PairRig(const PairRig&) = delete;
  PairRig& operator=(const PairRig&) = delete;
  void put(const CanFrame& f) const {
    const can_frame raw = can_io::to_can_frame(f);
    ASSERT_EQ(::send(bus, &raw, sizeof raw, MSG_DONTWAIT), static_cast<ssize_t>(sizeof raw));
  }
};

TEST(RunLoop, FramesDrainedAtTheDeadlineKeepTheirKernelReceiveTimes) {
  PairRig rig;
  RecordingController controller;
  UlcNode node(*rig.transport, controller, nullptr, nullptr);
  ShutdownSignals signals;
  dbw::SteeringReport st;
  st.angle_deg = 3.0;
  CanFrame f;
  ASSERT_TRUE(dbw::encode(st, f).ok());
  rig.put(f);  // stamped by the kernel now
  const std::int64_t sent_by = monotonic_now_ns();
  LoopOptions options;
  options.first_deadline_ns = sent_by + 15 * kMs;
  options.duration_ns = 1;  // one cycle, then one letting go
  options.release_cycles = 1;
  run_loop(node, signals, nullptr, nullptr, nullptr, options);
  ASSERT_EQ(controller.seen.size(), 2U);
  // Drained at the deadline, 15 ms after it arrived: the age is the kernel's, at least 15 ms
  // (a stamp taken at the drain would give about 0).
  EXPECT_GE(controller.seen[0].steering.age_s, 0.015);
  EXPECT_DOUBLE_EQ(controller.seen[0].steering.msg.angle_deg, 3.0);
  EXPECT_EQ(node.bus_counts().rx_dropped, 0U);
}

TEST(RunLoop, FramesArrivingBetweenDeadlinesDoNotWakeTheLoop) {
  PairRig rig;
  RecordingController controller;
  UlcNode node(*rig.transport, controller, nullptr, nullptr);
  ShutdownSignals signals;
  CanFrame f;
  ASSERT_TRUE(dbw::encode(dbw::SteeringReport{}, f).ok());
  // A frame every millisecond from another thread during three cycles.
  std::atomic<bool> stop{false};
  std::thread feeder([&] {
    std::int64_t t = monotonic_now_ns();
    while (!stop.load()) {
      t += kMs;
      wait_until(t, nullptr, 0);
      rig.put(f);
    }
  });
  rusage before{};
  getrusage(RUSAGE_THREAD, &before);
  LoopOptions options;
  options.first_deadline_ns = monotonic_now_ns() + 20 * kMs;
  options.duration_ns = 40 * kMs;  // cycles at 0, 20, 40 ms, then one letting go
  options.release_cycles = 1;
  run_loop(node, signals, nullptr, nullptr, nullptr, options);
  rusage after{};
  getrusage(RUSAGE_THREAD, &after);
  stop = true;
  feeder.join();
  ASSERT_EQ(controller.seen.size(), 3U);
  // One sleep per cycle (one clock_nanosleep to the deadline): at most two voluntary
  // switches per cycle, where waking on the socket would give one per frame (about 60).
  EXPECT_LE(after.ru_nvcsw - before.ru_nvcsw, 2 * 3 + 2);
  EXPECT_GE(node.bus_counts().frames_received, 10U);
}

TEST(RunLoop, ASignalDuringTheSleepStartsTheShutdownWithTheNextCycle) {
  PairRig rig;
  RecordingController controller;
  UlcNode node(*rig.transport, controller, nullptr, nullptr);
  ShutdownSignals signals;
  const pthread_t loop_thread = pthread_self();
  LoopOptions options;
  options.first_deadline_ns = monotonic_now_ns() + 20 * kMs;
  std::thread sender([&] {
    struct timespec ms30 {0, 30'000'000};
    nanosleep(&ms30, nullptr);  // in the sleep between the cycles at 20 and 40 ms
    pthread_kill(loop_thread, SIGINT);
  });
  options.duration_ns = 0;  // only a signal ends the run
  options.release_cycles = 2;
  const LoopOutcome out = run_loop(node, signals, nullptr, nullptr, nullptr, options);
  sender.join();
  EXPECT_EQ(out.signal, SIGINT);
  // The cycle at 20 ms before the signal (sent at 30 ms), then the two of letting go.
  EXPECT_GE(controller.seen.size(), 3U);
}

}  // namespace
}  // namespace ulc::node
