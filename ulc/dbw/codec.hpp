#pragma once
// Pure encode and decode of every message in messages.hpp.
//
//   DecodeStatus decode(const CanFrame& frame, Msg& out);
//   EncodeStatus encode(const Msg& msg, CanFrame& out, const EncodeOptions& options = {});
//
// Both are pure functions: no allocation, no exceptions, no I/O, no global state. Both leave
// `out` untouched unless they succeed, so a caller can never act on a half-decoded message or
// send a half-encoded frame.
//
// Decoding
// --------
// A frame is rejected, in this order of checks, when it is an error frame, has an extended
// (29-bit) identifier, is a remote frame, carries another message's id, has a DLC above 8, is
// shorter than the message, carries an undefined value in an enumerated field whose meaning
// other fields depend on (brake CMD_TYPE 5 or 7..15, BTYPE 2..3, throttle CMD_TYPE 3..15, gear
// 6..7, gear REJECT 3..4), carries an undefined license MUX, or violates the reserved-bits
// policy below. The reason and the offending field come back in DecodeStatus. Decoded values
// are what the wire says in engineering units (raw * scale), before any receiver-side
// saturation or defaulting; the two spec-defined special raw values are honoured: SVEL raw 0
// means 500 deg/s (no limit) and BRKTRQR/BRKTRQA 0xFFF mean "invalid" (valid flag false, value 0).
//
// Reserved ("Unimplemented: set to 0") bits policy
// ------------------------------------------------
// Every decode reports in DecodeStatus::reserved_bits exactly which reserved bits of the frame
// were non-zero (bit n = bit n of the payload; bytes beyond the message's length are reserved).
// Reports are accepted whatever their reserved bits hold: real module firmware fills bits the
// datasheet leaves unimplemented (0x075 bits 24-30 gear_num/ign_stat, 0x064 bit 22 ALERT from
// newer drivers), and dropping a report would hide real vehicle state. Commands are accepted
// too, with one exception: the ULC command 0x076 is rejected (kReservedBitsSet) when any of its
// bits 38-63 is non-zero, because newer ULC interfaces put the accel mode and coast flags in
// bits 38/39 and a watchdog counter in byte 7; reading such a frame as a speed command would
// drive the car at an acceleration taken for a speed. Other commands are accepted with the flag
// raised, because the ULC reads foreign 0x060/0x062/0x064 to detect preemption and must not
// miss them. The flag is the receiver's to count.
//
// Encoding
// --------
// Each field's value is divided by its scale and rounded (to nearest, half away from zero, by
// default; toward zero with Rounding::kTowardZero, as the Dataspeed ROS drivers do), then
// saturated to the field's range: the range the spec states for the field where it states one
// (SCMD +-550 deg / +-5 N-m, SVEL 2..500 deg/s, percentages 0..100 %, brake torque 0..12282
// N-m, brake decel 0..10 m/s^2, pedal fractions 0..1), otherwise the range the wire can carry
// (LIN_VEL -81.92..81.9175 m/s; the receiver's own saturation to [-7, 45] m/s is not the
// encoder's business). EncodeStatus counts the saturated fields and names the first. A NaN in
// any field, or an undefined enum value, is refused with an error naming the field: no frame.
// Reserved bits are always encoded as 0. Encoded frames have the descriptor's DLC.
//
// Mode-dependent fields
// ---------------------
// SteeringCmd::scmd (deg or N-m by cmd_type), SteeringReport::cmd (deg or N-m by tmode),
// UlcCmd::yaw_cmd (rad/s or 1/m by curv), BrakeCmd::pcmd (by cmd_type; kNone carries no value:
// its PCMD bits are reserved and encoded 0), BrakeReport pi/pc/po (by btype).
//
// Bit layouts, scales and ranges of every field: docs/protocol.md and the DBC
// ulc/dbw/pacifica_dbw.dbc (checked against this codec with cantools by tests/dbw).

#include <cstdint>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/messages.hpp"

namespace ulc::dbw {

// ---------------------------------------------------------------------------------------------
// Decoding

enum class DecodeError : std::uint8_t {
  kNone = 0,
  kUnknownId,        ///< no message of this protocol has the id (decode_frame in signals.hpp)
  kErrorFrame,       ///< the controller reported an error frame
  kExtendedFrame,    ///< 29-bit identifier; this protocol uses 11-bit identifiers only
  kRemoteFrame,      ///< remote transmission request, no data
  kWrongId,          ///< the frame is another message
  kBadDlc,           ///< DLC above 8 (not a classic CAN frame)
  kShortLength,      ///< fewer data bytes than the message has
  kUndefinedValue,   ///< an enumerated field holds a value the protocol does not define
  kUnknownMux,       ///< 0x07E page whose MUX is not one of 0x00, 0x80..0x85
  kReservedBitsSet,  ///< reserved bits set where the policy rejects them (0x076 bits 38-63)
};

/// A short, stable, human-readable reason, e.g. "short length".
const char* to_string(DecodeError error);

struct DecodeStatus {
  DecodeError error = DecodeError::kNone;
  const char* field = nullptr;     ///< the offending field for kUndefinedValue/kUnknownMux/...
  std::uint64_t reserved_bits = 0;  ///< non-zero reserved bits seen (also set when rejected)

  constexpr bool ok() const { return error == DecodeError::kNone; }
  constexpr bool reserved_set() const { return reserved_bits != 0; }
};

[[nodiscard]] DecodeStatus decode(const CanFrame& frame, BrakeCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, BrakeReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, ThrottleCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, ThrottleReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, SteeringCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, SteeringReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, GearCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, GearReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, TurnSignalCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, MiscReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, WheelSpeedReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, WheelPositionReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, BrakeInfoReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, ThrottleInfoReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, UlcCmd& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, UlcCfg& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, UlcReport& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, License& out);
[[nodiscard]] DecodeStatus decode(const CanFrame& frame, Version& out);

/// Convenience: the message and its status together. `msg` is default-constructed on error.
template <class Msg>
struct Decoded {
  Msg msg{};
  DecodeStatus status;
  constexpr bool ok() const { return status.ok(); }
};

template <class Msg>
Decoded<Msg> decode_as(const CanFrame& frame) {
  Decoded<Msg> d;
  d.status = decode(frame, d.msg);
  return d;
}

// ---------------------------------------------------------------------------------------------
// Encoding

enum class Rounding : std::uint8_t {
  kNearest,     ///< round half away from zero (default)
  kTowardZero,  ///< truncate, as the Dataspeed ROS drivers do
};

struct EncodeOptions {
  Rounding rounding = Rounding::kNearest;
};

enum class EncodeError : std::uint8_t {
  kNone = 0,
  kNotANumber,      ///< a field is NaN; no frame produced
  kUndefinedValue,  ///< an enum field holds a value the protocol does not define
};

const char* to_string(EncodeError error);

/// One field's problem: its spec name, the value given and the range it must lie in.
struct FieldIssue {
  const char* field = nullptr;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
};

struct EncodeStatus {
  EncodeError error = EncodeError::kNone;
  FieldIssue refused;                 ///< the field that caused `error`
  std::uint8_t saturated_count = 0;   ///< how many fields were saturated to their range
  FieldIssue first_saturated;         ///< the first of them (field == nullptr if none)

  constexpr bool ok() const { return error == EncodeError::kNone; }
  constexpr bool saturated() const { return saturated_count != 0; }
};

[[nodiscard]] EncodeStatus encode(const BrakeCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const BrakeReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const ThrottleCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const ThrottleReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const SteeringCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const SteeringReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const GearCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const GearReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const TurnSignalCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const MiscReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const WheelSpeedReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const WheelPositionReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const BrakeInfoReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const ThrottleInfoReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const UlcCmd& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const UlcCfg& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const UlcReport& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const License& msg, CanFrame& out, const EncodeOptions& options = {});
[[nodiscard]] EncodeStatus encode(const Version& msg, CanFrame& out, const EncodeOptions& options = {});

}  // namespace ulc::dbw
