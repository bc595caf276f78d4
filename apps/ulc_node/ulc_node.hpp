#pragma once
// The ULC on one CAN endpoint: what one 20 ms cycle of ulc_node does, whatever drives the clock
// (the real-time loop on SocketCAN, or simulated time against the virtual Pacifica).
//
//   drain()       every frame waiting on the transport -> the record and the input assembler
//   handle_lcm()  the LCM commands and configs waiting -> the input assembler, stamped now
//   cycle()       Inputs with ages at now -> Controller::step -> frames -> transport, record,
//                 telemetry (one LCM message)
//   release()     the encoder's EN=0 frames for every axis the node has commanded (shutdown)
//
// Command source (CommandSource): the ULC command and config come from the bus (0x076/0x077) or
// from LCM (LcmCommandInput), never both; the other source's messages are counted and ignored
// (command_counts()). Either way they enter the same slot of the assembler (a bridge::InputAssembler
// for CAN, a bridge::DirectInputAssembler for LCM), so the controller sees an LCM command exactly
// as it would the decoded frame.
//
// Shutdown ("letting go"): for LoopOptions::release_cycles cycles the node steps with the
// command's STEER, PEDALS, SHIFT, PARK and CLEAR bits cleared, so the core releases its axes
// its own way (EN=0 frames, report STEER/PEDALS 0); then release() sends one more EN=0 frame per
// axis ever commanded, so the ULC's last word on 0x064, 0x060 and 0x062 is always EN=0.
//
// Real-time rules: drain(), handle_lcm(), cycle() and release() allocate nothing and throw
// nothing (the telemetry message and the record buffer are sized at construction; see their
// headers and apps/lcm/command_input.hpp for what LCM itself does).

#include <array>
#include <cstddef>
#include <cstdint>
#include <variant>

#include "apps/lcm/command_input.hpp"
#include "apps/lcm/telemetry_publisher.hpp"
#include "apps/ulc_node/command_source.hpp"
#include "apps/ulc_node/frame_recorder.hpp"
#include "apps/ulc_node/loop_timing.hpp"
#include "apps/ulc_node/telemetry_builder.hpp"
#include "can_io/id_filter.hpp"
#include "can_io/transport.hpp"
#include "ulc/bridge/input_assembler.hpp"
#include "ulc/bridge/output_encoder.hpp"
#include "ulc/core/lat_lon_controller.hpp"

namespace ulc::node {

/// The ids the controller reads (every bridge::Slot's, 0x076/0x077 included so that with LCM
/// commands they are counted as ignored): the kernel, or the virtual bus, drops everything else.
can_io::IdFilter controller_id_filter();

class UlcNode {
 public:
  /// Frames taken from the transport per receive() call.
  static constexpr std::size_t kRxBatch = 256;

  /// recorder, telemetry and lcm_commands may be null (no --record; no telemetry; LCM not
  /// joined). All must outlive the node. lcm_commands is the LCM input whichever the source:
  /// with CommandSource::kCan its messages are counted and ignored.
  UlcNode(can_io::Transport& bus, core::LatLonController& controller, FrameRecorder* recorder,
          lcm_io::TelemetryPublisher* telemetry, lcm_io::LcmCommandInput* lcm_commands = nullptr,
          CommandSource source = CommandSource::kCan);
  UlcNode(const UlcNode&) = delete;  // rx_assembler_ points into assembler_
  UlcNode& operator=(const UlcNode&) = delete;

  /// Reads every frame waiting on the transport. Returns how many.
  std::size_t drain() noexcept;

  /// Takes the LCM messages waiting (LcmCommandInput::handle), stamped now_ns. Never blocks.
  /// Returns how many; 0 without an LCM input.
  std::size_t handle_lcm(std::int64_t now_ns) noexcept;
  /// LCM's descriptor for the loop's poll; -1 (which poll ignores) without an LCM input or after
  /// LCM failed.
  int lcm_fd() const noexcept { return lcm_commands_ != nullptr ? lcm_commands_->fd() : -1; }

  /// One control cycle stepped at now_ns. `timing` has begun this cycle (LoopTiming::begin);
  /// the step's duration is recorded in it. letting_go: step with the enable bits cleared.
  void cycle(std::int64_t now_ns, LoopTiming& timing, bool letting_go = false) noexcept;

  /// Sends EN=0 on every axis ever commanded (OutputEncoder::release), stamped now_ns.
  void release(std::int64_t now_ns) noexcept;

  const core::Inputs& inputs() const noexcept { return inputs_; }
  const core::Outputs& outputs() const noexcept { return *outputs_; }
  std::int64_t cycles() const noexcept { return cycles_; }
  BusCounts bus_counts() const noexcept;
  CommandCounts command_counts() const noexcept;
  CommandSource command_source() const noexcept { return source_; }
  const lcm_io::LcmCommandInput* lcm_commands() const noexcept { return lcm_commands_; }
  const bridge::AssemblerBase& assembler() const noexcept { return *rx_assembler_; }
  const bridge::OutputEncoder& encoder() const noexcept { return encoder_; }
  const can_io::Transport& transport() const noexcept { return bus_; }

 private:
  void send(const bridge::CycleFrames& frames, std::int64_t now_ns) noexcept;

  can_io::Transport& bus_;
  core::LatLonController& controller_;
  FrameRecorder* recorder_;
  lcm_io::TelemetryPublisher* telemetry_;
  lcm_io::LcmCommandInput* lcm_commands_;
  CommandSource source_;
  // The assembler of the command source: InputAssembler (CAN) or DirectInputAssembler (LCM).
  std::variant<bridge::InputAssembler, bridge::DirectInputAssembler> assembler_;
  bridge::AssemblerBase* rx_assembler_;                // assembler_'s
  bridge::DirectInputAssembler* direct_assembler_;  // assembler_'s with LCM as the source, else null
  bridge::OutputEncoder encoder_;
  TelemetryBuilder telemetry_builder_;
  std::array<TimedFrame, kRxBatch> rx_{};
  core::Inputs inputs_{};
  // The controller's own Outputs after the first cycle (LatLonController::step's reference, valid
  // until its next step); all-default ones before it.
  inline static const core::Outputs kNoOutputs{};
  const core::Outputs* outputs_ = &kNoOutputs;
  std::int64_t cycles_ = 0;
};

}  // namespace ulc::node
