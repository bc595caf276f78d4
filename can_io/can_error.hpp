#pragma once
// CAN controller error frames (SocketCAN's CAN_ERR_FLAG frames, linux/can/error.h), decoded
// and counted. A transport never hands an error frame out as data: it decodes it here and
// keeps the counts and the bus state in a BusErrors record the caller can read.
//
// Layout of an error frame (CanFrame::error = true): id = the CAN_ERR_* class bits; data[0] =
// bit where arbitration was lost, data[1] = controller problem bits, data[2..3] = protocol
// violation type and location, data[4] = transceiver status, data[6..7] = TX and RX error
// counters.

#include <cstddef>
#include <cstdint>

#include "ulc/common/can_frame.hpp"

namespace ulc::can_io {

/// An error frame's content, by field.
struct CanErrorReport {
  std::uint32_t classes = 0;           ///< CAN_ERR_* class bits (CAN_ERR_BUSOFF, CAN_ERR_CRTL...)
  std::uint8_t arbitration_bit = 0;    ///< data[0]: bit where arbitration was lost (0 = unknown)
  std::uint8_t controller = 0;         ///< data[1]: CAN_ERR_CRTL_* bits
  std::uint8_t protocol_type = 0;      ///< data[2]: CAN_ERR_PROT_* bits
  std::uint8_t protocol_location = 0;  ///< data[3]: CAN_ERR_PROT_LOC_* value
  std::uint8_t transceiver = 0;        ///< data[4]: CAN_ERR_TRX_* value
  std::uint8_t tx_error_count = 0;     ///< data[6]: transmit error counter
  std::uint8_t rx_error_count = 0;     ///< data[7]: receive error counter
};

/// Reads the fields of an error frame (the caller has checked frame.error).
CanErrorReport decode_error_frame(const CanFrame& frame) noexcept;

/// The controller's fault confinement state as last reported (ISO 11898-1).
enum class BusState : std::uint8_t {
  error_active,   ///< normal (also after CAN_ERR_RESTARTED or CAN_ERR_CRTL_ACTIVE)
  error_warning,  ///< an error counter reached 96 (CAN_ERR_CRTL_RX/TX_WARNING)
  error_passive,  ///< an error counter reached 128 (CAN_ERR_CRTL_RX/TX_PASSIVE)
  bus_off,        ///< TX counter over 255: the controller no longer sends (CAN_ERR_BUSOFF)
};

const char* describe(BusState state) noexcept;

/// Error frames received, counted by class, and the state they leave the bus in.
/// One error frame may carry several classes; each is counted.
struct BusErrors {
  BusState state = BusState::error_active;
  CanErrorReport last{};             ///< the most recent error frame
  std::uint64_t frames = 0;          ///< error frames received
  std::uint64_t tx_timeout = 0;      ///< CAN_ERR_TX_TIMEOUT
  std::uint64_t lost_arbitration = 0;  ///< CAN_ERR_LOSTARB
  std::uint64_t controller = 0;      ///< CAN_ERR_CRTL (details below)
  std::uint64_t protocol = 0;        ///< CAN_ERR_PROT
  std::uint64_t transceiver = 0;     ///< CAN_ERR_TRX
  std::uint64_t no_ack = 0;          ///< CAN_ERR_ACK: nobody acknowledged our frame
  std::uint64_t bus_off = 0;         ///< CAN_ERR_BUSOFF
  std::uint64_t bus_error = 0;       ///< CAN_ERR_BUSERROR
  std::uint64_t restarted = 0;       ///< CAN_ERR_RESTARTED
  std::uint64_t rx_overflow = 0;     ///< CAN_ERR_CRTL_RX_OVERFLOW: the controller lost frames
  std::uint64_t tx_overflow = 0;     ///< CAN_ERR_CRTL_TX_OVERFLOW

  /// Counts one error frame and updates `state`: bus-off wins, then restarted (active), then
  /// passive, warning, and CAN_ERR_CRTL_ACTIVE (active), in that order.
  void record(const CanErrorReport& report) noexcept;
};

/// Writes a one-line description, e.g. "controller problem (rx-error-passive), error counters
/// tx 0 rx 130", into buf (NUL-terminated, truncated to size). Returns the length written.
std::size_t format_error_report(const CanErrorReport& report, char* buf, std::size_t size) noexcept;

}  // namespace ulc::can_io
