#include "ulc/sim/fault_injector.hpp"

#include <stdexcept>
#include <string>

namespace ulc::sim {

void FaultInjector::add(const Rule& r) {
  if (n_ == rules_.size()) {
    throw std::length_error("fault injector holds at most " + std::to_string(kMaxRules) + " rules");
  }
  if (r.window.until_ns < r.window.from_ns) {
    throw std::invalid_argument("fault window ends before it starts");
  }
  rules_[n_++] = r;
}

void FaultInjector::drop(std::uint32_t id, Link link, TimeWindow window, std::uint32_t every_nth) {
  if (every_nth == 0) {
    throw std::invalid_argument("drop every_nth must be at least 1");
  }
  Rule r;
  r.kind = Kind::kDrop;
  r.id = id;
  r.link = link;
  r.window = window;
  r.every_nth = every_nth;
  add(r);
}

void FaultInjector::delay(std::uint32_t id, Link link, TimeWindow window, std::int64_t delay_ns) {
  if (delay_ns < 0) {
    throw std::invalid_argument("delay must not be negative");
  }
  Rule r;
  r.kind = Kind::kDelay;
  r.id = id;
  r.link = link;
  r.window = window;
  r.delay_ns = delay_ns;
  add(r);
}

void FaultInjector::corrupt(std::uint32_t id, Link link, TimeWindow window, std::size_t byte,
                            std::uint8_t xor_mask) {
  if (byte > 7) {
    throw std::invalid_argument("corrupt byte index " + std::to_string(byte) + " is outside 0..7");
  }
  Rule r;
  r.kind = Kind::kCorrupt;
  r.id = id;
  r.link = link;
  r.window = window;
  r.byte = byte;
  r.mask = xor_mask;
  add(r);
}

void FaultInjector::cut_bus(TimeWindow window) {
  Rule r;
  r.kind = Kind::kCut;
  r.window = window;
  add(r);
}

void FaultInjector::stall_report(std::uint32_t id, TimeWindow window) {
  Rule r;
  r.kind = Kind::kStall;
  r.id = id;
  r.window = window;
  add(r);
}

void FaultInjector::module_fault(Module module, ModuleFault fault, TimeWindow window) {
  const bool pedal_or_steer =
      module == Module::kSteering || module == Module::kBrake || module == Module::kThrottle;
  const bool ok = fault == ModuleFault::kFltBus  ? !pedal_or_steer
                  : fault == ModuleFault::kFltCal ? module == Module::kSteering
                                                  : pedal_or_steer;
  if (!ok) {
    throw std::invalid_argument("module fault not reported by this module");
  }
  Rule r;
  r.kind = Kind::kModuleFault;
  r.module = module;
  r.fault = fault;
  r.window = window;
  add(r);
}

void FaultInjector::firmware_ulc(TimeWindow window, bool reports) {
  Rule r;
  r.kind = Kind::kFirmwareUlc;
  r.window = window;
  r.reports = reports;
  add(r);
}

void FaultInjector::clear() { n_ = 0; }

bool FaultInjector::pass(TimedFrame& f, Link direction) {
  const std::int64_t t = f.t_ns;
  for (std::size_t i = 0; i < n_; ++i) {
    Rule& r = rules_[i];
    if (!r.window.contains(t)) {
      continue;
    }
    if (r.kind == Kind::kCut) {
      ++counters_.dropped;
      return false;
    }
    if (r.id != f.frame.id || !on_link(r.link, direction)) {
      continue;
    }
    switch (r.kind) {
      case Kind::kDrop:
        if (r.seen++ % r.every_nth == 0) {
          ++counters_.dropped;
          return false;
        }
        break;
      case Kind::kDelay:
        f.t_ns += r.delay_ns;
        ++counters_.delayed;
        break;
      case Kind::kCorrupt:
        f.frame.data[r.byte] = static_cast<std::uint8_t>(f.frame.data[r.byte] ^ r.mask);
        ++counters_.corrupted;
        break;
      case Kind::kCut:
      case Kind::kStall:
      case Kind::kModuleFault:
      case Kind::kFirmwareUlc:
        break;
    }
  }
  return true;
}

bool FaultInjector::stalled(std::uint32_t id, std::int64_t t_ns) const {
  for (std::size_t i = 0; i < n_; ++i) {
    const Rule& r = rules_[i];
    if (r.kind == Kind::kStall && r.id == id && r.window.contains(t_ns)) {
      return true;
    }
  }
  return false;
}

bool FaultInjector::active(Module module, ModuleFault fault, std::int64_t t_ns) const {
  for (std::size_t i = 0; i < n_; ++i) {
    const Rule& r = rules_[i];
    if (r.kind == Kind::kModuleFault && r.module == module && r.fault == fault &&
        r.window.contains(t_ns)) {
      return true;
    }
  }
  return false;
}

bool FaultInjector::firmware_ulc_active(std::int64_t t_ns) const {
  for (std::size_t i = 0; i < n_; ++i) {
    const Rule& r = rules_[i];
    if (r.kind == Kind::kFirmwareUlc && r.reports && r.window.contains(t_ns)) {
      return true;
    }
  }
  return false;
}

bool FaultInjector::firmware_ulc_steering(std::int64_t t_ns) const {
  for (std::size_t i = 0; i < n_; ++i) {
    const Rule& r = rules_[i];
    if (r.kind == Kind::kFirmwareUlc && !r.reports && r.window.contains(t_ns)) {
      return true;
    }
  }
  return false;
}

}  // namespace ulc::sim
