#include "can_io/frame_check.hpp"

namespace ulc::can_io {

const char* describe(FrameFault fault) noexcept {
  switch (fault) {
    case FrameFault::none:
      return "valid classic CAN frame";
    case FrameFault::length_over_8:
      return "data length over 8 bytes (classic CAN allows 0..8)";
    case FrameFault::standard_id_over_11_bits:
      return "standard (11-bit) identifier over 0x7FF";
    case FrameFault::id_over_29_bits:
      return "identifier over 0x1FFFFFFF (29 bits)";
    case FrameFault::remote_error_frame:
      return "frame marked both error and remote";
    case FrameFault::extended_error_frame:
      return "error frame marked extended (error frames carry a 29-bit class, no id format)";
  }
  return "unknown frame fault";
}

}  // namespace ulc::can_io
