// Stage 5 of VirtualPacifica::step(): the reports due, built from the state after the step,
// noised, encoded and sent through the link faults (delayed ones wait in the transmit queue).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "ulc/dbw/codec.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::sim {
namespace {

constexpr double kCountsPerRev = 125.5;  ///< spec 4.6
constexpr std::array<std::uint8_t, 7> kLicensePages{
    {dbw::license_mux::kFeatureBase, dbw::license_mux::kMac, dbw::license_mux::kDate0,
     dbw::license_mux::kDate1, dbw::license_mux::kVin0, dbw::license_mux::kVin1,
     dbw::license_mux::kVin2}};

std::size_t index(Axis a) { return static_cast<std::size_t>(a); }

/// A periodic report, sent at the steps t_ms = phase_ms + k period_ms (the first step is
/// t_ms = 1): the phases spread the reports over the milliseconds.
struct Report {
  std::uint32_t id;
  std::int64_t period_ms;
  std::int64_t phase_ms;
};
/// In transmit order within a millisecond.
constexpr std::array<Report, 11> kReports{{{dbw::id::kSteeringReport, 20, 1},
                                           {dbw::id::kWheelSpeedReport, 10, 2},
                                           {dbw::id::kBrakeReport, 20, 3},
                                           {dbw::id::kThrottleInfoReport, 10, 4},
                                           {dbw::id::kThrottleReport, 20, 5},
                                           {dbw::id::kGearReport, 20, 7},
                                           {dbw::id::kWheelPositionReport, 20, 9},
                                           {dbw::id::kBrakeInfoReport, 20, 11},
                                           {dbw::id::kMiscReport, 50, 13},
                                           {dbw::id::kLicense, 250, 17},
                                           {dbw::id::kVersion, 1000, 19}}};

/// Every period divides kScheduleMs, so the reports due at t_ms are those due at
/// t_ms mod kScheduleMs: bit i of kSchedule[t_ms mod kScheduleMs] is kReports[i].
constexpr std::int64_t kScheduleMs = VirtualPacifica::kReportCycleSteps;
using Schedule = std::array<std::uint16_t, kScheduleMs>;
constexpr Schedule make_schedule() {
  Schedule s{};
  for (std::size_t i = 0; i < kReports.size(); ++i) {
    for (std::int64_t t = kReports[i].phase_ms; t < kScheduleMs; t += kReports[i].period_ms) {
      s[static_cast<std::size_t>(t)] = static_cast<std::uint16_t>(s[static_cast<std::size_t>(t)] | (1U << i));
    }
  }
  return s;
}
constexpr Schedule kSchedule = make_schedule();
constexpr bool schedule_repeats() {
  for (const Report& r : kReports) {
    if (r.period_ms <= 0 || kScheduleMs % r.period_ms != 0 || r.phase_ms < 1 ||
        r.phase_ms >= r.period_ms) {
      return false;
    }
  }
  return kReports.size() <= 16;
}
static_assert(schedule_repeats(), "each period divides kScheduleMs, each phase in [1, period)");
static_assert(kScheduleMs % 20 == 0, "the firmware ULC's 20 ms period divides kScheduleMs");

/// Wraps a count to the int16 the wheel position report carries.
std::int16_t wrap_counts(double revolutions) {
  const auto counts = static_cast<std::int64_t>(std::floor(revolutions * kCountsPerRev));
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(counts & 0xFFFF));
}

}  // namespace

void VirtualPacifica::emit_reports(std::int64_t t_ns, FrameSink& out) {
  // Delayed frames whose time has come go first, in time order.
  outbox_.release_until(t_ns, [&](const TimedFrame& f) {
    out.push(f);
    ++counters_.frames_sent;
  });

  // Lowest bit first: transmit order.
  for (unsigned due = kSchedule[report_slot_]; due != 0; due &= due - 1U) {
    transmit(kReports[static_cast<std::size_t>(__builtin_ctz(due))].id, t_ns, out);
  }
  // A module's firmware ULC, when the fault runs it, reports in 0x078 every 20 ms.
  if (!faults_.empty() && report_slot_ % 20 == 0 && faults_.firmware_ulc_active(t_ns)) {
    dbw::UlcReport report;
    report.speed_meas_mps = std::clamp(lon_.speed_mps(), -81.9, 81.9);
    TimedFrame f;
    f.t_ns = t_ns;
    if (dbw::encode(report, f.frame).ok()) {
      faults_.count_firmware_ulc_report();
      send(f, out);
    } else {
      ++counters_.encode_failures;
    }
  }
}

void VirtualPacifica::transmit(std::uint32_t id, std::int64_t t_ns, FrameSink& out) {
  if (!faults_.empty() && faults_.stalled(id, t_ns)) {
    faults_.count_stall();
    if (id == dbw::id::kLicense) {
      license_page_ = (license_page_ + 1) % kLicensePages.size();
    }
    return;
  }
  TimedFrame f;
  f.t_ns = t_ns;
  if (!build(id, f.frame)) {
    ++counters_.encode_failures;
    return;
  }
  // The other modules see every report the module transmits (the link faults are the
  // caller's side of the bus).
  if (id == dbw::id::kSteeringReport) last_report_tx_ns_[index(Axis::kSteering)] = t_ns;
  if (id == dbw::id::kBrakeReport) last_report_tx_ns_[index(Axis::kBrake)] = t_ns;
  if (id == dbw::id::kThrottleReport) last_report_tx_ns_[index(Axis::kThrottle)] = t_ns;
  send(f, out);
}

void VirtualPacifica::send(const TimedFrame& frame, FrameSink& out) {
  if (faults_.empty()) {  // the common case: no link fault, sent as it is
    out.push(frame);
    ++counters_.frames_sent;
    return;
  }
  TimedFrame f = frame;
  if (!faults_.pass(f, Link::kFromCar)) {
    return;
  }
  if (f.t_ns <= frame.t_ns) {
    out.push(f);
    ++counters_.frames_sent;
    return;
  }
  if (!outbox_.push(f)) {
    ++counters_.tx_overflow;
  }
}

bool VirtualPacifica::build(std::uint32_t id, CanFrame& frame) {
  const auto& n = sim_.noise;
  const DriverInputs& d = driver_now_;
  const double t_max = vehicle_.max_brake_torque_nm;
  const auto enc = [&](const auto& msg) { return dbw::encode(msg, frame).ok(); };
  const auto flags = [&](Axis axis, auto& r) {
    const CommandGate& g = gates_[index(axis)];
    const FaultFlags& f = module_faults_[index(axis)];
    r.override = g.override_latched();
    r.fltwdc = watchdog_.faulted();
    r.flt1 = f.flt1;
    r.flt2 = f.flt2;
    r.fltpwr = f.fltpwr;
    r.tmout = g.timed_out();
  };

  switch (id) {
    case dbw::id::kSteeringReport: {
      dbw::SteeringReport r;
      r.angle_deg = steering_.angle_deg() + rng_.normal(n.steering_angle_deg);
      r.tmode = steer_.cmd.cmd_type == dbw::SteerCmdType::kTorque;
      r.cmd = steer_.cmd.scmd;
      r.speed_kph = std::max(0.0, std::abs(lon_.speed_mps()) + rng_.normal(n.vehicle_speed_mps)) * 3.6;
      r.torque_nm = d.steering_torque_nm + rng_.normal(n.steering_torque_nm);
      r.en = gates_[index(Axis::kSteering)].enabled();
      flags(Axis::kSteering, r);
      r.fltcal = module_faults_[index(Axis::kSteering)].fltcal;
      return enc(r);
    }
    case dbw::id::kBrakeReport: {
      dbw::BrakeReport r;
      r.btype = 0;  // pedal fractions of the maximum brake torque
      r.pi = d.brake_pedal;
      r.pc = brake_cmd_nm_ / t_max;
      r.po = brake_demand_nm_ / t_max;
      r.wdcbrk = watchdog_.braking();
      r.wdcsrc = static_cast<std::uint8_t>(watchdog_.source());
      r.enabled = gates_[index(Axis::kBrake)].enabled();
      r.driver = d.brake_pedal > sim_.modules.brake_override_pedal;
      flags(Axis::kBrake, r);
      return enc(r);
    }
    case dbw::id::kThrottleReport: {
      dbw::ThrottleReport r;
      r.pi = throttle_position(d.throttle_pedal);
      r.pc = have_throttle_cmd_ ? throttle_position(throttle_cmd_fraction_) : 0.0;
      r.po = throttle_position(accelerator_);
      r.wdcsrc = static_cast<std::uint8_t>(watchdog_.source());
      r.enabled = gates_[index(Axis::kThrottle)].enabled();
      r.driver = d.throttle_pedal > sim_.modules.throttle_override_pedal;
      flags(Axis::kThrottle, r);
      return enc(r);
    }
    case dbw::id::kGearReport: {
      dbw::GearReport r;
      const bool fltbus = gear_fltbus_;
      r.state = gear_.gear();
      r.override = gear_.override_latched();
      r.cmd = gear_.last_command();
      r.fltbus = fltbus;
      r.reject = gear_.reject();
      r.ready = !watchdog_.faulted() && !fltbus;
      return enc(r);
    }
    case dbw::id::kMiscReport: {
      dbw::MiscReport r;
      r.trnstat = turn_;
      r.ldok = d.ok_pressed;
      r.fltbus = misc_fltbus_;
      return enc(r);
    }
    case dbw::id::kWheelSpeedReport: {
      dbw::WheelSpeedReport r;
      r.fl_radps = wheel_radps_[0] + rng_.normal(n.wheel_speed_radps);
      r.fr_radps = wheel_radps_[1] + rng_.normal(n.wheel_speed_radps);
      r.rl_radps = wheel_radps_[2] + rng_.normal(n.wheel_speed_radps);
      r.rr_radps = wheel_radps_[3] + rng_.normal(n.wheel_speed_radps);
      return enc(r);
    }
    case dbw::id::kWheelPositionReport: {
      dbw::WheelPositionReport r;
      r.fl = wrap_counts(wheel_revs_[0]);
      r.fr = wrap_counts(wheel_revs_[1]);
      r.rl = wrap_counts(wheel_revs_[2]);
      r.rr = wrap_counts(wheel_revs_[3]);
      return enc(r);
    }
    case dbw::id::kBrakeInfoReport: {
      dbw::BrakeInfoReport r;
      r.brktrqr_nm = brake_demand_nm_;
      r.brktrqa_nm = std::max(0.0, lon_.brake_torque_nm() + rng_.normal(n.brake_torque_nm));
      r.bpedpc_pct = 100.0 * d.brake_pedal;
      r.brkprsr_bar = lon_.brake_torque_nm() / sim_.longitudinal.brake_nm_per_bar;
      r.statnry = lon_.stopped();
      return enc(r);
    }
    case dbw::id::kThrottleInfoReport: {
      dbw::ThrottleInfoReport r;
      r.axltrq_nm = lon_.axle_torque_demand_nm() + rng_.normal(n.axle_torque_nm);
      r.apedpc_pct = 100.0 * accelerator_;
      return enc(r);
    }
    case dbw::id::kLicense: {
      const auto& ident = sim_.identity;
      dbw::License r;
      r.mux = kLicensePages[license_page_];
      license_page_ = (license_page_ + 1) % kLicensePages.size();
      r.ready = true;
      const auto chars = [&](const std::string& s, std::size_t from, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) {
          r.bytes[i] = static_cast<std::uint8_t>(s[from + i]);
        }
      };
      switch (r.mux) {
        case dbw::license_mux::kFeatureBase:
          r.feature_enabled = true;
          break;
        case dbw::license_mux::kMac:
          r.bytes = ident.mac;
          break;
        case dbw::license_mux::kDate0:
          chars(ident.build_date, 0, 6);
          break;
        case dbw::license_mux::kDate1:
          chars(ident.build_date, 6, 4);
          break;
        case dbw::license_mux::kVin0:
          chars(ident.vin, 0, 6);
          break;
        case dbw::license_mux::kVin1:
          chars(ident.vin, 6, 6);
          break;
        case dbw::license_mux::kVin2:
          chars(ident.vin, 12, 5);
          break;
        default:
          break;
      }
      return enc(r);
    }
    case dbw::id::kVersion: {
      dbw::Version r;
      r.module = 0x03;    // steering module
      r.platform = 0x10;  // FCA_RU
      r.major = sim_.identity.firmware_major;
      r.minor = sim_.identity.firmware_minor;
      r.build = sim_.identity.firmware_build;
      return enc(r);
    }
    default:
      return false;
  }
}

}  // namespace ulc::sim
