// Writes tests/data/sample_drive.log: 0.6 s of a Pacifica cruising at about 8 m/s under ULC
// control, starting a gentle left curve, as `candump -L can0` would record it. Every message
// of the protocol appears at its rate (descriptors.hpp), encoded with ulc::dbw's encoders, plus
// the IMU frames 0x06B/0x06C another module puts on the bus, which this protocol does not
// define (ulc_decode prints them as unknown ids).
//
//   make_sample_drive > tests/data/sample_drive.log
//
// The story: the autonomy stack commands LIN_VEL 10 m/s and a yaw rate stepping from 0 to
// 0.08 rad/s at t = 0.2 s; the ULC ramps SPEED_REF at LIN_ACCEL 1.0 m/s^2, steers through a
// bicycle model (wheelbase 3.089 m, steering ratio 16.2) and presses the throttle; the
// driver sets the left turn signal at t = 0.3 s. The license manager sends the three VIN
// pages in this window. Deterministic: no clock, no randomness.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "can_io/candump.hpp"
#include "ulc/dbw/codec.hpp"

namespace {

using namespace ulc;
using namespace ulc::dbw;

constexpr std::int64_t kStartNs = 1'700'000'000'000'000'000;  // 2023-11-14 22:13:20 UTC
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kDurationNs = 600 * kMs;
constexpr double kWheelbaseM = 3.089;
constexpr double kSteeringRatio = 16.2;
constexpr double kWheelRadiusM = 0.365;
constexpr double kPi = 3.14159265358979323846;
constexpr const char kVin[] = "2C4RC1BG5HR123456";

/// Vehicle and controller state at time t (seconds from the start of the log).
struct State {
  double speed_mps;
  double speed_ref_mps;
  double accel_mps2;
  double yaw_cmd_radps;
  double steer_deg;      ///< steering-wheel angle, left positive
  double throttle;       ///< pedal fraction
  double distance_m;
  bool turn_left;
};

State state_at(double t) {
  State s{};
  s.accel_mps2 = 1.0;                     // SPEED_REF ramps at LIN_ACCEL
  s.speed_ref_mps = 8.0 + s.accel_mps2 * t;
  s.speed_mps = 7.95 + 0.9 * t;           // tracking slightly behind
  s.distance_m = 7.95 * t + 0.45 * t * t;
  s.yaw_cmd_radps = t >= 0.2 ? 0.08 : 0.0;
  // The wheel follows the yaw-rate step with a 0.15 s first-order lag.
  const double curvature = t >= 0.2 ? (0.08 / s.speed_mps) * (1.0 - std::exp(-(t - 0.2) / 0.15)) : 0.0;
  s.steer_deg = std::atan(kWheelbaseM * curvature) * kSteeringRatio * 180.0 / kPi;
  s.throttle = 0.22 + 0.02 * std::sin(2 * kPi * t / 0.6);
  s.turn_left = t >= 0.3;
  return s;
}

struct Out {
  std::vector<TimedFrame> frames;

  template <class Msg>
  void add(std::int64_t t_ns, const Msg& m) {
    CanFrame f;
    const EncodeStatus s = encode(m, f);
    if (!s.ok() || s.saturated()) {
      std::fprintf(stderr, "make_sample_drive: %s does not encode cleanly at %lld ns\n", descriptor_of<Msg>().name,
                   static_cast<long long>(t_ns));
      std::exit(1);
    }
    frames.push_back({t_ns, f});
  }
  void raw(std::int64_t t_ns, std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
    CanFrame f;
    f.id = id;
    for (std::uint8_t b : bytes) f.data[f.len++] = b;
    frames.push_back({t_ns, f});
  }
};

/// Calls fn(t_ns, k) for every k-th transmission of a message of `period_ms`, first at `phase_ms`.
template <class Fn>
void every(std::int64_t period_ms, double phase_ms, Fn fn) {
  const auto phase_ns = static_cast<std::int64_t>(phase_ms * 1e6);
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t = phase_ns + k * period_ms * kMs;
    if (t >= kDurationNs) break;
    fn(kStartNs + t, t * 1e-9, static_cast<std::uint8_t>(k));
  }
}

}  // namespace

int main() {
  Out out;
  const std::uint8_t count0 = 0x3A;  // the watchdog counters were running before the log starts

  // Autonomy stack -> ULC
  every(20, 0.4, [&](std::int64_t t, double ts, std::uint8_t) {
    UlcCmd c;
    c.lin_vel_mps = 10.0;
    c.yaw_cmd = state_at(ts).yaw_cmd_radps;
    c.steer = c.pedals = c.shift = true;
    out.add(t, c);
  });
  every(200, 1.1, [&](std::int64_t t, double, std::uint8_t) {
    UlcCfg c;
    c.lin_accel_mps2 = 1.0;
    c.lin_decel_mps2 = 1.5;
    c.lat_accel_mps2 = 2.0;
    c.ang_accel_radps2 = 1.0;
    out.add(t, c);
  });

  // ULC -> modules
  every(20, 2.0, [&](std::int64_t t, double ts, std::uint8_t k) {
    const State s = state_at(ts);
    SteeringCmd sc;
    sc.scmd = s.steer_deg;
    sc.en = true;
    sc.svel_degps = 200.0;
    sc.count = static_cast<std::uint8_t>(count0 + k);
    out.add(t, sc);
    ThrottleCmd tc;
    tc.cmd_type = ThrottleCmdType::kPedal;
    tc.pcmd = s.throttle;
    tc.en = true;
    tc.count = static_cast<std::uint8_t>(count0 + k);
    out.add(t + 60'000, tc);
    BrakeCmd bc;
    bc.cmd_type = BrakeCmdType::kPedal;
    bc.pcmd = 0.0;
    bc.en = true;
    bc.count = static_cast<std::uint8_t>(count0 + k);
    out.add(t + 120'000, bc);
  });
  every(20, 2.3, [&](std::int64_t t, double ts, std::uint8_t) {
    const State s = state_at(ts);
    UlcReport r;
    r.speed_ref_mps = s.speed_ref_mps;
    r.speed_meas_mps = s.speed_mps;
    r.accel_ref_mps2 = s.accel_mps2;
    r.accel_meas_mps2 = 0.9;
    r.pedals = r.steer = r.mode = true;
    r.max_ang_deg = 215.0;   // LAT_ACCEL 2 m/s^2 at about 8 m/s
    r.max_rate_degps = 160.0;
    out.add(t, r);
  });
  every(50, 7.0, [&](std::int64_t t, double ts, std::uint8_t) {
    if (ts < 0.3) return;  // the turn-signal command starts with the driver's request
    TurnSignalCmd c;
    c.trncmd = TurnSignal::kLeft;
    out.add(t, c);
  });
  {
    GearCmd g;  // on demand: the ULC asserts DRIVE once when SHIFT is enabled
    g.gcmd = Gear::kDrive;
    out.add(kStartNs + 3 * kMs, g);
  }

  // Modules -> bus
  every(20, 5.2, [&](std::int64_t t, double ts, std::uint8_t) {
    const State s = state_at(ts - 0.008);  // the report trails the command
    SteeringReport r;
    r.angle_deg = s.steer_deg;
    r.cmd = state_at(ts).steer_deg;
    r.speed_kph = s.speed_mps * 3.6;
    r.torque_nm = 0.1875;
    r.en = true;
    out.add(t, r);
  });
  every(20, 6.1, [&](std::int64_t t, double ts, std::uint8_t) {
    const State s = state_at(ts);
    BrakeReport b;
    b.pi = 0.0;
    b.pc = 0.0;
    b.po = 0.15;  // pedal emulator rest position
    b.enabled = true;
    out.add(t, b);
    ThrottleReport r;
    r.pi = 0.0;
    r.pc = s.throttle;
    r.po = s.throttle;
    r.enabled = true;
    out.add(t + 150'000, r);
  });
  every(20, 8.4, [&](std::int64_t t, double, std::uint8_t) {
    GearReport g;
    g.state = Gear::kDrive;
    g.cmd = Gear::kDrive;
    g.ready = true;
    out.add(t, g);
  });
  every(10, 1.7, [&](std::int64_t t, double ts, std::uint8_t) {
    const State s = state_at(ts);
    const double w = s.speed_mps / kWheelRadiusM;
    const double dw = s.yaw_cmd_radps * 0.85 / kWheelRadiusM;  // half track width 0.85 m
    WheelSpeedReport ws;
    ws.fl_radps = w - dw;
    ws.fr_radps = w + dw;
    ws.rl_radps = w - dw;
    ws.rr_radps = w + dw;
    out.add(t, ws);
    ThrottleInfoReport ti;
    ti.axltrq_nm = 812.5;
    ti.apedpc_pct = 0.0;
    out.add(t + 90'000, ti);
  });
  every(20, 3.3, [&](std::int64_t t, double ts, std::uint8_t) {
    const double revs = state_at(ts).distance_m / (2 * kPi * kWheelRadiusM);
    const auto counts = [&](double offset) { return static_cast<std::int16_t>(std::lround(1200 + offset + revs * 125.5)); };
    WheelPositionReport wp;
    wp.fl = counts(0);
    wp.fr = counts(17);
    wp.rl = counts(-9);
    wp.rr = counts(4);
    out.add(t, wp);
    BrakeInfoReport bi;
    bi.brktrqr_nm = 0.0;
    bi.brktrqa_nm = 0.0;
    bi.bpedpc_pct = 0.0;
    bi.brkprsr_bar = 0.3;
    out.add(t + 110'000, bi);
  });
  every(50, 9.9, [&](std::int64_t t, double ts, std::uint8_t) {
    MiscReport m;
    m.trnstat = ts >= 0.32 ? TurnSignal::kLeft : TurnSignal::kNone;
    out.add(t, m);
  });
  every(250, 12.0, [&](std::int64_t t, double, std::uint8_t k) {
    License l;
    l.mux = static_cast<std::uint8_t>(license_mux::kVin0 + (k % 3));
    l.ready = true;
    for (unsigned i = 0; i < (k % 3 == 2 ? 5u : 6u); ++i) {
      l.bytes[i] = static_cast<std::uint8_t>(kVin[6 * (k % 3) + i]);
    }
    out.add(t, l);
  });
  every(1000, 14.5, [&](std::int64_t t, double, std::uint8_t) {
    Version v;
    v.module = 0x03;
    v.platform = 0x10;
    v.major = 1;
    v.minor = 5;
    v.build = 2;
    out.add(t, v);
  });
  // Another module's IMU frames (reference csv: AccelReport 0x06B, GyroReport 0x06C), not ours.
  every(20, 4.6, [&](std::int64_t t, double, std::uint8_t k) {
    out.raw(t, 0x06B, {0x12, 0x00, static_cast<std::uint8_t>(0x05 + k % 3), 0x00, 0xD4, 0x03});
    out.raw(t + 40'000, 0x06C, {0x01, 0x00, static_cast<std::uint8_t>(0x40 + k % 5), 0x01});
  });
  std::stable_sort(out.frames.begin(), out.frames.end(),
                   [](const TimedFrame& a, const TimedFrame& b) { return a.t_ns < b.t_ns; });

  can_io::CandumpWriter w(std::cout);
  for (const TimedFrame& f : out.frames) {
    if (w.write(f, "can0") != can_io::FormatFault::none) {
      std::fprintf(stderr, "make_sample_drive: frame refused by the candump writer\n");
      return 1;
    }
  }
  return w.flush() ? 0 : 1;
}
