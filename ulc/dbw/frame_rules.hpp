#pragma once
// The decode rules every message shares, applied to a message's description (spec.hpp): the
// rejection checks in docs/protocol.md's order, the frame's mode, its reserved bits and the
// reserved-bit policy. Used by the typed decoders (codec.cpp), by decode_signals
// (signals.cpp) and by ulc_decode's per-message formatters, so all accept and reject exactly
// the same frames. Internal to ulc::dbw and ulc_decode.

#include <array>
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

/// A value known at compile time as a constant of its own: `kConst<f.start>` for a field `f`
/// of a description. The compiler folds `f.start` either way; clang's static analyzer does
/// not: it cannot evaluate the descriptions' constexpr initializers, so to it `f.len` is an
/// unknown number and every branch on one (FieldSpec::raw's `len >= 64`, its sign, a mode
/// comparison) split each path of a per-message function in two. Those functions ran to the
/// analyzer's step budget (clang-tidy's CPU time, docs/reliability.md); a template argument is
/// a number to it. Used wherever the per-message code reads its description at run time. For
/// the same reason a value computed from the description is a variable template or a kConst,
/// never a local `constexpr` variable: the analyzer explores a local's initializer as code
/// (a search over the unknown description splits its paths at every comparison).
template <auto V>
inline constexpr decltype(V) kConst = V;

/// Field I of S's raw value in `payload` (FieldSpec::raw, its bits and sign as constants).
template <const MessageSpec& S, std::size_t I>
inline std::int64_t raw_at(std::uint64_t payload) {
  constexpr const FieldSpec& f = S.fields[I];
  const std::uint64_t u = (payload & kConst<f.mask()>) >> kConst<f.start>;
  if constexpr (f.sign == Sign::kUnsigned) {
    return static_cast<std::int64_t>(u);
  } else {
    return static_cast<std::int64_t>(u ^ kConst<static_cast<std::uint64_t>(1) << (f.len - 1)>) - kConst<static_cast<std::int64_t>(1) << (f.len - 1)>;
  }
}

/// FieldSpec::defined_bits of field I of S.
template <const MessageSpec& S, std::size_t I>
inline constexpr std::array<std::uint64_t, 4> kDefinedBits = {S.fields[I].defined_bits[0], S.fields[I].defined_bits[1],
                                                               S.fields[I].defined_bits[2], S.fields[I].defined_bits[3]};

/// Whether raw value v of field I of S is defined (FieldSpec::defined, its bitmap a constant).
template <const MessageSpec& S, std::size_t I>
inline bool defined_at(std::int64_t v) {
  if constexpr (!S.fields[I].closed) {
    return true;
  } else {
    return v >= 0 && v < 256 && ((kDefinedBits<S, I>[static_cast<std::size_t>(v >> 6)] >> (v & 63)) & 1u) != 0;
  }
}

/// Field I of S's value names by raw value: slot r holds FieldSpec::value_name(r) (the first
/// name of r in the value table), the table one past the largest raw value named.
template <const MessageSpec& S, std::size_t I, std::size_t N>
constexpr std::array<const char*, N> names_by_raw() {
  std::array<const char*, N> names{};
  const FieldSpec& f = S.fields[I];
  for (std::uint8_t i = f.value_count; i-- > 0;) names[static_cast<std::size_t>(f.values[i].raw)] = f.values[i].name;
  return names;
}
template <const MessageSpec& S, std::size_t I>
constexpr std::size_t name_slots() {
  std::int64_t hi = -1;
  const FieldSpec& f = S.fields[I];
  for (std::uint8_t i = 0; i < f.value_count; ++i) {
    if (f.values[i].raw < 0 || f.values[i].raw > 255) return 0;  // not a small table: refused below
    hi = f.values[i].raw > hi ? f.values[i].raw : hi;
  }
  return static_cast<std::size_t>(hi + 1);
}

template <const MessageSpec& S, std::size_t I>
inline constexpr auto kNamesByRaw = names_by_raw<S, I, name_slots<S, I>()>();

/// FieldSpec::value_name of field I of S, looked up by the raw value instead of searched for.
template <const MessageSpec& S, std::size_t I>
inline const char* value_name_at(std::int64_t v) {
  static_assert(name_slots<S, I>() > 0, "an enum names raw values 0..255");
  if (v < 0 || v >= kConst<static_cast<std::int64_t>(name_slots<S, I>())>) {
    return nullptr;
  }
  const auto& names = kNamesByRaw<S, I>;
  return names[static_cast<std::size_t>(v)];
}

/// The index of the first closed field of S whose raw value is not defined, or S.field_count.
template <const MessageSpec& S, std::size_t... K>
inline std::size_t first_undefined(std::uint64_t p, std::index_sequence<K...>) {
  std::size_t bad = kConst<static_cast<std::size_t>(S.field_count)>;
  (void)((defined_at<S, S.closed_fields[K]>(raw_at<S, S.closed_fields[K]>(p))
              ? false
              : (bad = kConst<static_cast<std::size_t>(S.closed_fields[K])>, true)) ||
         ...);
  return bad;
}

/// S.used_bits(mode), unrolled over the message's modes.
template <const MessageSpec& S, std::size_t... K>
inline std::uint64_t used_bits([[maybe_unused]] std::int64_t mode, std::index_sequence<K...>) {
  std::uint64_t used = kConst<S.mode_field < 0 ? S.always_used : S.any_used>;
  (void)(((mode == kConst<static_cast<std::int64_t>(S.modes[K].mode)>) && (used = kConst<S.modes[K].used>, true)) || ...);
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
  } else if (f.id != kConst<d.id>) {
    s.error = DecodeError::kWrongId;
  } else if (f.len > 8) {
    s.error = DecodeError::kBadDlc;
  } else if (f.len < kConst<d.length>) {
    s.error = DecodeError::kShortLength;
  }
  if (!s.ok()) return s;
  const std::uint64_t p = load(f);
  std::int64_t m = kAnyMode;
  if constexpr (S.mode_field >= 0) m = raw_at<S, S.mode_field>(p);
  s.reserved_bits = p & ~used_bits<S>(m, std::make_index_sequence<S.mode_count>{});
  if constexpr (S.closed_count > 0) {
    const std::size_t bad = first_undefined<S>(p, std::make_index_sequence<S.closed_count>{});
    if (bad != kConst<static_cast<std::size_t>(S.field_count)>) {
      const bool page = kConst<S.mode_is_page> && bad == kConst<static_cast<std::size_t>(S.mode_field)>;
      s.error = page ? DecodeError::kUnknownMux : DecodeError::kUndefinedValue;
      s.field = S.fields[bad].name;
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
