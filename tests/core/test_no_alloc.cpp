// Proves that Controller::step() does not touch the heap: this test binary replaces the global
// operator new and delete with counting versions, and counts across many steps through every
// state (engagement, ramps, holds, shifts, overrides, preemption, timeouts, stale reports).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "tests/core/fixtures.hpp"

namespace {
std::size_t g_allocations = 0;
std::size_t g_frees = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p) noexcept {
  if (p != nullptr) ++g_frees;
  std::free(p);
}
void operator delete[](void* p) noexcept {
  if (p != nullptr) ++g_frees;
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  if (p != nullptr) ++g_frees;
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  if (p != nullptr) ++g_frees;
  std::free(p);
}

namespace ulc::core {
namespace {

TEST(NoAlloc, CountingAllocatorSeesAnAllocation) {
  // The counter works: a plain new is seen.
  const std::size_t before = g_allocations;
  // An explicit call: unlike a new-expression, the optimiser may not elide it.
  void* p = ::operator new(sizeof(int));
  ::operator delete(p);
  EXPECT_EQ(g_allocations, before + 1);
}

TEST(NoAlloc, StepNeverAllocatesOrFreesInAnyState) {
  Controller ulc(test::pacifica(), test::shipped());  // construction may allocate
  Inputs in = test::healthy(0.0, 0.0);
  in.command.msg.shift = true;
  in.command.msg.park = true;
  in.gear.msg.state = dbw::Gear::kPark;
  std::int64_t now = 1'000'000'000;
  std::uint32_t count = 1;

  const std::size_t allocs = g_allocations;
  const std::size_t frees = g_frees;
  double speed = 0.0;
  Counters seen;
  bool held = false;
  bool launched = false;
  for (int k = 0; k < 20'000; ++k) {
    const int phase = (k / 500) % 10;
    in.command.msg.lin_vel_mps = phase < 3 ? 12.0 : (phase < 5 ? 0.0 : (phase < 7 ? -3.0 : 25.0));
    in.command.msg.yaw_cmd = (k % 700 < 350) ? 0.2 : -0.1;
    in.command.msg.curv = phase == 6;
    in.command.msg.clear = k % 1000 == 999;
    in.command.count = ++count;
    in.command.age_s = phase == 8 && k % 500 < 20 ? 0.3 : 0.005;
    in.config.msg = phase == 4 ? dbw::UlcCfg{0.5, 3.0, 2.0, 0.5} : dbw::UlcCfg{};
    in.steering.msg.override = k % 2000 == 1500;
    in.brake.msg.flt1 = phase == 9 && k % 500 < 10;
    in.wheel_speed.age_s = phase == 9 && k % 500 > 480 ? 0.2 : 0.002;
    in.foreign.steering.msg.en = true;
    in.foreign.steering.age_s = k % 3000 < 30 ? 0.01 : kNeverReceived;
    speed += (in.command.msg.lin_vel_mps - speed) * 0.01;
    if (std::abs(speed) < 0.05) in.gear.msg.state = in.command.msg.lin_vel_mps < 0 ? dbw::Gear::kReverse : dbw::Gear::kDrive;
    const double w = speed / 0.365;
    in.wheel_speed.msg = {w, w, w, w};
    in.steering.msg.speed_kph = std::abs(speed) * 3.6;
    now += k % 997 == 0 ? 0 : 20'000'000;
    const Outputs o = ulc.step(in, now);
    ASSERT_TRUE(std::isfinite(o.steering.scmd));
    seen = o.diag.counters;
    held |= o.diag.speed.state == LonState::kHolding;
    launched |= o.diag.speed.state == LonState::kLaunching;
  }
  EXPECT_EQ(g_allocations, allocs);
  EXPECT_EQ(g_frees, frees);
  // The run went through the states it claims to.
  EXPECT_TRUE(held && launched);
  EXPECT_GT(seen.overrides_latched, 0u);
  EXPECT_GT(seen.steering_preemptions, 0u);
  EXPECT_GT(seen.command_timeouts, 0u);
  EXPECT_GT(seen.shifts_requested, 0u);
  EXPECT_GT(seen.module_faults, 0u);
  EXPECT_GT(seen.stale_reports, 0u);
  EXPECT_GT(seen.time_anomalies, 0u);
  ulc.reset();
  EXPECT_EQ(g_allocations, allocs) << "reset() does not allocate either";
}

}  // namespace
}  // namespace ulc::core
