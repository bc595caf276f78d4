// The ULC on a CAN driver of your own (a vendor API, a CAN-over-Ethernet gateway, ...): feed
// every received frame to bridge::InputAssembler, call the controller every 20 ms, send what
// bridge::OutputEncoder gives. This is ulc_node's cycle without SocketCAN.
//
//   own_transport
//
// MyCanDriver stands in for your driver. So that the example runs anywhere, its "bus" is the
// virtual Pacifica (ulc::sim), and the autonomy stack's 0x076/0x077 arrive on it like any frame.
// Replace read()/write() with your driver's calls. The ULC's own frames must not come back
// through read(): the bridge takes every 0x060/0x062/0x064 it receives for another sender's
// (preemption), as SocketCAN with CAN_RAW_RECV_OWN_MSGS off guarantees.
// Exit status 0 when the car, started in Park, drives at the commanded 8 m/s.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <exception>
#include <stdexcept>
#include <string>

#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/params/load.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace {

/// Your CAN driver. Here: the virtual Pacifica behind it.
class MyCanDriver : private ulc::sim::FrameSink {
 public:
  MyCanDriver(const std::string& params)
      : car_(ulc::params::load_vehicle_file(params + "/pacifica.yaml"),
             ulc::params::load_sim_file(params + "/pacifica.yaml"), /*seed=*/1) {}

  /// The next received frame, false when none is waiting.
  bool read(ulc::TimedFrame& f) {
    if (rx_.empty()) return false;
    f = rx_.front();
    rx_.pop_front();
    return true;
  }
  /// Sends a frame at now_ns.
  void write(const ulc::CanFrame& f, std::int64_t now_ns) { car_.receive({now_ns, f}); }

  // The stand-in's own plumbing: time passes on the simulated car; another node's frames.
  void advance_to(std::int64_t now_ns) { car_.advance_to(now_ns, *this); }
  void from_other_node(const ulc::CanFrame& f, std::int64_t now_ns) { rx_.push_back({now_ns, f}); }
  double true_speed_mps() const { return car_.truth().speed_mps; }

 private:
  void push(const ulc::TimedFrame& f) override { rx_.push_back(f); }

  ulc::sim::VirtualPacifica car_;
  std::deque<ulc::TimedFrame> rx_;
};

/// The autonomy stack's command as frames (a stack on the bus would send these).
ulc::CanFrame command_frame(double speed_mps) {
  ulc::dbw::UlcCmd cmd;
  cmd.lin_vel_mps = speed_mps;
  cmd.steer = cmd.pedals = cmd.shift = cmd.park = true;
  ulc::CanFrame f;
  if (!ulc::dbw::encode(cmd, f).ok()) throw std::runtime_error("0x076 refused");
  return f;
}

}  // namespace

int main() {
  try {
    const std::string params = ULC_PARAMS_DIR;
    MyCanDriver can(params);
    ulc::core::Controller ulc(ulc::params::load_vehicle_file(params + "/pacifica.yaml"),
                              ulc::params::load_controller_file(params + "/controller.yaml"));
    ulc::bridge::InputAssembler rx;  // 0x076/0x077 from the bus
    ulc::bridge::OutputEncoder tx;
    const ulc::CanFrame cmd = command_frame(8.0);
    ulc::CanFrame cfg;  // all-zero limits: the ULC's defaults
    if (!ulc::dbw::encode(ulc::dbw::UlcCfg{}, cfg).ok()) return 1;

    constexpr std::int64_t kCycleNs = 20'000'000;
    for (std::int64_t now = kCycleNs, cycle = 0; now <= 20'000'000'000; now += kCycleNs, ++cycle) {
      can.advance_to(now);
      can.from_other_node(cmd, now);
      if (cycle % 10 == 0) can.from_other_node(cfg, now);
      ulc::TimedFrame f;
      while (can.read(f)) rx.accept(f);
      const ulc::core::Outputs out = ulc.step(rx.inputs(now), now);
      for (const ulc::CanFrame& frame : tx.encode(out)) can.write(frame, now);
      if (cycle % 250 == 0) {
        std::printf("t %5.1f s  speed %5.2f m/s  SPEED_REF %5.2f m/s  pedals %d steer %d\n",
                    static_cast<double>(now) * 1e-9, can.true_speed_mps(),
                    out.report.speed_ref_mps, out.report.pedals, out.report.steer);
      }
    }
    const double v = can.true_speed_mps();
    std::printf("after 20 s: %.2f m/s (commanded 8), %llu frames rejected\n", v,
                static_cast<unsigned long long>(rx.counters().rejected));
    return std::abs(v - 8.0) < 0.3 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "own_transport: %s\n", e.what());
    return 1;
  }
}
