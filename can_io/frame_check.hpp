#pragma once
// Whether a ulc::CanFrame can exist on a classic CAN bus (and so be sent or logged).
// Every writer in can_io (candump writer, SocketCAN and virtual-bus send) checks this first and
// refuses a frame that fails, rather than sending or logging something the wire cannot carry.

#include <cstdint>

#include "ulc/common/can_frame.hpp"

namespace ulc::can_io {

inline constexpr std::uint32_t kStandardIdMax = 0x7FF;       ///< 11-bit identifier
inline constexpr std::uint32_t kExtendedIdMax = 0x1FFFFFFF;  ///< 29-bit identifier
inline constexpr std::uint8_t kMaxDataLen = 8;               ///< classic CAN

/// The first thing wrong with a frame, or `none`.
enum class FrameFault : std::uint8_t {
  none,
  length_over_8,           ///< len > 8 (classic CAN carries at most 8 bytes)
  standard_id_over_11_bits,  ///< !extended && id > 0x7FF
  id_over_29_bits,         ///< id > 0x1FFFFFFF (also for error frames: the error class is 29 bits)
  remote_error_frame,      ///< error && remote: controllers never report such a thing
  extended_error_frame,    ///< error && extended: error frames carry no identifier format
};

/// Checks a frame against the rules above. Pure, allocation-free.
constexpr FrameFault check_frame(const CanFrame& f) noexcept {
  if (f.len > kMaxDataLen) return FrameFault::length_over_8;
  if (f.id > kExtendedIdMax) return FrameFault::id_over_29_bits;
  if (f.error) {
    if (f.remote) return FrameFault::remote_error_frame;
    if (f.extended) return FrameFault::extended_error_frame;
    return FrameFault::none;
  }
  if (!f.extended && f.id > kStandardIdMax) return FrameFault::standard_id_over_11_bits;
  return FrameFault::none;
}

/// A sentence for a fault, e.g. for a log line. Static storage; never null.
const char* describe(FrameFault fault) noexcept;

}  // namespace ulc::can_io
