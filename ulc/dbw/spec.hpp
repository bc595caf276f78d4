#pragma once
// A CAN message described once, as data (in the manner of opendbc): every field's spec name,
// bits, signedness, exact scale, encode range, unit and kind; which value of the message's
// mode field selects it (YAW_CMD by CURV, PCMD by CMD_TYPE, the 0x07E pages by MUX); its value
// table and special raw values; and the message's reserved-bit policy. Reserved bits are not
// listed: they are the bits no field of the frame's mode covers, within the DLC.
//
// Everything the library does with a message is derived from its description:
//   - decode and encode of the typed structs (codec.cpp: each struct member is bound to a
//     field by name; the description decides bits, scale, mode, saturation and refusal);
//   - the signal listing of decode_signals (signals.hpp) and so ulc_decode's output;
//   - the DBC (`ulc_decode --dbc`, which must equal ulc/dbw/pacifica_dbw.dbc) and the field
//     tables of docs/protocol.md.
// The Pacifica's descriptions are in pacifica.hpp; a second platform's modules would be a
// second such file. Header-only, constexpr, allocation-free.

#include <cstddef>
#include <cstdint>

#include "ulc/dbw/descriptors.hpp"

namespace ulc::dbw {

/// How a field is read and listed.
enum class FieldKind : std::uint8_t {
  kValue,    ///< an engineering value, raw * scale in `unit` (SCMD, LIN_VEL, PCMD)
  kInteger,  ///< a count or index, listed as a plain number (COUNT, WDCSRC, BTYPE, MUX, MAJOR)
  kFlag,     ///< one bit, listed among the set flags (EN, CURV, TMODE)
  kEnum,     ///< an enumeration, listed by its value's name (GCMD=DRIVE)
  kChar,     ///< one character of a string (VIN, build date)
};

/// The name of one raw value: an enum's value, or a special raw value (SVEL 0, BRKTRQR 0xFFF).
struct ValueName {
  std::int64_t raw;
  const char* name;
};

/// value = raw * num / den, kept as an exact rational so a decoded value is the double nearest
/// the true value (raw 3 at 1/10 decodes to 0.3, not 0.30000000000000004).
struct Scale {
  std::int64_t num;
  std::int64_t den;
  constexpr double step() const { return static_cast<double>(num) / static_cast<double>(den); }
  constexpr double value(std::int64_t raw) const {
    return static_cast<double>(raw * num) / static_cast<double>(den);
  }
};

/// What a field's special raw value means (the spec's logic beyond raw * scale).
enum class Special : std::uint8_t {
  kNone,
  kNoLimit,  ///< `special_raw` decodes as `special_value` (SVEL raw 0 = 500 deg/s, no limit)
  kInvalid,  ///< `special_raw` means "invalid": the struct's valid flag is false, the value 0
};

enum class Sign : std::uint8_t { kUnsigned, kSigned };

/// `mode` of a field present whatever the mode.
inline constexpr std::int16_t kAnyMode = -1;

constexpr std::uint8_t length_of(const char* s) {
  std::uint8_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}

struct FieldSpec {
  const char* name;       ///< the spec's name (SCMD); structs, decode_signals and ulc_decode use it
  const char* dbc_name;   ///< unique within the message: FIELD_MODE when mode-dependent (SCMD_ANGLE)
  std::uint8_t start;     ///< least significant bit; bit n is bit n % 8 of byte n / 8 (Intel)
  std::uint8_t len;       ///< width in bits
  Sign sign;              ///< two's complement of its own width when signed
  Scale scale;
  std::int64_t raw_min;   ///< the encode range, raw: an encoder saturates to it
  std::int64_t raw_max;
  const char* unit;       ///< "deg", "N-m", ...; "" for fractions, counts, enums and flags
  FieldKind kind;
  std::int16_t mode = kAnyMode;  ///< the mode-field value that selects this field, or kAnyMode
  const ValueName* values = nullptr;  ///< value table (enum names, special values)
  std::uint8_t value_count = 0;
  bool closed = false;    ///< only the raw values of `values` are defined: others are rejected
  std::uint64_t defined_bits[4] = {};  ///< closed: bit r set when raw value r (< 256) is defined
  Special special = Special::kNone;
  std::int64_t special_raw = 0;
  double special_value = 0.0;     ///< kNoLimit: the value `special_raw` stands for
  const char* special_note = nullptr;  ///< "no limit", "invalid": how a listing marks it
  const char* notes = "";         ///< docs/protocol.md's Notes column
  std::uint8_t name_len = 0;      ///< strlen(name), for printers
  std::uint8_t unit_len = 0;      ///< strlen(unit)
  /// The value as an exact decimal: raw * decimal_mult / 10^decimal_digits, when the scale's
  /// denominator divides a power of ten (1/10, 1/128, 61/10^7, 25/16; not 1/65535: then -1).
  /// Printers format numbers from it without floating point.
  std::int8_t decimal_digits = -1;
  std::int64_t decimal_mult = 0;

  constexpr std::uint64_t mask() const {
    return (len >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << len) - 1) << start;
  }
  constexpr std::int64_t raw(std::uint64_t payload) const {
    const std::uint64_t u = (payload >> start) & (len >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << len) - 1);
    if (sign == Sign::kUnsigned) return static_cast<std::int64_t>(u);
    const std::uint64_t top = std::uint64_t{1} << (len - 1);
    return static_cast<std::int64_t>(u ^ top) - static_cast<std::int64_t>(top);
  }
  constexpr double min_value() const { return scale.value(raw_min); }
  constexpr double max_value() const { return scale.value(raw_max); }
  /// The name of raw value `v` in the value table, or nullptr.
  constexpr const char* value_name(std::int64_t v) const {
    for (std::uint8_t i = 0; i < value_count; ++i) {
      if (values[i].raw == v) return values[i].name;
    }
    return nullptr;
  }
  constexpr bool defined(std::int64_t v) const {
    return !closed || (v >= 0 && v < 256 && ((defined_bits[v >> 6] >> (v & 63)) & 1u) != 0);
  }

  // Builders for the description files: value("SCMD", ...).in_mode("SCMD_ANGLE", 0).note("...")
  template <std::size_t N>
  constexpr FieldSpec with_values(const ValueName (&table)[N]) const {
    FieldSpec f = *this;
    f.values = table;
    f.value_count = static_cast<std::uint8_t>(N);
    return f;
  }
  /// Only the table's values are defined (decode rejects, encode refuses the others); the
  /// encode range becomes [first, last] of the table. Closed fields are at most 8 bits wide.
  constexpr FieldSpec closed_set() const {
    FieldSpec f = *this;
    f.closed = true;
    for (std::uint8_t i = 0; i < value_count; ++i) {
      if (values[i].raw >= 0 && values[i].raw < 256) f.defined_bits[values[i].raw >> 6] |= std::uint64_t{1} << (values[i].raw & 63);
    }
    f.raw_min = values[0].raw;
    f.raw_max = values[value_count - 1].raw;
    return f;
  }
  constexpr FieldSpec in_mode(const char* dbc, std::int16_t m) const {
    FieldSpec f = *this;
    f.dbc_name = dbc;
    f.mode = m;
    return f;
  }
  constexpr FieldSpec no_limit_at(std::int64_t raw_value, double v) const {
    FieldSpec f = *this;
    f.special = Special::kNoLimit;
    f.special_raw = raw_value;
    f.special_value = v;
    f.special_note = "no limit";
    return f;
  }
  constexpr FieldSpec invalid_at(std::int64_t raw_value) const {
    FieldSpec f = *this;
    f.special = Special::kInvalid;
    f.special_raw = raw_value;
    f.special_note = "invalid";
    return f;
  }
  constexpr FieldSpec note(const char* text) const {
    FieldSpec f = *this;
    f.notes = text;
    return f;
  }
};

namespace field {

constexpr FieldSpec make(const char* name, unsigned start, unsigned len, Sign sign, Scale scale, const char* unit,
                         std::int64_t raw_min, std::int64_t raw_max, FieldKind kind) {
  FieldSpec f{name, name, static_cast<std::uint8_t>(start), static_cast<std::uint8_t>(len), sign, scale,
              raw_min, raw_max, unit, kind};
  f.name_len = length_of(name);
  f.unit_len = length_of(unit);
  std::int64_t pow10 = 1;
  for (std::int8_t k = 0; k <= 12; ++k, pow10 *= 10) {
    if ((pow10 * scale.num) % scale.den == 0) {
      f.decimal_digits = k;
      f.decimal_mult = pow10 * scale.num / scale.den;
      break;
    }
  }
  return f;
}
constexpr std::int64_t raw_lo(unsigned len, Sign sign) {
  return sign == Sign::kSigned ? -(std::int64_t{1} << (len - 1)) : 0;
}
constexpr std::int64_t raw_hi(unsigned len, Sign sign) {
  return sign == Sign::kSigned ? (std::int64_t{1} << (len - 1)) - 1 : (std::int64_t{1} << len) - 1;
}

/// An engineering value with its encode range [raw_min, raw_max].
constexpr FieldSpec value(const char* name, unsigned start, unsigned len, Sign sign, Scale scale, const char* unit,
                          std::int64_t raw_min, std::int64_t raw_max) {
  return make(name, start, len, sign, scale, unit, raw_min, raw_max, FieldKind::kValue);
}
/// An engineering value that may carry anything the wire can.
constexpr FieldSpec value(const char* name, unsigned start, unsigned len, Sign sign, Scale scale, const char* unit) {
  return value(name, start, len, sign, scale, unit, raw_lo(len, sign), raw_hi(len, sign));
}
constexpr FieldSpec integer(const char* name, unsigned start, unsigned len, Sign sign = Sign::kUnsigned,
                            const char* unit = "") {
  return make(name, start, len, sign, {1, 1}, unit, raw_lo(len, sign), raw_hi(len, sign), FieldKind::kInteger);
}
constexpr FieldSpec flag(const char* name, unsigned bit) {
  return make(name, bit, 1, Sign::kUnsigned, {1, 1}, "", 0, 1, FieldKind::kFlag);
}
template <std::size_t N>
constexpr FieldSpec enumeration(const char* name, unsigned start, unsigned len, const ValueName (&table)[N]) {
  return make(name, start, len, Sign::kUnsigned, {1, 1}, "", 0, raw_hi(len, Sign::kUnsigned), FieldKind::kEnum)
      .with_values(table);
}
constexpr FieldSpec character(const char* name, unsigned start) {
  return make(name, start, 8, Sign::kUnsigned, {1, 1}, "", 0, 255, FieldKind::kChar);
}

}  // namespace field

/// What a decoder does with a frame whose reserved bits are set (docs/protocol.md).
enum class ReservedPolicy : std::uint8_t {
  kReport,  ///< accept, and report the bits in DecodeStatus::reserved_bits
  kReject,  ///< reject (kReservedBitsSet), as for 0x076 whose newer variants use those bits
};

/// The bits one mode's fields use.
struct ModeBits {
  std::int16_t mode;
  std::uint64_t used;
};

inline constexpr std::size_t kMaxModes = 8;

struct MessageSpec {
  const MessageDescriptor* descriptor;  ///< id, name, DLC, period, timeout, direction
  const FieldSpec* fields;              ///< in listing order (the order decode_signals gives)
  std::uint8_t field_count;
  std::int8_t mode_field;               ///< index of the field selecting the mode-dependent ones, or -1
  bool mode_is_page;                    ///< an undefined mode is kUnknownMux (0x07E), not kUndefinedValue
  ReservedPolicy policy;
  const char* rejected_bits;            ///< kReject: the bits named in the error ("bits 38-63")
  const char* transmitter;              ///< DBC node that sends it
  const char* receiver;                 ///< DBC node that reads it
  const char* comment;                  ///< the DBC comment
  std::uint64_t always_used;            ///< bits of the fields present in every mode
  std::uint64_t any_used;               ///< bits some field of some mode uses
  ModeBits modes[kMaxModes];            ///< bits used in each mode (mode_field >= 0)
  std::uint8_t mode_count;
  std::uint8_t closed_fields[4];        ///< indices of the fields with a closed value set
  std::uint8_t closed_count;

  constexpr const FieldSpec* begin() const { return fields; }
  constexpr const FieldSpec* end() const { return fields + field_count; }
  /// The field named `spec_name` (its spec name), or nullptr: for constants derived from the
  /// description at compile time (the core's MAX_ANG and MAX_RATE steps).
  constexpr const FieldSpec* field(const char* spec_name) const {
    for (const FieldSpec& f : *this) {
      std::size_t k = 0;
      while (f.name[k] != '\0' && f.name[k] == spec_name[k]) ++k;
      if (f.name[k] == spec_name[k]) return &f;
    }
    return nullptr;
  }
  /// The bits the frame's fields use in `mode` (every bit outside them is reserved). For a
  /// mode the message does not define (a frame about to be rejected), the bits of any mode.
  constexpr std::uint64_t used_bits(std::int64_t mode) const {
    if (mode_field < 0) return always_used;
    for (std::uint8_t i = 0; i < mode_count; ++i) {
      if (modes[i].mode == mode) return modes[i].used;
    }
    return any_used;
  }
};

/// Builds a message's description from its fields: finds the mode field (the field named
/// `mode_field_name`, or none for nullptr) and computes the bits each mode uses.
/// Whether the mode field selects pages (0x07E MUX: an undefined one is kUnknownMux) or a
/// field's meaning (an undefined CMD_TYPE is kUndefinedValue).
enum class ModeKind : std::uint8_t { kMeaning, kPage };

template <std::size_t N>
constexpr MessageSpec describe_message(const MessageDescriptor& d, const FieldSpec (&fields)[N], const char* mode_field_name,
                                       ModeKind mode_kind, ReservedPolicy policy, const char* rejected_bits, const char* transmitter,
                                       const char* receiver, const char* comment) {
  MessageSpec m{&d, fields, static_cast<std::uint8_t>(N), -1, mode_kind == ModeKind::kPage, policy, rejected_bits, transmitter, receiver, comment,
                0, 0, {}, 0, {}, 0};
  for (std::size_t i = 0; i < N; ++i) {
    const char* a = fields[i].name;
    const char* b = mode_field_name;
    bool same = b != nullptr;
    for (std::size_t k = 0; same; ++k) {
      if (a[k] != b[k]) same = false;
      if (a[k] == '\0') break;
    }
    if (same) m.mode_field = static_cast<std::int8_t>(i);
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (fields[i].mode == kAnyMode) m.always_used |= fields[i].mask();
    m.any_used |= fields[i].mask();
    if (fields[i].closed && m.closed_count < 4) m.closed_fields[m.closed_count++] = static_cast<std::uint8_t>(i);
  }
  if (m.mode_field >= 0) {
    const FieldSpec& mf = fields[m.mode_field];
    // The modes: the mode field's defined values, or those its dependent fields name.
    for (std::size_t i = 0; i < N + mf.value_count; ++i) {
      const std::int64_t mode = i < mf.value_count ? mf.values[i].raw : fields[i - mf.value_count].mode;
      if (mode == kAnyMode) continue;
      bool seen = false;
      for (std::uint8_t k = 0; k < m.mode_count; ++k) seen = seen || m.modes[k].mode == mode;
      if (seen || m.mode_count == kMaxModes) continue;
      std::uint64_t used = m.always_used;
      for (std::size_t k = 0; k < N; ++k) {
        if (fields[k].mode == mode) used |= fields[k].mask();
      }
      m.modes[m.mode_count++] = ModeBits{static_cast<std::int16_t>(mode), used};
    }
  }
  return m;
}

/// A platform's messages, and what its DBC says about it as a whole.
struct Platform {
  const char* dbc_version;
  const char* nodes;    ///< the DBC's BU_ line
  const char* comment;  ///< the DBC's global comment
  const MessageSpec* const* messages;
  std::size_t message_count;
};

}  // namespace ulc::dbw
