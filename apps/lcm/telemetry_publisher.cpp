#include "apps/lcm/telemetry_publisher.hpp"

#include <utility>

namespace ulc::telemetry {

namespace {
constexpr std::size_t kReservedBytes = 4096;  // a telemetry_t with every limit named is ~1.5 kB
}

TelemetryPublisher::TelemetryPublisher(const std::string& url, std::string channel)
    : url_(url), channel_(std::move(channel)), buffer_(kReservedBytes) {
  lcm_ = lcm_create(url_.empty() ? nullptr : url_.c_str());
  if (lcm_ == nullptr) {
    throw LcmOpenError("LCM cannot open " +
                       (url_.empty() ? std::string("its default URL (udpm multicast; is there a "
                                                   "multicast route?)")
                                     : "'" + url_ + "'") +
                       "; give another with --lcm URL, e.g. --lcm memq:// for none outside the "
                       "process");
  }
}

TelemetryPublisher::~TelemetryPublisher() { lcm_destroy(lcm_); }

bool TelemetryPublisher::publish(const ulc_lcm::telemetry_t& msg) noexcept {
  const int size = msg.getEncodedSize();
  if (size < 0) {
    ++failed_;
    return false;
  }
  if (static_cast<std::size_t>(size) > buffer_.size()) {
    try {
      buffer_.resize(static_cast<std::size_t>(size));
    } catch (...) {
      ++failed_;
      return false;
    }
  }
  if (msg.encode(buffer_.data(), 0, size) != size ||
      lcm_publish(lcm_, channel_.c_str(), buffer_.data(), static_cast<unsigned>(size)) != 0) {
    ++failed_;
    return false;
  }
  ++published_;
  return true;
}

}  // namespace ulc::telemetry
