#pragma once
// The one CAN frame type shared by the protocol library (ulc/dbw), the transports (can_io),
// the simulator (ulc/sim) and the apps. It carries bytes only; what they mean is dbw's business.

#include <array>
#include <cstdint>

namespace ulc {

/// Classic CAN frame (ISO 11898-1), at most 8 data bytes.
struct CanFrame {
  std::uint32_t id = 0;             ///< 11-bit (standard) or 29-bit (extended) identifier
  std::uint8_t len = 0;             ///< data length code, 0..8
  bool extended = false;            ///< 29-bit identifier
  bool remote = false;              ///< remote transmission request (no data)
  bool error = false;               ///< error frame reported by the controller (can_io only)
  std::array<std::uint8_t, 8> data{};  ///< payload; bytes past len are zero

  friend bool operator==(const CanFrame& a, const CanFrame& b) {
    return a.id == b.id && a.len == b.len && a.extended == b.extended && a.remote == b.remote &&
           a.error == b.error && a.data == b.data;
  }
  friend bool operator!=(const CanFrame& a, const CanFrame& b) { return !(a == b); }
};

/// A frame with the time it was received or is to be sent, in nanoseconds on the caller's clock
/// (CLOCK_MONOTONIC in ulc_node, simulated time in the simulator, log time in a candump file).
struct TimedFrame {
  std::int64_t t_ns = 0;
  CanFrame frame;
};

}  // namespace ulc
