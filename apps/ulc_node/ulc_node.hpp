#pragma once
// The ULC on one CAN endpoint: what one 20 ms cycle of ulc_node does, whatever drives the clock
// (the real-time loop on SocketCAN, or simulated time against the virtual Pacifica).
//
//   drain()  every frame waiting on the transport -> the record and the input assembler
//   cycle()  Inputs with ages at now -> Controller::step -> frames -> transport, record,
//            telemetry (one LCM message)
//   release() the encoder's EN=0 frames for every axis the node has commanded (shutdown)
//
// Shutdown ("letting go"): for LoopOptions::release_cycles cycles the node steps with the
// command's STEER, PEDALS, SHIFT, PARK and CLEAR bits cleared, so the core releases its axes
// its own way (EN=0 frames, report STEER/PEDALS 0); then release() sends one more EN=0 frame per
// axis ever commanded, so the ULC's last word on 0x064, 0x060 and 0x062 is always EN=0.
//
// Real-time rules: drain(), cycle() and release() allocate nothing and throw nothing (the
// telemetry message and the record buffer are sized at construction; see their headers).

#include <array>
#include <cstddef>
#include <cstdint>

#include "apps/lcm/telemetry_publisher.hpp"
#include "apps/ulc_node/frame_recorder.hpp"
#include "apps/ulc_node/loop_timing.hpp"
#include "apps/ulc_node/telemetry_builder.hpp"
#include "can_io/transport.hpp"
#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/lat_lon_controller.hpp"

namespace ulc::node {

class UlcNode {
 public:
  /// Frames taken from the transport per receive() call.
  static constexpr std::size_t kRxBatch = 256;

  /// recorder and telemetry may be null (no --record; telemetry off). All must outlive the node.
  UlcNode(can_io::Transport& bus, core::LatLonController& controller, FrameRecorder* recorder,
          telemetry::TelemetryPublisher* telemetry);

  /// Reads every frame waiting on the transport. Returns how many.
  std::size_t drain() noexcept;

  /// One control cycle stepped at now_ns. `timing` has begun this cycle (LoopTiming::begin);
  /// the step's duration is recorded in it. letting_go: step with the enable bits cleared.
  void cycle(std::int64_t now_ns, LoopTiming& timing, bool letting_go = false) noexcept;

  /// Sends EN=0 on every axis ever commanded (OutputEncoder::release), stamped now_ns.
  void release(std::int64_t now_ns) noexcept;

  const core::Inputs& inputs() const noexcept { return inputs_; }
  const core::Outputs& outputs() const noexcept { return outputs_; }
  std::int64_t cycles() const noexcept { return cycles_; }
  BusCounts bus_counts() const noexcept;
  const bridge::InputAssembler& assembler() const noexcept { return assembler_; }
  const bridge::OutputEncoder& encoder() const noexcept { return encoder_; }
  const can_io::Transport& transport() const noexcept { return bus_; }

 private:
  void send(const bridge::CycleFrames& frames, std::int64_t now_ns) noexcept;

  can_io::Transport& bus_;
  core::LatLonController& controller_;
  FrameRecorder* recorder_;
  telemetry::TelemetryPublisher* telemetry_;
  bridge::InputAssembler assembler_;
  bridge::OutputEncoder encoder_;
  TelemetryBuilder telemetry_builder_;
  std::array<TimedFrame, kRxBatch> rx_{};
  core::Inputs inputs_{};
  core::Outputs outputs_{};
  std::int64_t cycles_ = 0;
};

}  // namespace ulc::node
