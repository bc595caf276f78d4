#pragma once
// Test bench for the virtual Pacifica: the shipped parameters, a sink that records frames,
// typed access to what the car sent, and command streams sent every 20 ms like a real sender.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ulc/dbw/codec.hpp"
#include "ulc/params/load.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace ulc::sim::test {

inline constexpr std::int64_t kMs = 1'000'000;
inline constexpr std::int64_t kSec = 1'000'000'000;

inline const std::string& pacifica_file() {
  static const std::string path = std::string(ULC_SOURCE_DIR) + "/params/pacifica.yaml";
  return path;
}
inline params::VehicleParams vehicle_params() { return params::load_vehicle_file(pacifica_file()); }
inline params::SimParams sim_params() { return params::load_sim_file(pacifica_file()); }

/// SimParams without sensor noise, for exact checks.
inline params::SimParams quiet_sim_params() {
  params::SimParams p = sim_params();
  p.noise = params::SimParams::SensorNoise{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  return p;
}

template <class Msg>
TimedFrame frame_of(std::int64_t t_ns, const Msg& msg) {
  TimedFrame f;
  f.t_ns = t_ns;
  const dbw::EncodeStatus s = dbw::encode(msg, f.frame);
  EXPECT_TRUE(s.ok()) << "test command did not encode";
  return f;
}

class Recorder : public FrameSink {
 public:
  void push(const TimedFrame& frame) override { frames.push_back(frame); }

  /// Every frame of id, decoded, with its time. Fails the test on a frame that does not decode.
  template <class Msg>
  std::vector<std::pair<std::int64_t, Msg>> all(std::uint32_t id) const {
    std::vector<std::pair<std::int64_t, Msg>> out;
    for (const TimedFrame& f : frames) {
      if (f.frame.id != id) continue;
      Msg m{};
      EXPECT_TRUE(dbw::decode(f.frame, m).ok()) << "frame 0x" << std::hex << id << " did not decode";
      out.emplace_back(f.t_ns, m);
    }
    return out;
  }

  /// The latest frame of id, decoded; fails the test when there is none.
  template <class Msg>
  Msg last(std::uint32_t id) const {
    for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
      if (it->frame.id == id) {
        Msg m{};
        EXPECT_TRUE(dbw::decode(it->frame, m).ok());
        return m;
      }
    }
    ADD_FAILURE() << "no frame 0x" << std::hex << id;
    return Msg{};
  }

  std::vector<std::int64_t> times(std::uint32_t id) const {
    std::vector<std::int64_t> out;
    for (const TimedFrame& f : frames) {
      if (f.frame.id == id) out.push_back(f.t_ns);
    }
    return out;
  }

  std::vector<TimedFrame> frames;
};

/// One command stream, sent every 20 ms while `active`, its COUNT incremented by `count_step`
/// per frame (0 = the counter is not used).
template <class Msg>
struct Stream {
  Msg msg{};
  bool active = false;
  int count_step = 0;
};

/// The car, a recorder, and the command streams a sender would keep up.
class Bench {
 public:
  static constexpr std::int64_t kPeriodNs = 20 * kMs;

  explicit Bench(const params::SimParams& sim = quiet_sim_params(), std::uint64_t seed = 1)
      : car(vehicle_params(), sim, seed) {}

  /// Sends every active stream at each 20 ms tick up to t_ns and advances the car.
  void run_until(std::int64_t t_ns) {
    while (next_tick_ns_ <= t_ns) {
      car.advance_to(next_tick_ns_, rec);
      send_streams(next_tick_ns_);
      next_tick_ns_ += kPeriodNs;
    }
    car.advance_to(t_ns, rec);
  }
  void run_for(std::int64_t dt_ns) { run_until(car.now_ns() + dt_ns); }

  template <class Msg>
  void send(const Msg& msg) {
    car.receive(frame_of(car.now_ns(), msg));
  }

  Stream<dbw::SteeringCmd> steering;
  Stream<dbw::BrakeCmd> brake;
  Stream<dbw::ThrottleCmd> throttle;
  VirtualPacifica car;
  Recorder rec;

 private:
  template <class Msg>
  void send_stream(Stream<Msg>& s, std::int64_t t_ns) {
    if (!s.active) return;
    car.receive(frame_of(t_ns, s.msg));
    s.msg.count = static_cast<std::uint8_t>(s.msg.count + s.count_step);
  }
  void send_streams(std::int64_t t_ns) {
    send_stream(steering, t_ns);
    send_stream(brake, t_ns);
    send_stream(throttle, t_ns);
  }

  std::int64_t next_tick_ns_ = 0;
};

inline dbw::SteeringCmd angle_cmd(double deg, bool en = true) {
  dbw::SteeringCmd c;
  c.scmd = deg;
  c.en = en;
  c.cmd_type = dbw::SteerCmdType::kAngle;
  c.svel_degps = 500.0;
  return c;
}

inline dbw::BrakeCmd brake_torque_cmd(double nm, bool en = true) {
  dbw::BrakeCmd c;
  c.pcmd = nm;
  c.cmd_type = dbw::BrakeCmdType::kTorque;
  c.en = en;
  return c;
}

inline dbw::ThrottleCmd throttle_percent_cmd(double fraction, bool en = true) {
  dbw::ThrottleCmd c;
  c.pcmd = fraction;
  c.cmd_type = dbw::ThrottleCmdType::kPercent;
  c.en = en;
  return c;
}

}  // namespace ulc::sim::test
