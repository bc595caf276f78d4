#pragma once
// The decode rules every message shares, applied to a message's description (spec.hpp): the
// rejection checks in docs/protocol.md's order, the frame's mode, its reserved bits and the
// reserved-bit policy. Used by the typed decoders (codec.cpp), by decode_signals
// (signals.cpp) and by ulc_decode's per-message formatters, so all accept and reject exactly
// the same frames. Internal to ulc::dbw and ulc_decode.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/spec.hpp"

namespace ulc::dbw::detail {

/// The kDescriptors index of the frame's message; kDescriptors.size() for an error frame, an
/// extended frame or an id no message has, with the reason in `error`.
inline std::size_t message_index(const CanFrame& f, DecodeError& error) {
  if (f.error || f.extended) {
    error = f.error ? DecodeError::kErrorFrame : DecodeError::kExtendedFrame;
    return kDescriptors.size();
  }
  const std::size_t i = descriptor_index(f.id);
  if (i == kDescriptors.size()) error = DecodeError::kUnknownId;
  return i;
}

/// The payload of a frame as one little-endian word; only the first min(len, 8) bytes count.
inline std::uint64_t load(const CanFrame& f) {
  const unsigned n = f.len < 8 ? f.len : 8;
  const std::uint64_t kept = n == 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * n)) - 1;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  std::uint64_t p = 0;
  std::memcpy(&p, f.data.data(), sizeof p);  // one word, not a loop over the length
  return p & kept;
#else
  std::uint64_t p = 0;
  for (unsigned i = 0; i < 8; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p & kept;
#endif
}

/// The first closed field of S whose raw value is not defined, or nullptr.
template <const MessageSpec& S, std::size_t... K>
inline const FieldSpec* first_undefined(std::uint64_t p, std::index_sequence<K...>) {
  const FieldSpec* bad = nullptr;
  (void)((S.fields[S.closed_fields[K]].defined(S.fields[S.closed_fields[K]].raw(p))
              ? false
              : (bad = &S.fields[S.closed_fields[K]], true)) ||
         ...);
  return bad;
}

/// S.used_bits(mode), unrolled over the message's modes.
template <const MessageSpec& S, std::size_t... K>
inline std::uint64_t used_bits(std::int64_t mode, std::index_sequence<K...>) {
  std::uint64_t used = S.mode_field < 0 ? S.always_used : S.any_used;
  (void)((mode == S.modes[K].mode ? (used = S.modes[K].used, true) : false) || ...);
  return used;
}

/// Checks `f` against the message described by S, in docs/protocol.md's order. On success
/// `payload` and `mode` (the mode field's raw value, or kAnyMode) are set, and the status
/// carries the reserved bits that were non-zero. S is a template argument so that every
/// property of the description is a constant and the checks compile to straight-line code.
template <const MessageSpec& S>
inline DecodeStatus open_frame(const CanFrame& f, std::uint64_t& payload, std::int64_t& mode) {
  DecodeStatus s;
  constexpr const MessageDescriptor& d = *S.descriptor;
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
  std::int64_t m = kAnyMode;
  if constexpr (S.mode_field >= 0) m = S.fields[S.mode_field].raw(p);
  s.reserved_bits = p & ~used_bits<S>(m, std::make_index_sequence<S.mode_count>{});
  if constexpr (S.closed_count > 0) {
    if (const FieldSpec* bad = first_undefined<S>(p, std::make_index_sequence<S.closed_count>{})) {
      const bool page = S.mode_is_page && bad == &S.fields[S.mode_field < 0 ? 0 : S.mode_field];
      s.error = page ? DecodeError::kUnknownMux : DecodeError::kUndefinedValue;
      s.field = bad->name;
      return s;
    }
  }
  if constexpr (S.policy == ReservedPolicy::kReject) {
    if (s.reserved_set()) {
      s.error = DecodeError::kReservedBitsSet;
      s.field = S.rejected_bits;
      return s;
    }
  }
  payload = p;
  mode = m;
  return s;
}

}  // namespace ulc::dbw::detail
