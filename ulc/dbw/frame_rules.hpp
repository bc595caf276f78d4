#pragma once
// The decode rules every message shares, applied to a message's description (spec.hpp): the
// rejection checks in docs/protocol.md's order, the frame's mode, its reserved bits and the
// reserved-bit policy. Used by the typed decoders (codec.cpp) and by decode_signals
// (signals.cpp), so the two accept and reject exactly the same frames. Internal to ulc::dbw.

#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/spec.hpp"

namespace ulc::dbw::detail {

/// The payload of a frame as one little-endian word; only the first min(len, 8) bytes count.
inline std::uint64_t load(const CanFrame& f) {
  std::uint64_t p = 0;
  const unsigned n = f.len < 8 ? f.len : 8;
  for (unsigned i = 0; i < n; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p;
}

/// Checks `f` against `spec`. On success `payload` and `mode` (the mode field's raw value, or
/// kAnyMode) are set, and the status carries the reserved bits that were non-zero.
inline DecodeStatus open_frame(const CanFrame& f, const MessageSpec& spec, std::uint64_t& payload, std::int64_t& mode) {
  DecodeStatus s;
  const MessageDescriptor& d = *spec.descriptor;
  if (f.error) {
    s.error = DecodeError::kErrorFrame;
  } else if (f.extended) {
    s.error = DecodeError::kExtendedFrame;
  } else if (f.remote) {
    s.error = DecodeError::kRemoteFrame;
  } else if (f.id != d.id) {
    s.error = DecodeError::kWrongId;
  } else if (f.len > 8) {
    s.error = DecodeError::kBadDlc;
  } else if (f.len < d.length) {
    s.error = DecodeError::kShortLength;
  }
  if (!s.ok()) return s;
  const std::uint64_t p = load(f);
  const std::int64_t m = spec.mode_field >= 0 ? spec.fields[spec.mode_field].raw(p) : kAnyMode;
  s.reserved_bits = p & ~spec.used_bits(m);
  for (std::uint8_t i = 0; i < spec.closed_count; ++i) {
    const FieldSpec& c = spec.fields[spec.closed_fields[i]];
    if (!c.defined(c.raw(p))) {
      const bool page = spec.mode_is_page && spec.closed_fields[i] == spec.mode_field;
      s.error = page ? DecodeError::kUnknownMux : DecodeError::kUndefinedValue;
      s.field = c.name;
      return s;
    }
  }
  if (spec.policy == ReservedPolicy::kReject && s.reserved_set()) {
    s.error = DecodeError::kReservedBitsSet;
    s.field = spec.rejected_bits;
    return s;
  }
  payload = p;
  mode = m;
  return s;
}

}  // namespace ulc::dbw::detail
