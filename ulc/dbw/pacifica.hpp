#pragma once
// The Chrysler Pacifica drive-by-wire and ULC messages, described once as data (spec.hpp).
//
// Sources: /work/shared/spec/pacifica-steer-by-wire.txt read with NOTES.md (0x064..0x07F;
// NOTES wins), and reference/dataspeed_fca_dbw1_frames_derived.csv for the pedal and gear
// frames the datasheet lacks (0x060..0x063, 0x066, 0x067). Ids, DLCs and rates are the
// descriptors' (descriptors.hpp). Fields are in the order decode_signals lists them; a
// mode-dependent field appears once per mode, under its DBC name FIELD_MODE. Every bit no
// field of a frame's mode covers is reserved ("Unimplemented: set to 0").
//
// Codec, signal listing, DBC and docs/protocol.md's tables all come from this file: change a
// field here and nowhere else (docs/protocol.md, "Adding a message").

#include <cstddef>
#include <iterator>

#include "ulc/dbw/spec.hpp"

namespace ulc::dbw::pacifica {

using field::character;
using field::enumeration;
using field::flag;
using field::integer;
using field::value;
constexpr Sign kSigned = Sign::kSigned;
constexpr Sign kUnsigned = Sign::kUnsigned;
constexpr Scale kFraction{1, 65535};  ///< pedal fractions, 1/65535 per LSB

// Value tables: enumerations and special raw values.
inline constexpr ValueName kBrakeCmd_CMD_TYPE[] = {{0, "NONE"}, {1, "PEDAL"}, {2, "PERCENT"}, {3, "TORQUE"}, {4, "TORQUE_RQ"}, {6, "DECEL"}};
inline constexpr ValueName kBrakeReport_BTYPE[] = {{0, "PEDAL_EMULATOR"}, {1, "DECEL_BRAKING"}};
inline constexpr ValueName kThrottleCmd_CMD_TYPE[] = {{0, "NONE"}, {1, "PEDAL"}, {2, "PERCENT"}};
inline constexpr ValueName kSteeringCmd_CMD_TYPE[] = {{0, "ANGLE"}, {1, "TORQUE"}};
inline constexpr ValueName kSteeringCmd_SVEL[] = {{0, "NO_LIMIT_500"}};
inline constexpr ValueName kSteeringReport_TMODE[] = {{0, "ANGLE"}, {1, "TORQUE"}};
inline constexpr ValueName kGearCmd_GCMD[] = {{0, "NONE"}, {1, "PARK"}, {2, "REVERSE"}, {3, "NEUTRAL"}, {4, "DRIVE"}, {5, "LOW"}};
inline constexpr ValueName kGearReport_STATE[] = {{0, "NONE"}, {1, "PARK"}, {2, "REVERSE"}, {3, "NEUTRAL"}, {4, "DRIVE"}, {5, "LOW"}};
inline constexpr ValueName kGearReport_CMD[] = {{0, "NONE"}, {1, "PARK"}, {2, "REVERSE"}, {3, "NEUTRAL"}, {4, "DRIVE"}, {5, "LOW"}};
inline constexpr ValueName kGearReport_REJECT[] = {{0, "NONE"}, {1, "SHIFT_IN_PROGRESS"}, {2, "OVERRIDE"}, {5, "VEHICLE"}, {6, "UNSUPPORTED"}, {7, "FAULT"}};
inline constexpr ValueName kTurnSignalCmd_TRNCMD[] = {{0, "NONE"}, {1, "LEFT"}, {2, "RIGHT"}, {3, "NOT_USED"}};
inline constexpr ValueName kMiscReport_TRNSTAT[] = {{0, "NONE"}, {1, "LEFT"}, {2, "RIGHT"}, {3, "NOT_USED"}};
inline constexpr ValueName kBrakeInfoReport_BRKTRQR[] = {{4095, "INVALID"}};
inline constexpr ValueName kBrakeInfoReport_BRKTRQA[] = {{4095, "INVALID"}};
inline constexpr ValueName kUlcCmd_CURV[] = {{0, "YAW_RATE"}, {1, "CURVATURE"}};
inline constexpr ValueName kUlcReport_MODE[] = {{0, "LOOSE"}, {1, "TIGHT"}};
inline constexpr ValueName kLicense_MUX[] = {{0, "FEATURE_BASE"}, {128, "MAC"}, {129, "DATE_0"}, {130, "DATE_1"}, {131, "VIN_0"}, {132, "VIN_1"}, {133, "VIN_2"}};

// 0x060 BrakeCmd
inline constexpr FieldSpec kBrakeCmdFields[] = {
    value("PCMD", 0, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PCMD_PEDAL", 1).note("CMD_TYPE 1; 0xFFFF = 1.0"),
    value("PCMD", 0, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PCMD_PERCENT", 2).note("CMD_TYPE 2"),
    value("PCMD", 0, 16, kUnsigned, {1, 1}, "N-m", 0, 65535).in_mode("PCMD_TORQUE", 3).note("CMD_TYPE 3"),
    value("PCMD", 0, 16, kUnsigned, {1, 1}, "N-m", 0, 65535).in_mode("PCMD_TORQUE_RQ", 4).note("CMD_TYPE 4"),
    value("PCMD", 0, 16, kUnsigned, {1, 1000}, "m/s^2", 0, 10000).in_mode("PCMD_DECEL", 6).note("CMD_TYPE 6; encoder holds 0..10 m/s^2 (raw 10000)"),
    enumeration("CMD_TYPE", 20, 4, kBrakeCmd_CMD_TYPE).closed_set().note("multiplexes PCMD; 0 NONE (PCMD bits reserved), 1 PEDAL, 2 PERCENT, 3 TORQUE, 4 TORQUE_RQ, 6 DECEL; 5, 7-15 rejected"),
    flag("EN", 24),
    flag("CLEAR", 25),
    flag("IGNORE", 26),
    integer("COUNT", 56, 8).note("watchdog counter"),
};

// 0x061 BrakeReport
inline constexpr FieldSpec kBrakeReportFields[] = {
    value("PI", 0, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PI_PEDAL", 0),
    value("PC", 16, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PC_PEDAL", 0),
    value("PO", 32, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PO_PEDAL", 0),
    value("PI", 0, 16, kUnsigned, {1, 1}, "N-m", 0, 65535).in_mode("PI_TORQUE", 1),
    value("PC", 16, 16, kUnsigned, {1, 1000}, "m/s^2", 0, 65535).in_mode("PC_DECEL", 1),
    value("PO", 32, 16, kUnsigned, {1, 1000}, "m/s^2", 0, 65535).in_mode("PO_DECEL", 1),
    integer("BTYPE", 48, 2).with_values(kBrakeReport_BTYPE).closed_set().note("multiplexes PI/PC/PO: 0 pedal emulator, 1 ACC/AEB decel braking; 2-3 rejected"),
    flag("WDCBRK", 51),
    integer("WDCSRC", 52, 4).note("watchdog source enum"),
    flag("ENABLED", 56),
    flag("OVERRIDE", 57),
    flag("DRIVER", 58),
    flag("FLTWDC", 59),
    flag("FLT1", 60),
    flag("FLT2", 61),
    flag("FLTPWR", 62),
    flag("TMOUT", 63),
};

// 0x062 ThrottleCmd
inline constexpr FieldSpec kThrottleCmdFields[] = {
    value("PCMD", 0, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PCMD_PEDAL", 1),
    value("PCMD", 0, 16, kUnsigned, kFraction, "", 0, 65535).in_mode("PCMD_PERCENT", 2),
    enumeration("CMD_TYPE", 20, 4, kThrottleCmd_CMD_TYPE).closed_set().note("0 NONE (PCMD bits reserved), 1 PEDAL (0.15..0.80), 2 PERCENT; 3-15 rejected"),
    flag("EN", 24),
    flag("CLEAR", 25),
    flag("IGNORE", 26),
    integer("COUNT", 56, 8).note("watchdog counter"),
};

// 0x063 ThrottleReport
inline constexpr FieldSpec kThrottleReportFields[] = {
    value("PI", 0, 16, kUnsigned, kFraction, "", 0, 65535),
    value("PC", 16, 16, kUnsigned, kFraction, "", 0, 65535),
    value("PO", 32, 16, kUnsigned, kFraction, "", 0, 65535),
    integer("WDCSRC", 52, 4).note("watchdog source enum"),
    flag("ENABLED", 56),
    flag("OVERRIDE", 57),
    flag("DRIVER", 58),
    flag("FLTWDC", 59),
    flag("FLT1", 60),
    flag("FLT2", 61),
    flag("FLTPWR", 62),
    flag("TMOUT", 63),
};

// 0x064 SteeringCmd
inline constexpr FieldSpec kSteeringCmdFields[] = {
    value("SCMD", 0, 16, kSigned, {1, 10}, "deg", -5500, 5500).in_mode("SCMD_ANGLE", 0).note("CMD_TYPE 0; left positive; 0x157C = 550, 0x0001 = 0.1, 0xFFFF = -0.1, 0xEA84 = -550"),
    value("SCMD", 0, 16, kSigned, {1, 128}, "N-m", -640, 640).in_mode("SCMD_TORQUE", 1).note("CMD_TYPE 1; 0x0280 = 5.0, 0x0001 = 0.0078125, 0xFFFF = -0.0078125, 0xFD80 = -5.0"),
    flag("EN", 16),
    flag("CLEAR", 17),
    flag("IGNORE", 18),
    flag("QUIET", 20),
    enumeration("CMD_TYPE", 23, 1, kSteeringCmd_CMD_TYPE).closed_set().note("multiplexes SCMD: 0 angle, 1 torque"),
    value("SVEL", 24, 8, kUnsigned, {2, 1}, "deg/s", 1, 250).with_values(kSteeringCmd_SVEL).no_limit_at(0, 500.0).note("raw 0x00 = 500 deg/s (no limit); 0x01 = 2, 0x02 = 4, 0xFA = 500; encoder 2..500 (raw 1..250)"),
    integer("COUNT", 56, 8).note("watchdog counter, +1 per frame"),
};

// 0x065 SteeringReport
inline constexpr FieldSpec kSteeringReportFields[] = {
    value("ANGLE", 0, 16, kSigned, {1, 10}, "deg", -32768, 32767).note("left positive; 0x157C = 550, 0xFFFF = -0.1, 0xEA84 = -550"),
    value("CMD", 16, 15, kSigned, {1, 10}, "deg", -16384, 16383).in_mode("CMD_ANGLE", 0).note("15-bit two's complement (NOTES): 0x157C = 550, 0x7FFF = -0.1, 0x6A84 = -550"),
    value("CMD", 16, 15, kSigned, {1, 128}, "N-m", -16384, 16383).in_mode("CMD_TORQUE", 1).note("0x0280 = 5.0, 0x0001 = 0.0078125, 0x7FFF = -0.0078125, 0x7D80 = -5.0"),
    flag("TMODE", 31).with_values(kSteeringReport_TMODE).note("multiplexes CMD: 0 angle, 1 torque"),
    value("SPEED", 32, 16, kUnsigned, {1, 100}, "km/h", 0, 65535).note("unsigned; 65535 = 655.35 km/h"),
    value("TORQUE", 48, 8, kSigned, {1, 16}, "N-m", -128, 127).note("0x7F = 7.9375, 0x01 = 0.0625, 0xFF = -0.0625, 0x80 = -8.0"),
    flag("EN", 56),
    flag("OVERRIDE", 57).note("driver override latched (abs(TORQUE) > 3.5 N-m)"),
    flag("FLTPWR", 58),
    flag("FLTWDC", 59),
    flag("FLT1", 60),
    flag("FLT2", 61),
    flag("FLTCAL", 62),
    flag("TMOUT", 63),
};

// 0x066 GearCmd
inline constexpr FieldSpec kGearCmdFields[] = {
    enumeration("GCMD", 0, 3, kGearCmd_GCMD).closed_set().note("0 NONE, 1 PARK, 2 REVERSE, 3 NEUTRAL, 4 DRIVE, 5 LOW; 6-7 rejected"),
    flag("CLEAR", 7),
};

// 0x067 GearReport
inline constexpr FieldSpec kGearReportFields[] = {
    enumeration("STATE", 0, 3, kGearReport_STATE).closed_set().note("as GCMD; 6-7 rejected"),
    flag("OVERRIDE", 3),
    enumeration("CMD", 4, 3, kGearReport_CMD).closed_set().note("as GCMD; 6-7 rejected"),
    flag("FLTBUS", 7),
    enumeration("REJECT", 8, 3, kGearReport_REJECT).closed_set().note("0 NONE, 1 SHIFT_IN_PROGRESS, 2 OVERRIDE, 5 VEHICLE, 6 UNSUPPORTED, 7 FAULT; 3-4 rejected"),
    flag("READY", 15),
};

// 0x068 TurnSignalCmd
inline constexpr FieldSpec kTurnSignalCmdFields[] = {
    enumeration("TRNCMD", 0, 2, kTurnSignalCmd_TRNCMD).closed_set().note("0 none, 1 left, 2 right, 3 not used"),
};

// 0x069 MiscReport
inline constexpr FieldSpec kMiscReportFields[] = {
    enumeration("TRNSTAT", 0, 2, kMiscReport_TRNSTAT).closed_set().note("as TRNCMD"),
    flag("RES", 13),
    flag("CNCL", 14),
    flag("ONOFF", 16),
    flag("SINC", 18),
    flag("SDEC", 19),
    flag("GINC", 20),
    flag("GDEC", 21),
    flag("FLTBUS", 23),
    flag("LDOK", 34),
    flag("LDUP", 35),
    flag("LDDWN", 36),
    flag("LDLFT", 37),
    flag("LDRHT", 38),
    flag("CCMODE", 40),
};

// 0x06A WheelSpeedReport
inline constexpr FieldSpec kWheelSpeedReportFields[] = {
    value("FL", 0, 16, kSigned, {1, 100}, "rad/s", -32768, 32767).note("0x7FFF = 327.67, 0x0001 = 0.01, 0xFFFF = -0.01, 0x8000 = -327.68 (all four wheels)"),
    value("FR", 16, 16, kSigned, {1, 100}, "rad/s", -32768, 32767),
    value("RL", 32, 16, kSigned, {1, 100}, "rad/s", -32768, 32767),
    value("RR", 48, 16, kSigned, {1, 100}, "rad/s", -32768, 32767),
};

// 0x070 WheelPositionReport
inline constexpr FieldSpec kWheelPositionReportFields[] = {
    integer("FL", 0, 16, kSigned, "counts").note("about 125.5 counts per revolution, wrapping (all four wheels)"),
    integer("FR", 16, 16, kSigned, "counts"),
    integer("RL", 32, 16, kSigned, "counts"),
    integer("RR", 48, 16, kSigned, "counts"),
};

// 0x074 BrakeInfoReport
inline constexpr FieldSpec kBrakeInfoReportFields[] = {
    value("BRKTRQR", 0, 12, kUnsigned, {3, 1}, "N-m", 0, 4094).with_values(kBrakeInfoReport_BRKTRQR).invalid_at(0xFFF).note("0x001 = 3, 0xFFE = 12282; 0xFFF = invalid (valid flag false, value 0)"),
    value("BRKTRQA", 12, 12, kUnsigned, {3, 1}, "N-m", 0, 4094).with_values(kBrakeInfoReport_BRKTRQA).invalid_at(0xFFF).note("as BRKTRQR"),
    value("BPEDPC", 24, 8, kUnsigned, {2, 5}, "%", 0, 250).note("0x01 = 0.4 %, 0xFA = 100 %; encoder 0..100 %"),
    value("BRKPRSR", 32, 11, kUnsigned, {1, 10}, "bar", 0, 2047).note("0x001 = 0.1, 0x7D0 = 200 bar"),
    flag("STATNRY", 43).note("1 = stationary"),
};

// 0x075 ThrottleInfoReport
inline constexpr FieldSpec kThrottleInfoReportFields[] = {
    value("AXLTRQ", 0, 15, kSigned, {25, 16}, "N-m", -16384, 16383).note("15-bit signed: 0x3FFF = 25598.4375, 0x0001 = 1.5625, 0x7FFF = -1.5625, 0x4000 = -25600"),
    value("APEDPC", 16, 8, kUnsigned, {2, 5}, "%", 0, 250).note("0xFA = 100 %; encoder 0..100 %"),
};

// 0x076 UlcCmd
inline constexpr FieldSpec kUlcCmdFields[] = {
    value("LIN_VEL", 0, 16, kSigned, {1, 400}, "m/s", -32768, 32767).note("0xF510 = -7, 0x4650 = 45; the receiver saturates to [-7, 45] m/s, the encoder does not"),
    value("YAW_CMD", 16, 16, kSigned, {1, 4000}, "rad/s", -32768, 32767).in_mode("YAW_CMD_RATE", 0).note("CURV 0; 0x8000 = -8.192, 0x7FFF = 8.19175 rad/s; left positive"),
    value("YAW_CMD", 16, 16, kSigned, {61, 10000000}, "1/m", -32768, 32767).in_mode("YAW_CMD_CURV", 1).note("CURV 1; 6.1e-6 1/m per LSB; 0x7FFF = 0.1998787 1/m"),
    flag("CURV", 32).with_values(kUlcCmd_CURV).note("multiplexes YAW_CMD: 0 yaw rate, 1 curvature"),
    flag("PARK", 33),
    flag("SHIFT", 34),
    flag("STEER", 35),
    flag("PEDALS", 36),
    flag("CLEAR", 37),
};

// 0x077 UlcCfg
inline constexpr FieldSpec kUlcCfgFields[] = {
    value("LIN_ACCEL", 0, 8, kUnsigned, {1, 40}, "m/s^2", 0, 255).note("0 = built-in table; receiver saturates to [0x0C, 0x78] = [0.3, 3.0]"),
    value("LIN_DECEL", 8, 8, kUnsigned, {1, 40}, "m/s^2", 0, 255).note("0 = 1.5 m/s^2; receiver saturates to [0x0C, 0xF0] = [0.3, 6.0]"),
    value("LAT_ACCEL", 16, 8, kUnsigned, {1, 20}, "m/s^2", 0, 255).note("0 = 4.0 m/s^2; receiver minimum 0x14 = 1.0, 0xFF = 12.75"),
    value("ANG_ACCEL", 24, 8, kUnsigned, {1, 50}, "rad/s^2", 0, 255).note("0 = 1.0 rad/s^2; receiver minimum 0x19 = 0.5, 0xFF = 5.1"),
};

// 0x078 UlcReport
inline constexpr FieldSpec kUlcReportFields[] = {
    value("SPEED_REF", 0, 13, kSigned, {1, 50}, "m/s", -4096, 4095).note("13-bit signed: 0x0FFF = 81.9, 0x1000 = -81.92, 0x1FFF = -0.02"),
    flag("TMOUT", 13),
    flag("PEDALS", 14),
    flag("MODE", 15).with_values(kUlcReport_MODE).note("0 loose, 1 tight tracking"),
    value("SPEED_MEAS", 16, 13, kSigned, {1, 50}, "m/s", -4096, 4095).note("13-bit signed, as SPEED_REF"),
    flag("OVERRIDE", 29),
    flag("STEER", 30),
    flag("CURV", 31),
    value("ACCEL_REF", 32, 8, kSigned, {1, 20}, "m/s^2", -128, 127),
    value("ACCEL_MEAS", 40, 8, kSigned, {1, 20}, "m/s^2", -128, 127),
    value("MAX_ANG", 48, 7, kUnsigned, {5, 1}, "deg", 0, 127).note("steering-wheel angle limit from LAT_ACCEL; bit 55 reserved"),
    value("MAX_RATE", 56, 6, kUnsigned, {8, 1}, "deg/s", 0, 63).note("steering-wheel rate limit from ANG_ACCEL"),
    flag("PRE_ST", 62),
    flag("PRE_PD", 63).note("the spec table's \"PRE_SP\""),
};

// 0x07E License
inline constexpr FieldSpec kLicenseFields[] = {
    integer("MUX", 0, 8).with_values(kLicense_MUX).closed_set().note("page: 0x00 feature Base, 0x80 MAC, 0x81/0x82 build date, 0x83-0x85 VIN; others rejected"),
    flag("READY", 8),
    flag("TRIAL", 9),
    flag("EXPIRED", 10).note("bit 10 (the spec's second \"bit 9\")"),
    flag("ENABLED", 16).in_mode("ENABLED", 0),
    flag("FEATURE_TRIAL", 17).in_mode("FEATURE_TRIAL", 0).note("MUX 0x00; the spec's bit-17 \"TRIAL\", renamed to stay unique"),
    integer("TRIALS_USED", 32, 16).in_mode("TRIALS_USED", 0),
    integer("TRIALS_REMAINING", 48, 16).in_mode("TRIALS_REMAINING", 0),
    integer("MAC0", 16, 8).in_mode("MAC0", 128),
    integer("MAC1", 24, 8).in_mode("MAC1", 128),
    integer("MAC2", 32, 8).in_mode("MAC2", 128),
    integer("MAC3", 40, 8).in_mode("MAC3", 128),
    integer("MAC4", 48, 8).in_mode("MAC4", 128),
    integer("MAC5", 56, 8).in_mode("MAC5", 128),
    character("DATE0", 16).in_mode("DATE0", 129),
    character("DATE1", 24).in_mode("DATE1", 129),
    character("DATE2", 32).in_mode("DATE2", 129),
    character("DATE3", 40).in_mode("DATE3", 129),
    character("DATE4", 48).in_mode("DATE4", 129),
    character("DATE5", 56).in_mode("DATE5", 129),
    character("DATE6", 16).in_mode("DATE6", 130),
    character("DATE7", 24).in_mode("DATE7", 130),
    character("DATE8", 32).in_mode("DATE8", 130),
    character("DATE9", 40).in_mode("DATE9", 130),
    character("VIN00", 16).in_mode("VIN00", 131),
    character("VIN01", 24).in_mode("VIN01", 131),
    character("VIN02", 32).in_mode("VIN02", 131),
    character("VIN03", 40).in_mode("VIN03", 131),
    character("VIN04", 48).in_mode("VIN04", 131),
    character("VIN05", 56).in_mode("VIN05", 131),
    character("VIN06", 16).in_mode("VIN06", 132),
    character("VIN07", 24).in_mode("VIN07", 132),
    character("VIN08", 32).in_mode("VIN08", 132),
    character("VIN09", 40).in_mode("VIN09", 132),
    character("VIN10", 48).in_mode("VIN10", 132),
    character("VIN11", 56).in_mode("VIN11", 132),
    character("VIN12", 16).in_mode("VIN12", 133),
    character("VIN13", 24).in_mode("VIN13", 133),
    character("VIN14", 32).in_mode("VIN14", 133),
    character("VIN15", 40).in_mode("VIN15", 133),
    character("VIN16", 48).in_mode("VIN16", 133),
};

// 0x07F Version
inline constexpr FieldSpec kVersionFields[] = {
    integer("MODULE", 0, 8).note("0x03 = steering module"),
    integer("PLATFORM", 8, 8).note("0x10 = FCA_RU"),
    integer("MAJOR", 16, 16),
    integer("MINOR", 32, 16),
    integer("BUILD", 48, 16),
};

// The messages: fields, mode field, reserved-bit policy, DBC nodes and comment.
inline constexpr MessageSpec kBrakeCmd = describe_message(
    kDescriptors[0], kBrakeCmdFields, "CMD_TYPE", ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "Brake command (reference csv). PCMD's unit follows CMD_TYPE; CMD_TYPE 0 carries no PCMD.");
inline constexpr MessageSpec kBrakeReport = describe_message(
    kDescriptors[1], kBrakeReportFields, "BTYPE", ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Brake report (reference csv). PI/PC/PO units follow BTYPE.");
inline constexpr MessageSpec kThrottleCmd = describe_message(
    kDescriptors[2], kThrottleCmdFields, "CMD_TYPE", ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "Throttle command (reference csv). CMD_TYPE 0 carries no PCMD.");
inline constexpr MessageSpec kThrottleReport = describe_message(
    kDescriptors[3], kThrottleReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Throttle report (reference csv).");
inline constexpr MessageSpec kSteeringCmd = describe_message(
    kDescriptors[4], kSteeringCmdFields, "CMD_TYPE", ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "Steering command (spec 4.1.1). SCMD is an angle or a torque by CMD_TYPE. SVEL raw 0 means 500 deg/s (no limit).");
inline constexpr MessageSpec kSteeringReport = describe_message(
    kDescriptors[5], kSteeringReportFields, "TMODE", ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Steering report (spec 4.1.2). CMD is 15-bit signed (NOTES.md), an angle or a torque by TMODE.");
inline constexpr MessageSpec kGearCmd = describe_message(
    kDescriptors[6], kGearCmdFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "Gear command (reference csv), sent on demand.");
inline constexpr MessageSpec kGearReport = describe_message(
    kDescriptors[7], kGearReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Gear report (reference csv).");
inline constexpr MessageSpec kTurnSignalCmd = describe_message(
    kDescriptors[8], kTurnSignalCmdFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "Turn signal command (spec 4.3).");
inline constexpr MessageSpec kMiscReport = describe_message(
    kDescriptors[9], kMiscReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Miscellaneous report (spec 4.4).");
inline constexpr MessageSpec kWheelSpeedReport = describe_message(
    kDescriptors[10], kWheelSpeedReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Wheel speeds (spec 4.5).");
inline constexpr MessageSpec kWheelPositionReport = describe_message(
    kDescriptors[11], kWheelPositionReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Wheel positions (spec 4.6), about 125.5 counts per revolution.");
inline constexpr MessageSpec kBrakeInfoReport = describe_message(
    kDescriptors[12], kBrakeInfoReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Brake info (spec 4.7). BRKTRQR/BRKTRQA raw 0xFFF (12285 N-m) means invalid.");
inline constexpr MessageSpec kThrottleInfoReport = describe_message(
    kDescriptors[13], kThrottleInfoReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Throttle info (spec 4.8).");
inline constexpr MessageSpec kUlcCmd = describe_message(
    kDescriptors[14], kUlcCmdFields, "CURV", ModeKind::kMeaning, ReservedPolicy::kReject, "bits 38-63", "AUTONOMY", "ULC",
    "ULC command (spec 4.2.1). YAW_CMD is a yaw rate or a curvature by CURV. Bits 38-63 must be 0.");
inline constexpr MessageSpec kUlcCfg = describe_message(
    kDescriptors[15], kUlcCfgFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "AUTONOMY", "ULC",
    "ULC configuration (spec 4.2.2). 0 selects the default.");
inline constexpr MessageSpec kUlcReport = describe_message(
    kDescriptors[16], kUlcReportFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "ULC", "DBW",
    "ULC report (spec 4.2.3).");
inline constexpr MessageSpec kLicense = describe_message(
    kDescriptors[17], kLicenseFields, "MUX", ModeKind::kPage, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "License (spec 4.9), multiplexed by MUX. The feature page's TRIAL (bit 17) is FEATURE_TRIAL.");
inline constexpr MessageSpec kVersion = describe_message(
    kDescriptors[18], kVersionFields, nullptr, ModeKind::kMeaning, ReservedPolicy::kReport, nullptr, "DBW", "ULC",
    "Firmware version (spec 4.10). MODULE 0x03 = steering, PLATFORM 0x10 = FCA_RU.");

/// Every message, in descriptor order (kMessages[i] describes kDescriptors[i]).
inline constexpr const MessageSpec* kMessages[] = {
    &kBrakeCmd, &kBrakeReport, &kThrottleCmd, &kThrottleReport, &kSteeringCmd, &kSteeringReport, &kGearCmd, &kGearReport, &kTurnSignalCmd, &kMiscReport, &kWheelSpeedReport, &kWheelPositionReport, &kBrakeInfoReport, &kThrottleInfoReport, &kUlcCmd, &kUlcCfg, &kUlcReport, &kLicense, &kVersion,
};

/// The platform: its messages and what the DBC says about it as a whole (ulc_decode --dbc).
inline constexpr Platform kPlatform{
    "ULC Pacifica DBW 1", "ULC DBW AUTONOMY",
    "Chrysler Pacifica drive-by-wire and ULC messages, as decoded by ulc::dbw (ulc/dbw/codec.hpp). Sources: spec/pacifica-steer-by-wire.txt with NOTES.md; reference/dataspeed_fca_dbw1_frames_derived.csv for 0x060-0x063, 0x066, 0x067. Mode-dependent fields are multiplexed by their mode bit and named FIELD_MODE. All signals are little-endian (Intel). Checked against the C++ codec by tests/dbw/dbc_cross_check.py.",
    kMessages, std::size(kMessages)};

}  // namespace ulc::dbw::pacifica
