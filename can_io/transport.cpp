#include "can_io/transport.hpp"

namespace ulc::can_io {

const char* describe(SendResult result) noexcept {
  switch (result) {
    case SendResult::sent:
      return "sent";
    case SendResult::queue_full:
      return "transmit queue full, frame not sent";
    case SendResult::invalid_frame:
      return "invalid frame, not sent";
    case SendResult::interface_down:
      return "interface is down, frame not sent";
    case SendResult::failed:
      return "send failed, frame not sent";
  }
  return "unknown send result";
}

}  // namespace ulc::can_io
