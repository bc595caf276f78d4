// The glue between scenario events and the simulator (ulc/scenario/sim_program.hpp): each
// event lands on the link or module it names, in its own time window.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ulc/params/load.hpp"
#include "ulc/scenario/load.hpp"
#include "ulc/scenario/sim_program.hpp"

namespace ulc::scenario {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

Scenario from_text(const std::string& yaml) { return load_scenario(YAML::Load(yaml), "t.yaml"); }

sim::VirtualPacifica make_car() {
  const std::string file = std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml";
  return sim::VirtualPacifica(params::load_vehicle_file(file), params::load_sim_file(file), 1);
}

TimedFrame frame(std::uint32_t id, std::int64_t t_ns) {
  TimedFrame f;
  f.t_ns = t_ns;
  f.frame.id = id;
  f.frame.len = 8;
  return f;
}

TEST(SimProgram, InitialStateIsTheScenariosSpeedAndGear) {
  const Scenario sc = from_text("scenario: {duration_s: 1, initial: {speed_mps: 7, gear: drive}}");
  const sim::InitialState s = initial_state(sc);
  EXPECT_EQ(s.speed_mps, 7.0);
  EXPECT_EQ(s.gear, dbw::Gear::kDrive);
}

TEST(SimProgram, OnlyTheStacksOwnIdsTravelOnTheStackLink) {
  EXPECT_TRUE(on_stack_link(0x076));
  EXPECT_TRUE(on_stack_link(0x077));
  EXPECT_FALSE(on_stack_link(0x064));
  EXPECT_FALSE(on_stack_link(0x078));
}

TEST(SimProgram, FaultsOnTheStacksFramesGoToTheStackLinkInTheirWindow) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  events:
    - {t_s: 1, type: drop, id: 0x076, duration_s: 1}
    - {t_s: 3, type: corrupt, id: 0x077, byte: 0, xor_mask: 0x01, duration_s: 1}
    - {t_s: 5, type: delay, id: 0x076, delay_ms: 30, duration_s: 1}
)");
  sim::VirtualPacifica car = make_car();
  sim::FaultInjector stack;
  program_simulator(sc, car, &stack);
  TimedFrame f = frame(0x076, 1 * kS + 5);
  EXPECT_FALSE(stack.pass(f, sim::Link::kToCar)) << "dropped in its window";
  f = frame(0x076, 2 * kS);
  EXPECT_TRUE(stack.pass(f, sim::Link::kToCar)) << "the window ends at t + duration";
  f = frame(0x076, 1 * kS + 5);
  EXPECT_TRUE(car.faults().pass(f, sim::Link::kToCar)) << "the car's link is not touched";
  f = frame(0x077, 3 * kS + 5);
  ASSERT_TRUE(stack.pass(f, sim::Link::kToCar));
  EXPECT_EQ(f.frame.data[0], 0x01) << "byte 0 XOR 0x01";
  f = frame(0x076, 5 * kS);
  ASSERT_TRUE(stack.pass(f, sim::Link::kToCar));
  EXPECT_EQ(f.t_ns, 5 * kS + 30'000'000) << "delivered 30 ms late";
}

TEST(SimProgram, AFaultOnTheStacksFramesNeedsAStackLink) {
  const Scenario sc = from_text(R"(
scenario:
  name: lossy
  duration_s: 10
  events:
    - {t_s: 1, type: drop, id: 0x077, duration_s: 1}
)");
  sim::VirtualPacifica car = make_car();
  try {
    program_simulator(sc, car, nullptr);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scenario lossy: a drop fault"), std::string::npos) << e.what();
  }
}

TEST(SimProgram, ModuleFaultsStallsAndCutsActInsideTheCar) {
  const Scenario sc = from_text(R"(
scenario:
  duration_s: 10
  events:
    - {t_s: 1, type: module_fault, module: steering, duration_s: 1}
    - {t_s: 1, type: module_fault, module: gear, duration_s: 1}
    - {t_s: 2, type: stall_report, id: 0x06A, duration_s: 1}
    - {t_s: 4, type: drop, id: 0x065, duration_s: 1}
    - {t_s: 6, type: cut_bus, duration_s: 1}
)");
  sim::VirtualPacifica car = make_car();
  sim::FaultInjector stack;
  program_simulator(sc, car, &stack);
  const sim::FaultInjector& faults = car.faults();
  EXPECT_TRUE(faults.active(sim::Module::kSteering, sim::ModuleFault::kFlt1, 1 * kS));
  EXPECT_TRUE(faults.active(sim::Module::kGear, sim::ModuleFault::kFltBus, 1 * kS))
      << "the gear module's fault is FLTBUS";
  EXPECT_FALSE(faults.active(sim::Module::kSteering, sim::ModuleFault::kFlt1, 2 * kS));
  EXPECT_TRUE(faults.stalled(0x06A, 2 * kS + 1));
  EXPECT_FALSE(faults.stalled(0x06A, 3 * kS));
  TimedFrame f = frame(0x065, 4 * kS + 1);
  EXPECT_FALSE(car.faults().pass(f, sim::Link::kFromCar));
  f = frame(0x064, 6 * kS + 1);
  EXPECT_FALSE(car.faults().pass(f, sim::Link::kToCar)) << "the bus is cut for the car";
  f = frame(0x076, 6 * kS + 1);
  EXPECT_FALSE(stack.pass(f, sim::Link::kToCar)) << "and for the stack";
}

}  // namespace
}  // namespace ulc::scenario
