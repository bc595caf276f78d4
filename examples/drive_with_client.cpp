// An autonomy stack drives over CAN with ulc::client: the stack's client, a ULC and the
// virtual Pacifica share an in-process virtual bus (ulc::can_io::VirtualBus), in simulated
// time. On a car the same client code talks to ulc_node (or the module's firmware ULC) on
// SocketCAN instead.
//
//   drive_with_client
//
// The stack asks for 10 m/s from Park, then a gentle left turn; every 20 ms it sets its
// command, and every millisecond it lets the client send what is due (0x076 at 50 Hz, 0x077
// at 5 Hz) and read the ULC's 0x078. Exit status 0 when the report is fresh and shows the car
// at 10 m/s with both axes active.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "can_io/virtual_bus.hpp"
#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/client/client.hpp"
#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"
#include "ulc/sim/virtual_pacifica.hpp"

namespace {

constexpr std::int64_t kMsNs = 1'000'000;

/// The car's reports onto the bus, each stamped with its own time.
class CarSide : public ulc::sim::FrameSink {
 public:
  CarSide(ulc::can_io::Transport& endpoint, std::int64_t& bus_now) : ep_(endpoint), now_(bus_now) {}
  void push(const ulc::TimedFrame& f) override {
    now_ = f.t_ns;
    (void)ep_.send(f.frame);
  }

 private:
  ulc::can_io::Transport& ep_;
  std::int64_t& now_;
};

}  // namespace

int main() {
  try {
    const std::string params = ULC_PARAMS_DIR;
    const auto vehicle = ulc::params::load_vehicle_file(params + "/pacifica.yaml");
    ulc::sim::VirtualPacifica car(vehicle, ulc::params::load_sim_file(params + "/pacifica.yaml"), 1);
    ulc::core::Controller controller(vehicle,
                                     ulc::params::load_controller_file(params + "/controller.yaml"));
    ulc::bridge::InputAssembler ulc_rx;
    ulc::bridge::OutputEncoder ulc_tx;
    ulc::client::Client stack;

    std::int64_t bus_now = 0;
    ulc::can_io::VirtualBus bus([&bus_now] { return bus_now; });
    auto& car_ep = bus.attach("car");
    auto& ulc_ep = bus.attach("ulc");
    auto& stack_ep = bus.attach("stack");
    CarSide car_side(car_ep, bus_now);

    std::array<ulc::TimedFrame, 64> frames;
    ulc::client::Report r;
    for (std::int64_t t = kMsNs; t <= 30'000 * kMsNs; t += kMsNs) {
      // The car: the frames sent to it, then 1 ms of driving (its reports go on the bus).
      for (std::size_t n; (n = car_ep.receive(frames.data(), frames.size())) > 0;) {
        for (std::size_t i = 0; i < n; ++i) car.receive(frames[i]);
      }
      car.advance_to(t, car_side);
      bus_now = t;

      // The autonomy stack, through ulc::client.
      if (t % (20 * kMsNs) == 0) {
        ulc::client::Command cmd;
        cmd.speed_mps = 10.0;
        cmd.yaw_rate_radps = t >= 15'000 * kMsNs ? 0.05 : 0.0;
        cmd.limits.lin_accel_mps2 = 1.5;
        cmd.enable_pedals = cmd.enable_steering = cmd.enable_shifting = cmd.allow_park_exit = true;
        const ulc::client::CommandStatus st = stack.set_command(cmd, t);
        if (!st.ok()) throw std::runtime_error(ulc::client::describe(st));
      }
      for (std::size_t n; (n = stack_ep.receive(frames.data(), frames.size())) > 0;) {
        for (std::size_t i = 0; i < n; ++i) stack.receive(frames[i]);
      }
      for (const ulc::CanFrame& f : stack.poll(t)) (void)stack_ep.send(f);

      // The ULC (what ulc_node runs), every 20 ms.
      if (t % (20 * kMsNs) == 0) {
        for (std::size_t n; (n = ulc_ep.receive(frames.data(), frames.size())) > 0;) {
          for (std::size_t i = 0; i < n; ++i) ulc_rx.accept(frames[i]);
        }
        for (const ulc::CanFrame& f : ulc_tx.encode(controller.step(ulc_rx.inputs(t), t))) {
          (void)ulc_ep.send(f);
        }
      }

      r = stack.report(t);
      if (t % (5'000 * kMsNs) == 0) {
        std::printf("t %4.1f s  0x078: SPEED_MEAS %5.2f m/s SPEED_REF %5.2f m/s pedals %d steer %d"
                    " (age %.0f ms)  sent %llu x 0x076, %llu x 0x077\n",
                    static_cast<double>(t) * 1e-9, r.ulc.speed_meas_mps, r.ulc.speed_ref_mps,
                    r.ulc.pedals, r.ulc.steer, r.age_s * 1e3,
                    static_cast<unsigned long long>(r.commands_sent),
                    static_cast<unsigned long long>(r.configs_sent));
      }
    }
    const bool ok = !r.stale && r.ulc.pedals && r.ulc.steer && !r.ulc.tmout &&
                    std::abs(r.ulc.speed_meas_mps - 10.0) < 0.3 && r.rejected == 0;
    std::printf("%s: true yaw rate %.3f rad/s (asked 0.05)\n", ok ? "driving" : "NOT driving",
                car.truth().yaw_rate_radps);
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drive_with_client: %s\n", e.what());
    return 1;
  }
}
