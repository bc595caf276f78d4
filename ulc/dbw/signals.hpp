#pragma once
// Any frame of the protocol as a flat list of named signals, for tools that print or compare
// frames without knowing their types (ulc_decode, the cantools cross-check).
//
//   const FrameSignals s = decode_signals(frame);
//   if (s.status.ok()) for (const Signal& x : s) printf("%s=%g\n", x.name, x.value);
//
// Derived from the messages' descriptions (pacifica.hpp) with the same frame rules as the typed
// decoders of codec.hpp (frame_rules.hpp), so it accepts and rejects exactly what they do.
// Names are the spec's (SCMD, LIN_VEL, VIN00, ...) and, for the reference-csv frames, the
// csv's (PCMD, CMD_TYPE, ENABLED, ...). Values are the wire's in the spec's units (raw times
// scale; mode-dependent fields in the unit their mode selects; enums and flags as numbers),
// except SVEL raw 0, which is 500 deg/s as the spec says. Two renames keep names unique within
// a message: 0x07E bit 17 (the feature's TRIAL) is FEATURE_TRIAL; everything else is verbatim.
// A PCMD under CMD_TYPE 0 (none) carries nothing and is not listed.
//
// No allocation: the list lives in a fixed array.

#include <array>
#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/codec.hpp"
#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/spec.hpp"

namespace ulc::dbw {

struct Signal {
  const char* name = nullptr;
  double value = 0.0;
  const char* unit = "";       ///< "deg", "N-m", "km/h", ...; "char" for VIN/date characters;
                               ///< "" for fractions, counts, enums and flags
  bool flag = false;           ///< a one-bit signal (value 0 or 1)
  const char* note = nullptr;  ///< spec meaning of a special raw value: "invalid", "no limit"
  const char* label = nullptr; ///< an enum value's name ("DRIVE", "PEDAL", "LEFT", ...)
  FieldKind kind = FieldKind::kValue;  ///< how the field is read (kChar for VIN/date characters)
  const FieldSpec* field = nullptr;    ///< the field's description (name_len, unit_len, ...)
  bool special = false;                ///< the raw value is the field's special one (note set)
  std::int64_t raw = 0;                ///< the raw value on the wire (sign-extended)
};

/// The most signals any message has (0x069: TRNSTAT and 14 buttons).
inline constexpr std::size_t kMaxSignals = 16;

struct FrameSignals {
  const MessageDescriptor* descriptor = nullptr;  ///< nullptr when the id is unknown
  const MessageSpec* spec = nullptr;               ///< the message's description (nullptr likewise)
  DecodeStatus status;                             ///< kUnknownId when descriptor is nullptr
  std::array<Signal, kMaxSignals> signals{};
  std::uint8_t count = 0;  ///< 0 unless status.ok()

  const Signal* begin() const { return signals.data(); }
  const Signal* end() const { return signals.data() + count; }
};

/// Decodes `frame` by its id. Never fails silently: an unknown id gives kUnknownId, a frame
/// the typed decoder rejects gives its reason, and in both cases no signals.
FrameSignals decode_signals(const CanFrame& frame);
/// The same into `out` (overwritten), for callers that keep one FrameSignals across frames.
void decode_signals(const CanFrame& frame, FrameSignals& out);

/// The description of the message with `can_id`, or nullptr (kMessages[i] is kDescriptors[i]'s).
const MessageSpec* find_spec(std::uint32_t can_id);

}  // namespace ulc::dbw
