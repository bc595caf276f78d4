#include "apps/ulc_node/ulc_node.hpp"

#include <vector>

#include "apps/ulc_node/deadline_loop.hpp"

namespace ulc::node {

can_io::IdFilter controller_id_filter() {
  std::vector<can_io::CanId> ids;
  ids.reserve(bridge::kSlotCount);
  for (std::size_t i = 0; i < bridge::kSlotCount; ++i) {
    ids.push_back({bridge::slot_id(static_cast<bridge::Slot>(i)), false});
  }
  return can_io::IdFilter(ids);
}

UlcNode::UlcNode(can_io::Transport& bus, core::LatLonController& controller,
                 FrameRecorder* recorder, lcm_io::TelemetryPublisher* telemetry,
                 lcm_io::LcmCommandInput* lcm_commands, CommandSource source)
    : bus_(bus),
      controller_(controller),
      recorder_(recorder),
      telemetry_(telemetry),
      lcm_commands_(lcm_commands),
      source_(source),
      assembler_(source == CommandSource::kLcm
                     ? decltype(assembler_){std::in_place_type<bridge::DirectInputAssembler>}
                     : decltype(assembler_){std::in_place_type<bridge::InputAssembler>}),
      rx_assembler_(std::visit([](auto& a) -> bridge::AssemblerBase* { return &a; }, assembler_)),
      direct_assembler_(std::get_if<bridge::DirectInputAssembler>(&assembler_)) {}

std::size_t UlcNode::drain() noexcept {
  std::size_t total = 0;
  for (;;) {
    const std::size_t n = bus_.receive(rx_.data(), rx_.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (recorder_ != nullptr) recorder_->received(rx_[i]);
      rx_assembler_->accept(rx_[i]);
    }
    total += n;
    if (n < rx_.size()) return total;
  }
}

std::size_t UlcNode::handle_lcm(std::int64_t now_ns) noexcept {
  return lcm_commands_ != nullptr ? lcm_commands_->handle(now_ns, direct_assembler_) : 0;
}

void UlcNode::send(const bridge::CycleFrames& frames, std::int64_t now_ns) noexcept {
  // The cycle's frames in one batch (SocketCAN: one sendmmsg), in id order as encoded.
  std::array<can_io::SendResult, bridge::kMaxFramesPerCycle> results{};
  bus_.send_batch(frames.frames.data(), frames.count, results.data());
  if (recorder_ == nullptr) return;
  for (std::size_t i = 0; i < frames.count; ++i) {
    if (results[i] == can_io::SendResult::sent) recorder_->sent(TimedFrame{now_ns, frames.frames[i]});
  }
}

void UlcNode::cycle(std::int64_t now_ns, LoopTiming& timing, bool letting_go) noexcept {
  inputs_ = rx_assembler_->inputs(now_ns);
  if (letting_go) {
    dbw::UlcCmd& c = inputs_.command.msg;
    c.steer = c.pedals = c.shift = c.park = c.clear = false;
  }
  const std::int64_t step_start = monotonic_now_ns();
  outputs_ = &controller_.step(inputs_, now_ns);
  timing.step_took(monotonic_now_ns() - step_start);

  send(encoder_.encode(*outputs_), now_ns);
  if (telemetry_ != nullptr) {
    telemetry_->publish(telemetry_builder_.build(now_ns, cycles_, inputs_, *outputs_,
                                                 timing.current(), bus_counts(),
                                                 command_counts()));
  }
  ++cycles_;
}

void UlcNode::release(std::int64_t now_ns) noexcept { send(encoder_.release(), now_ns); }

BusCounts UlcNode::bus_counts() const noexcept {
  const can_io::TransportCounters& t = bus_.counters();
  const bridge::AssemblerCounters& a = rx_assembler_->counters();
  BusCounts b;
  b.frames_received = t.rx_frames;
  b.frames_used = a.used;
  b.frames_rejected = a.rejected;
  b.frames_sent = t.tx_frames;
  b.tx_queue_full = t.tx_queue_full;
  b.tx_failed = t.tx_failed + t.tx_invalid;
  b.rx_dropped = t.rx_dropped;
  b.error_frames = t.error_frames;
  return b;
}

CommandCounts UlcNode::command_counts() const noexcept {
  CommandCounts c;
  c.source = source_;
  if (source_ == CommandSource::kLcm) {
    c.can_cmd_ignored = rx_assembler_->stats(bridge::Slot::kUlcCmd).other_source;
    c.can_cfg_ignored = rx_assembler_->stats(bridge::Slot::kUlcCfg).other_source;
  }
  if (lcm_commands_ != nullptr) {
    c.lcm_cmd = lcm_commands_->command_counts();
    c.lcm_cfg = lcm_commands_->config_counts();
  }
  return c;
}

}  // namespace ulc::node
