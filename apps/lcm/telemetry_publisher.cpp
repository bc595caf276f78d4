#include "apps/lcm/telemetry_publisher.hpp"

#include <lcm/lcm-cpp.hpp>

#include <utility>

namespace ulc::lcm_io {

namespace {
constexpr std::size_t kReservedBytes = 4096;  // a telemetry_t with every limit named is ~1.5 kB
}

TelemetryPublisher::TelemetryPublisher(lcm::LCM& lcm, std::string channel)
    : lcm_(lcm), channel_(std::move(channel)), buffer_(kReservedBytes) {}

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
      lcm_.publish(channel_, buffer_.data(), static_cast<unsigned>(size)) != 0) {
    ++failed_;
    return false;
  }
  ++published_;
  return true;
}

}  // namespace ulc::lcm_io
