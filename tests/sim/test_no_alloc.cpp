// advance_to() and receive() allocate nothing: the real-time promise of ulc/sim, checked by
// counting every operator new of the process while a busy scenario runs. Its own executable,
// because it replaces the global allocation functions.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "harness.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_allocations{0};

void* allocate(std::size_t n) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary

/// Keeps the last frames in a fixed ring: a sink that does not allocate either.
class RingSink : public FrameSink {
 public:
  void push(const TimedFrame& f) override { ring_[n_++ % ring_.size()] = f; }
  std::size_t count() const { return n_; }

 private:
  std::array<TimedFrame, 256> ring_{};
  std::size_t n_ = 0;
};

TEST(RealTime, AdvanceAndReceiveDoNotAllocate) {
  VirtualPacifica car(vehicle_params(), sim_params(), 3);
  car.reset(InitialState{0, 0, 0, 8.0, 0.0, dbw::Gear::kDrive});
  car.driver().grab_wheel(2 * kSec, 5.0, 300 * kMs);
  car.driver().brake_pedal(4 * kSec, 0.3, 100 * kMs);
  car.driver().press_ok(6 * kSec);
  car.faults().delay(dbw::id::kWheelSpeedReport, Link::kFromCar, {}, 3 * kMs);
  car.faults().drop(dbw::id::kSteeringCmd, Link::kToCar, {1 * kSec, 1100 * kMs});
  car.faults().stall_report(dbw::id::kBrakeReport, {5 * kSec, 5500 * kMs});

  // Pre-encode the commands a 50 Hz sender would send.
  std::vector<TimedFrame> steer;
  std::vector<TimedFrame> throttle;
  for (int k = 0; k < 500; ++k) {
    dbw::SteeringCmd s = angle_cmd(20.0 * std::sin(0.01 * k));
    s.count = static_cast<std::uint8_t>(k);
    steer.push_back(frame_of(k * 20 * kMs, s));
    dbw::ThrottleCmd t = throttle_percent_cmd(0.2);
    t.count = static_cast<std::uint8_t>(k);
    throttle.push_back(frame_of(k * 20 * kMs, t));
  }

  RingSink sink;
  g_counting = true;
  for (std::size_t k = 0; k < steer.size(); ++k) {
    car.receive(steer[k]);
    car.receive(throttle[k]);
    car.advance_to(static_cast<std::int64_t>(k + 1) * 20 * kMs, sink);
  }
  g_counting = false;

  EXPECT_EQ(g_allocations.load(), 0u);
  EXPECT_GT(sink.count(), 5000u);
  // It was busy: commands applied, frames dropped, delayed and stalled along the way.
  EXPECT_GT(car.counters().frames_applied, 900u);
  EXPECT_GT(car.faults().counters().dropped, 0u);
  EXPECT_GT(car.faults().counters().delayed, 0u);
  EXPECT_GT(car.faults().counters().stalled, 0u);
}

}  // namespace
}  // namespace ulc::sim
