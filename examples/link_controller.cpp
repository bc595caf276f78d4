// The controller linked into an autonomy stack that fills core::Inputs itself: no CAN, no
// bridge. The stack knows its own command and the car's latest reports (from whatever
// middleware it uses) and how old each is; it calls step() every 20 ms with its own clock and
// sends the Outputs as it likes.
//
//   link_controller
//
// Each Inputs member is one message with its age in seconds (infinity: never received) and a
// frame count that must change with every new message (the core tells a new command from a
// repeated one by it). The core fails safe on whatever is missing or stale: here every report
// is fresh, the car stands in Drive, and the command asks for 5 m/s. Exit status 0 when the
// controller drives (pedals and steering active, throttle pushing).

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "ulc/core/controller.hpp"
#include "ulc/params/load.hpp"

int main() {
  try {
    const std::string params = ULC_PARAMS_DIR;  // <prefix>/share/ulc/params (ulcConfig.cmake)
    ulc::core::Controller ulc(ulc::params::load_vehicle_file(params + "/pacifica.yaml"),
                              ulc::params::load_controller_file(params + "/controller.yaml"));

    ulc::core::Inputs in;
    in.command.msg.lin_vel_mps = 5.0;  // 0x076 as the stack would send it
    in.command.msg.steer = true;
    in.command.msg.pedals = true;
    in.config.age_s = 0.05;  // 0x077 all zero: the ULC's default limits
    in.config.count = 1;
    // The car's reports, fresh: standing still in Drive, nothing faulted.
    in.steering.age_s = 0.01;
    in.wheel_speed.age_s = 0.002;
    in.brake_info.age_s = 0.01;
    in.throttle_info.age_s = 0.005;
    in.brake.age_s = 0.01;
    in.throttle.age_s = 0.01;
    in.gear.msg.state = ulc::dbw::Gear::kDrive;
    in.gear.age_s = 0.01;

    std::int64_t now_ns = 1'000'000'000;
    ulc::core::Outputs out;
    for (std::uint32_t cycle = 1; cycle <= 50; ++cycle, now_ns += 20'000'000) {
      in.command.age_s = 0.005;  // a new command every cycle
      in.command.count = cycle;
      out = ulc.step(in, now_ns);
    }
    std::printf("after 1 s: SPEED_REF %.2f m/s, ACCEL_REF %.2f m/s^2, pedals %d, steer %d\n",
                out.report.speed_ref_mps, out.report.accel_ref_mps2, out.report.pedals,
                out.report.steer);
    std::printf("  throttle %s %.3f, brake %s %.0f N-m, steering %s %.1f deg at %.0f deg/s\n",
                out.send_throttle ? "sent" : "not sent", out.throttle.pcmd,
                out.send_brake ? "sent" : "not sent", out.brake.pcmd,
                out.send_steering ? "sent" : "not sent", out.steering.scmd,
                out.steering.svel_degps);
    const bool driving = out.report.pedals && out.report.steer && out.send_throttle &&
                         out.throttle.en && out.throttle.pcmd > 0.0;
    return driving ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "link_controller: %s\n", e.what());
    return 1;
  }
}
