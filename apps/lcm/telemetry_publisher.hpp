#pragma once
// Publishes ulc_node's per-cycle telemetry (ulc_lcm::telemetry_t) on an LCM channel.
//
// Opening LCM may throw (construction only); publish() never throws. The message is encoded
// into a buffer reserved at construction, so a cycle allocates only if the message outgrows it
// (the diagnostics strings are its only variable part).

#include <lcm/lcm.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ulc_lcm/telemetry_t.hpp"

namespace ulc::telemetry {

inline constexpr const char* kDefaultChannel = "ULC_TELEMETRY";

class LcmOpenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TelemetryPublisher {
 public:
  /// Opens LCM at `url`; the empty string means LCM's default ($LCM_DEFAULT_URL, else
  /// udpm://239.255.76.67:7667?ttl=0). Throws LcmOpenError naming the URL if LCM refuses it.
  explicit TelemetryPublisher(const std::string& url, std::string channel = kDefaultChannel);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  /// Encodes and publishes one message. Returns false (and counts it) if encoding or sending
  /// failed; the node carries on, telemetry is never a reason to stop controlling.
  bool publish(const ulc_lcm::telemetry_t& msg) noexcept;

  const std::string& url() const { return url_; }
  const std::string& channel() const { return channel_; }
  std::int64_t published() const { return published_; }
  std::int64_t failed() const { return failed_; }

  /// The underlying LCM instance, for in-process subscribers (tests on memq://).
  lcm_t* lcm() const { return lcm_; }

 private:
  std::string url_;
  std::string channel_;
  lcm_t* lcm_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  std::int64_t published_ = 0;
  std::int64_t failed_ = 0;
};

}  // namespace ulc::telemetry
