#pragma once
// Fills the per-cycle LCM telemetry message (apps/lcm/ulc_telemetry.lcm) from what the cycle
// saw and decided. One message object is kept and refilled: its strings and arrays get their
// capacity at construction, so build() allocates nothing.

#include <cstdint>

#include "apps/lcm/command_input.hpp"
#include "apps/ulc_node/command_source.hpp"
#include "apps/ulc_node/loop_timing.hpp"
#include "ulc/core/io.hpp"
#include "ulc_lcm/telemetry_t.hpp"

namespace ulc::node {

/// The node's frame counters, as telemetry and the summary show them.
struct BusCounts {
  std::uint64_t frames_received = 0;  ///< read from the bus
  std::uint64_t frames_used = 0;      ///< decoded and handed to the controller
  std::uint64_t frames_rejected = 0;  ///< of the controller's ids but malformed: not used
  std::uint64_t frames_sent = 0;      ///< accepted by the transport
  std::uint64_t tx_queue_full = 0;    ///< not sent: transmit queue full
  std::uint64_t tx_failed = 0;        ///< not sent: interface down, invalid frame or other error
  std::uint64_t rx_dropped = 0;       ///< lost before the node read them
  std::uint64_t error_frames = 0;     ///< CAN error frames
};

/// Where the command comes from and what became of the other source's messages.
struct CommandCounts {
  CommandSource source = CommandSource::kCan;
  std::uint64_t can_cmd_ignored = 0;  ///< 0x076 frames ignored: the source is LCM
  std::uint64_t can_cfg_ignored = 0;  ///< 0x077 frames ignored: the source is LCM
  lcm_io::LcmChannelCounts lcm_cmd;   ///< ulc_command_t messages (all 0 without LCM input)
  lcm_io::LcmChannelCounts lcm_cfg;   ///< ulc_config_t messages
};

class TelemetryBuilder {
 public:
  TelemetryBuilder();

  /// The message for the cycle stepped at now_ns. Valid until the next call.
  const ulc_lcm::telemetry_t& build(std::int64_t now_ns, std::int64_t cycle,
                                    const core::Inputs& in, const core::Outputs& out,
                                    const CycleTiming& timing, const BusCounts& bus,
                                    const CommandCounts& commands) noexcept;

 private:
  ulc_lcm::telemetry_t msg_;
};

}  // namespace ulc::node
