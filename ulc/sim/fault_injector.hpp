#pragma once
// Scripted faults between the virtual Pacifica and whoever talks to it, and inside its modules.
//
// Link faults act on frames crossing the link between the car's DBW bus and the caller, in
// either direction (Link::kToCar: commands the car receives; kFromCar: reports it sends):
//   drop     frames of an id are lost (every one, or one in every_nth)
//   delay    frames of an id arrive delay_ns late (order among them is kept)
//   corrupt  one byte of frames of an id is XORed with a mask (what a faulty sender does;
//            a bus-level bit error would be caught by the CAN CRC and never reach anyone)
//   cut_bus  nothing crosses the link at all
// Module faults act inside the car:
//   stall_report  a module stops transmitting a report: neither the caller nor the other
//                 modules see it (the other modules' report watchdog, spec 7.1, notices)
//   module_fault  FLT1, FLT2, FLTPWR, FLTCAL (steering, brake, throttle) or FLTBUS (gear,
//                 misc) is raised; the module cannot enable meanwhile
//   firmware_ulc  a module's firmware ULC is running: the car sends a 0x078 ULC report every
//                 20 ms (a second controller on the bus, which ulc_node must refuse to share);
//                 with reports = false its 0x078 never reaches the bus, but it steers: the
//                 steering module is enabled from inside (holding the wheel where it is), so
//                 0x065 reports EN=1 that no 0x064 on the bus commanded
// Every fault is active in its window [from_ns, until_ns). Rules are added before or between
// advance_to() calls (adding beyond kMaxRules throws); applying them allocates nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "ulc/common/can_frame.hpp"

namespace ulc::sim {

enum class Link : std::uint8_t { kToCar, kFromCar, kBoth };

struct TimeWindow {
  std::int64_t from_ns = 0;
  std::int64_t until_ns = std::numeric_limits<std::int64_t>::max();
  constexpr bool contains(std::int64_t t_ns) const { return t_ns >= from_ns && t_ns < until_ns; }
};

enum class Module : std::uint8_t { kSteering, kBrake, kThrottle, kGear, kMisc };
enum class ModuleFault : std::uint8_t { kFlt1, kFlt2, kFltPwr, kFltCal, kFltBus };

struct FaultCounters {
  std::uint64_t dropped = 0;     ///< frames lost to drop rules and bus cuts
  std::uint64_t delayed = 0;
  std::uint64_t corrupted = 0;
  std::uint64_t stalled = 0;     ///< reports not transmitted
  std::uint64_t firmware_ulc_reports = 0;  ///< 0x078 frames sent by the firmware ULC fault
};

class FaultInjector {
 public:
  static constexpr std::size_t kMaxRules = 64;

  void drop(std::uint32_t id, Link link, TimeWindow window, std::uint32_t every_nth = 1);
  void delay(std::uint32_t id, Link link, TimeWindow window, std::int64_t delay_ns);
  void corrupt(std::uint32_t id, Link link, TimeWindow window, std::size_t byte,
               std::uint8_t xor_mask);
  void cut_bus(TimeWindow window);
  void stall_report(std::uint32_t id, TimeWindow window);
  /// Throws std::invalid_argument for a fault the module does not have (FLTCAL is steering
  /// only; FLTBUS is gear and misc only; gear and misc have only FLTBUS).
  void module_fault(Module module, ModuleFault fault, TimeWindow window);
  void firmware_ulc(TimeWindow window, bool reports = true);
  /// Removes every rule (counters stay).
  void clear();
  /// True when no rule is set: the car's per-step fault queries can be skipped.
  bool empty() const { return n_ == 0; }

  /// Applies the link faults to a frame crossing in `direction` at f.t_ns (its time may grow
  /// and its bytes change). Returns false when the frame is lost.
  bool pass(TimedFrame& f, Link direction);
  bool stalled(std::uint32_t id, std::int64_t t_ns) const;
  bool active(Module module, ModuleFault fault, std::int64_t t_ns) const;
  bool firmware_ulc_active(std::int64_t t_ns) const;
  /// A firmware_ulc(reports = false) rule is active: it steers the steering module itself.
  bool firmware_ulc_steering(std::int64_t t_ns) const;
  /// Counts a 0x078 the car sent because of firmware_ulc().
  void count_firmware_ulc_report() { ++counters_.firmware_ulc_reports; }
  /// Counts a report the car did not transmit because of stall_report().
  void count_stall() { ++counters_.stalled; }

  const FaultCounters& counters() const { return counters_; }

 private:
  enum class Kind : std::uint8_t { kDrop, kDelay, kCorrupt, kCut, kStall, kModuleFault, kFirmwareUlc };
  struct Rule {
    Kind kind = Kind::kDrop;
    std::uint32_t id = 0;
    Link link = Link::kBoth;
    TimeWindow window;
    std::uint32_t every_nth = 1;
    std::uint32_t seen = 0;
    std::int64_t delay_ns = 0;
    std::size_t byte = 0;
    std::uint8_t mask = 0;
    Module module = Module::kSteering;
    ModuleFault fault = ModuleFault::kFlt1;
    bool reports = true;  // kFirmwareUlc: sends 0x078 (else steers, silent)
  };

  void add(const Rule& r);
  static bool on_link(Link rule, Link direction) { return rule == Link::kBoth || rule == direction; }

  std::array<Rule, kMaxRules> rules_{};
  std::size_t n_ = 0;
  FaultCounters counters_;
};

}  // namespace ulc::sim
