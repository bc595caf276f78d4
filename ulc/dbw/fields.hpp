#pragma once
// The bit layout of every DBW message, written down once, for the codec (codec.cpp) and the
// signal listing (signals.cpp). Internal to ulc::dbw; users call codec.hpp.
//
// Bit n of the 64-bit payload word is bit (n % 8) of byte (n / 8): little-endian, as the
// datasheet numbers bits. Scales are exact rationals num/den so a decoded value is the double
// nearest to raw * num / den (one correctly rounded division of exact integers): 0x0003 at
// 0.1 deg/LSB decodes to 0.3, not 0.30000000000000004.

#include <array>
#include <cstdint>

#include "ulc/common/can_frame.hpp"

namespace ulc::dbw::fields {

struct Bits {
  unsigned start;  ///< least significant bit
  unsigned len;    ///< width in bits, 1..64
};

constexpr std::uint64_t mask(unsigned len) {
  return len >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << len) - 1;
}
constexpr std::uint64_t mask_of(Bits b) { return mask(b.len) << b.start; }
/// Bits first..last inclusive.
constexpr std::uint64_t span(unsigned first, unsigned last) {
  return mask(last - first + 1) << first;
}
constexpr std::uint64_t bit_mask(unsigned n) { return std::uint64_t{1} << n; }
/// The bits of an 8-byte payload past a message of `length` bytes.
constexpr std::uint64_t beyond(unsigned length) {
  return length >= 8 ? 0 : ~std::uint64_t{0} << (8 * length);
}

constexpr std::uint64_t get(std::uint64_t p, Bits b) { return (p >> b.start) & mask(b.len); }
constexpr std::int64_t get_signed(std::uint64_t p, Bits b) {
  const std::uint64_t raw = get(p, b);
  const std::uint64_t sign = std::uint64_t{1} << (b.len - 1);
  return static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
}
constexpr bool bit(std::uint64_t p, unsigned n) { return ((p >> n) & 1u) != 0; }

/// The payload of a frame as one word; only the first min(len, 8) bytes count.
inline std::uint64_t load(const CanFrame& f) {
  std::uint64_t p = 0;
  const unsigned n = f.len < 8 ? f.len : 8;
  for (unsigned i = 0; i < n; ++i) p |= std::uint64_t{f.data[i]} << (8 * i);
  return p;
}
inline void store(std::uint64_t p, unsigned length, CanFrame& f) {
  for (unsigned i = 0; i < length; ++i) f.data[i] = static_cast<std::uint8_t>(p >> (8 * i));
}

/// value = raw * num / den
struct Scale {
  std::int64_t num;
  std::int64_t den;
  constexpr double step() const { return static_cast<double>(num) / static_cast<double>(den); }
  constexpr double value(std::int64_t raw) const {
    return static_cast<double>(raw * num) / static_cast<double>(den);
  }
};

/// A field carrying an engineering value. [raw_min, raw_max] is what an encoder may write.
struct Scaled {
  const char* name;  ///< spec name, e.g. "SCMD"
  Bits bits;
  bool is_signed;
  Scale scale;
  std::int64_t raw_min;
  std::int64_t raw_max;

  constexpr std::int64_t raw(std::uint64_t p) const {
    return is_signed ? get_signed(p, bits) : static_cast<std::int64_t>(get(p, bits));
  }
  constexpr double decode(std::uint64_t p) const { return scale.value(raw(p)); }
  constexpr double min_value() const { return scale.value(raw_min); }
  constexpr double max_value() const { return scale.value(raw_max); }
};

namespace layout {

inline constexpr Scale kFraction{1, 65535};  ///< pedal fractions, 1/65535 per LSB

inline constexpr Bits kCount{56, 8};   ///< watchdog counter of 0x060, 0x062, 0x064
inline constexpr Bits kWdcsrc{52, 4};  ///< watchdog source of 0x061, 0x063

// 0x060 brake command (reference csv)
inline constexpr Scaled kBrakePcmdPedal{"PCMD", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kBrakePcmdPercent{"PCMD", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kBrakePcmdTorque{"PCMD", {0, 16}, false, {1, 1}, 0, 65535};
inline constexpr Scaled kBrakePcmdTorqueRq{"PCMD", {0, 16}, false, {1, 1}, 0, 65535};
inline constexpr Scaled kBrakePcmdDecel{"PCMD", {0, 16}, false, {1, 1000}, 0, 10000};
inline constexpr Bits kBrakeCmdType{20, 4};
inline constexpr unsigned kBrakeCmdEn = 24;
inline constexpr unsigned kBrakeCmdClear = 25;
inline constexpr unsigned kBrakeCmdIgnore = 26;
inline constexpr std::uint64_t kBrakeCmdReserved = span(16, 19) | span(27, 55);

// 0x061 brake report (reference csv)
inline constexpr Scaled kBrakePiPedal{"PI", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kBrakePcPedal{"PC", {16, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kBrakePoPedal{"PO", {32, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kBrakePiTorque{"PI", {0, 16}, false, {1, 1}, 0, 65535};
inline constexpr Scaled kBrakePcDecel{"PC", {16, 16}, false, {1, 1000}, 0, 65535};
inline constexpr Scaled kBrakePoDecel{"PO", {32, 16}, false, {1, 1000}, 0, 65535};
inline constexpr Bits kBrakeReportBtype{48, 2};
inline constexpr unsigned kBrakeReportWdcbrk = 51;
inline constexpr std::uint64_t kBrakeReportReserved = bit_mask(50);

// 0x062 throttle command, 0x063 throttle report (reference csv)
inline constexpr Scaled kThrottlePcmdPedal{"PCMD", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kThrottlePcmdPercent{"PCMD", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Bits kThrottleCmdType{20, 4};
inline constexpr unsigned kThrottleCmdEn = 24;
inline constexpr unsigned kThrottleCmdClear = 25;
inline constexpr unsigned kThrottleCmdIgnore = 26;
inline constexpr std::uint64_t kThrottleCmdReserved = span(16, 19) | span(27, 55);
inline constexpr Scaled kThrottlePi{"PI", {0, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kThrottlePc{"PC", {16, 16}, false, kFraction, 0, 65535};
inline constexpr Scaled kThrottlePo{"PO", {32, 16}, false, kFraction, 0, 65535};
inline constexpr std::uint64_t kThrottleReportReserved = span(48, 51);

// 0x064 steering command (spec 4.1.1)
inline constexpr Scaled kScmdAngle{"SCMD", {0, 16}, true, {1, 10}, -5500, 5500};    // +-550 deg
inline constexpr Scaled kScmdTorque{"SCMD", {0, 16}, true, {1, 128}, -640, 640};    // +-5 N-m
inline constexpr Scaled kSvel{"SVEL", {24, 8}, false, {2, 1}, 1, 250};              // 2..500 deg/s
inline constexpr double kSvelNoLimitDegps = 500.0;                                  // raw 0
inline constexpr unsigned kSteeringCmdType = 23;
inline constexpr std::uint64_t kSteeringCmdReserved =
    bit_mask(19) | bit_mask(21) | bit_mask(22) | span(32, 55);

// 0x065 steering report (spec 4.1.2, CMD 15-bit per NOTES)
inline constexpr Scaled kAngle{"ANGLE", {0, 16}, true, {1, 10}, -32768, 32767};
inline constexpr Scaled kCmdAngle{"CMD", {16, 15}, true, {1, 10}, -16384, 16383};
inline constexpr Scaled kCmdTorque{"CMD", {16, 15}, true, {1, 128}, -16384, 16383};
inline constexpr unsigned kTmode = 31;
inline constexpr Scaled kSpeed{"SPEED", {32, 16}, false, {1, 100}, 0, 65535};
inline constexpr Scaled kTorque{"TORQUE", {48, 8}, true, {1, 16}, -128, 127};

// 0x066 gear command, 0x067 gear report (reference csv)
inline constexpr Bits kGcmd{0, 3};
inline constexpr std::uint64_t kGearCmdReserved = span(3, 6);
inline constexpr Bits kGearState{0, 3};
inline constexpr Bits kGearReportCmd{4, 3};
inline constexpr Bits kGearReject{8, 3};
inline constexpr std::uint64_t kGearReportReserved = span(11, 14);

// 0x068 turn signal command, 0x069 misc report (spec 4.3, 4.4)
inline constexpr Bits kTurnSignal{0, 2};
inline constexpr std::uint64_t kTurnSignalCmdReserved = span(2, 7);
inline constexpr std::uint64_t kMiscReportReserved = span(2, 12) | bit_mask(15) | bit_mask(17) |
                                                     bit_mask(22) | span(24, 33) | bit_mask(39) |
                                                     span(41, 47);

// 0x06A wheel speed (spec 4.5)
inline constexpr std::array<Scaled, 4> kWheelSpeed{{
    {"FL", {0, 16}, true, {1, 100}, -32768, 32767},
    {"FR", {16, 16}, true, {1, 100}, -32768, 32767},
    {"RL", {32, 16}, true, {1, 100}, -32768, 32767},
    {"RR", {48, 16}, true, {1, 100}, -32768, 32767},
}};

// 0x074 brake info, 0x075 throttle info (spec 4.7, 4.8)
inline constexpr Scaled kBrktrqr{"BRKTRQR", {0, 12}, false, {3, 1}, 0, 0xFFE};
inline constexpr Scaled kBrktrqa{"BRKTRQA", {12, 12}, false, {3, 1}, 0, 0xFFE};
inline constexpr std::uint64_t kBrakeTorqueInvalid = 0xFFF;
inline constexpr Scaled kBpedpc{"BPEDPC", {24, 8}, false, {2, 5}, 0, 0xFA};  // 0..100 %
inline constexpr Scaled kBrkprsr{"BRKPRSR", {32, 11}, false, {1, 10}, 0, 2047};
inline constexpr std::uint64_t kBrakeInfoReserved = span(44, 63);
inline constexpr Scaled kAxltrq{"AXLTRQ", {0, 15}, true, {25, 16}, -16384, 16383};
inline constexpr Scaled kApedpc{"APEDPC", {16, 8}, false, {2, 5}, 0, 0xFA};  // 0..100 %
inline constexpr std::uint64_t kThrottleInfoReserved = bit_mask(15) | span(24, 63);

// 0x076 ULC command, 0x077 ULC config, 0x078 ULC report (spec 4.2)
inline constexpr Scaled kLinVel{"LIN_VEL", {0, 16}, true, {1, 400}, -32768, 32767};
inline constexpr Scaled kYawCmdRate{"YAW_CMD", {16, 16}, true, {1, 4000}, -32768, 32767};
inline constexpr Scaled kYawCmdCurvature{"YAW_CMD", {16, 16}, true, {61, 10000000}, -32768, 32767};
inline constexpr std::uint64_t kUlcCmdReserved = span(38, 63);
inline constexpr Scaled kLinAccel{"LIN_ACCEL", {0, 8}, false, {1, 40}, 0, 255};
inline constexpr Scaled kLinDecel{"LIN_DECEL", {8, 8}, false, {1, 40}, 0, 255};
inline constexpr Scaled kLatAccel{"LAT_ACCEL", {16, 8}, false, {1, 20}, 0, 255};
inline constexpr Scaled kAngAccel{"ANG_ACCEL", {24, 8}, false, {1, 50}, 0, 255};
inline constexpr std::uint64_t kUlcCfgReserved = span(32, 63);
inline constexpr Scaled kSpeedRef{"SPEED_REF", {0, 13}, true, {1, 50}, -4096, 4095};
inline constexpr Scaled kSpeedMeas{"SPEED_MEAS", {16, 13}, true, {1, 50}, -4096, 4095};
inline constexpr Scaled kAccelRef{"ACCEL_REF", {32, 8}, true, {1, 20}, -128, 127};
inline constexpr Scaled kAccelMeas{"ACCEL_MEAS", {40, 8}, true, {1, 20}, -128, 127};
inline constexpr Scaled kMaxAng{"MAX_ANG", {48, 7}, false, {5, 1}, 0, 127};
inline constexpr Scaled kMaxRate{"MAX_RATE", {56, 6}, false, {8, 1}, 0, 63};
inline constexpr std::uint64_t kUlcReportReserved = bit_mask(55);

// 0x07E license (spec 4.9)
inline constexpr std::uint64_t kLicenseCommonReserved = span(11, 15);

}  // namespace layout

/// What one 0x07E page carries past the common bits 0-15.
struct LicensePage {
  std::uint8_t mux;
  std::uint8_t count;       ///< string/MAC bytes from byte 2 on (0 for the feature page)
  std::uint64_t reserved;   ///< the page's own reserved bits
};

inline constexpr std::array<LicensePage, 7> kLicensePages{{
    {0x00, 0, span(18, 31)},
    {0x80, 6, 0},
    {0x81, 6, 0},
    {0x82, 4, span(48, 63)},
    {0x83, 6, 0},
    {0x84, 6, 0},
    {0x85, 5, span(56, 63)},
}};

/// The layout of a page, or nullptr for a MUX the spec does not define.
constexpr const LicensePage* license_page_layout(std::uint8_t mux) {
  for (const LicensePage& p : kLicensePages) {
    if (p.mux == mux) return &p;
  }
  return nullptr;
}

}  // namespace ulc::dbw::fields
