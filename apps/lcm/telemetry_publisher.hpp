#pragma once
// Publishes ulc_node's per-cycle telemetry (ulc_lcm::telemetry_t) on an LCM channel.
//
// publish() never throws. The message is encoded into a buffer reserved at construction, so a
// cycle allocates only if the message outgrows it (the diagnostics strings are its only
// variable part).

#include <cstdint>
#include <string>
#include <vector>

#include "ulc_lcm/telemetry_t.hpp"

namespace lcm {
class LCM;
}

namespace ulc::lcm_io {

class TelemetryPublisher {
 public:
  /// Publishes on `lcm` (open_lcm(); it must outlive the publisher), channel `channel`.
  TelemetryPublisher(lcm::LCM& lcm, std::string channel);
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Encodes and publishes one message. Returns false (and counts it) if encoding or sending
  /// failed; the node carries on, telemetry is never a reason to stop controlling.
  bool publish(const ulc_lcm::telemetry_t& msg) noexcept;

  const std::string& channel() const { return channel_; }
  std::int64_t published() const { return published_; }
  std::int64_t failed() const { return failed_; }

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  std::vector<std::uint8_t> buffer_;
  std::int64_t published_ = 0;
  std::int64_t failed_ = 0;
};

}  // namespace ulc::lcm_io
