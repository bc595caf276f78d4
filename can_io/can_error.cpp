#include "can_io/can_error.hpp"

#include <linux/can/error.h>

#include <cstdio>

namespace ulc::can_io {
namespace {

// Appends to buf[*n..size) without overflowing; keeps *n at most size - 1.
void append(char* buf, std::size_t size, std::size_t* n, const char* text) noexcept {
  while (*text != '\0' && *n + 1 < size) buf[(*n)++] = *text++;
  buf[*n] = '\0';
}

void append_bits(char* buf, std::size_t size, std::size_t* n, unsigned bits,
                 const char* const* names, unsigned count) noexcept {
  bool first = true;
  for (unsigned k = 0; k < count; ++k) {
    if ((bits & (1U << k)) == 0) continue;
    if (!first) append(buf, size, n, ",");
    append(buf, size, n, names[k]);
    first = false;
  }
}

constexpr const char* kControllerBits[] = {"rx-overflow",     "tx-overflow",      "rx-error-warning",
                                           "tx-error-warning", "rx-error-passive", "tx-error-passive",
                                           "back-to-error-active"};
constexpr const char* kProtocolBits[] = {"single-bit",  "frame-format",  "bit-stuffing",     "tx-dominant-bit",
                                         "tx-recessive-bit", "bus-overload", "active-error-announcement",
                                         "on-transmission"};

}  // namespace

CanErrorReport decode_error_frame(const CanFrame& f) noexcept {
  CanErrorReport r;
  r.classes = f.id;
  r.arbitration_bit = f.data[0];
  r.controller = f.data[1];
  r.protocol_type = f.data[2];
  r.protocol_location = f.data[3];
  r.transceiver = f.data[4];
  r.tx_error_count = f.data[6];
  r.rx_error_count = f.data[7];
  return r;
}

const char* describe(BusState state) noexcept {
  switch (state) {
    case BusState::error_active:
      return "error active";
    case BusState::error_warning:
      return "error warning";
    case BusState::error_passive:
      return "error passive";
    case BusState::bus_off:
      return "bus off";
  }
  return "unknown bus state";
}

void BusErrors::record(const CanErrorReport& r) noexcept {
  ++frames;
  last = r;
  const std::uint32_t c = r.classes;
  if ((c & CAN_ERR_TX_TIMEOUT) != 0) ++tx_timeout;
  if ((c & CAN_ERR_LOSTARB) != 0) ++lost_arbitration;
  if ((c & CAN_ERR_CRTL) != 0) {
    ++controller;
    if ((r.controller & CAN_ERR_CRTL_RX_OVERFLOW) != 0) ++rx_overflow;
    if ((r.controller & CAN_ERR_CRTL_TX_OVERFLOW) != 0) ++tx_overflow;
  }
  if ((c & CAN_ERR_PROT) != 0) ++protocol;
  if ((c & CAN_ERR_TRX) != 0) ++transceiver;
  if ((c & CAN_ERR_ACK) != 0) ++no_ack;
  if ((c & CAN_ERR_BUSOFF) != 0) ++bus_off;
  if ((c & CAN_ERR_BUSERROR) != 0) ++bus_error;
  if ((c & CAN_ERR_RESTARTED) != 0) ++restarted;

  constexpr std::uint8_t kPassive = CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE;
  constexpr std::uint8_t kWarning = CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING;
  const bool crtl = (c & CAN_ERR_CRTL) != 0;
  if ((c & CAN_ERR_BUSOFF) != 0) {
    state = BusState::bus_off;
  } else if ((c & CAN_ERR_RESTARTED) != 0) {  // NOLINT(bugprone-branch-clone): error_active again below, at a lower priority than passive and warning
    state = BusState::error_active;
  } else if (crtl && (r.controller & kPassive) != 0) {
    state = BusState::error_passive;
  } else if (crtl && (r.controller & kWarning) != 0) {
    state = BusState::error_warning;
  } else if (crtl && (r.controller & CAN_ERR_CRTL_ACTIVE) != 0) {
    state = BusState::error_active;
  }
}

std::size_t format_error_report(const CanErrorReport& r, char* buf, std::size_t size) noexcept {
  if (size == 0) return 0;
  std::size_t n = 0;
  buf[0] = '\0';
  bool first = true;
  auto item = [&](const char* text) {
    if (!first) append(buf, size, &n, ", ");
    append(buf, size, &n, text);
    first = false;
  };
  char num[48];  // the longest item below is 41 characters
  const std::uint32_t c = r.classes;
  if ((c & CAN_ERR_BUSOFF) != 0) item("bus off");
  if ((c & CAN_ERR_RESTARTED) != 0) item("controller restarted");
  if ((c & CAN_ERR_CRTL) != 0) {
    item("controller problem (");
    if (r.controller == 0) {
      append(buf, size, &n, "unspecified");
    } else {
      append_bits(buf, size, &n, r.controller, kControllerBits, 7);
    }
    append(buf, size, &n, ")");
  }
  if ((c & CAN_ERR_LOSTARB) != 0) {
    if (r.arbitration_bit != 0) {
      (void)std::snprintf(num, sizeof num, "lost arbitration at bit %u", static_cast<unsigned>(r.arbitration_bit));
      item(num);
    } else {
      item("lost arbitration");
    }
  }
  if ((c & CAN_ERR_PROT) != 0) {
    item("protocol violation (");
    if (r.protocol_type == 0) {
      append(buf, size, &n, "unspecified");
    } else {
      append_bits(buf, size, &n, r.protocol_type, kProtocolBits, 8);
    }
    (void)std::snprintf(num, sizeof num, ", location 0x%02X)", static_cast<unsigned>(r.protocol_location));
    append(buf, size, &n, num);
  }
  if ((c & CAN_ERR_TRX) != 0) {
    (void)std::snprintf(num, sizeof num, "transceiver status 0x%02X", static_cast<unsigned>(r.transceiver));
    item(num);
  }
  if ((c & CAN_ERR_ACK) != 0) item("no ACK on transmission");
  if ((c & CAN_ERR_TX_TIMEOUT) != 0) item("transmit timeout");
  if ((c & CAN_ERR_BUSERROR) != 0) item("bus error");
  if ((c & CAN_ERR_CNT) != 0 || r.tx_error_count != 0 || r.rx_error_count != 0) {
    (void)std::snprintf(num, sizeof num, "error counters tx %u rx %u", static_cast<unsigned>(r.tx_error_count),
                  static_cast<unsigned>(r.rx_error_count));
    item(num);
  }
  if (first) item("unspecified error");
  return n;
}

}  // namespace ulc::can_io
