#pragma once
// Typed, engineering-unit views of every CAN message the ULC speaks.
//
// Sources: ../shared/spec/pacifica-steer-by-wire.txt read with spec/NOTES.md (0x064..0x07F),
// and reference/dataspeed_fca_dbw1_frames_derived.csv for the pedal and gear frames the
// datasheet lacks (0x060..0x063, 0x066, 0x067). Field names follow the spec's signal names in
// snake_case, with the unit as a suffix. Bits the spec marks "Unimplemented" have no field.
//
// These are plain data. Encoding and decoding live in codec.hpp; the bit layout, scale and
// range of every field is documented there and in docs/protocol.md.

#include <array>
#include <cstdint>

namespace ulc::dbw {

// ---------------------------------------------------------------------------------------------
// Message identifiers (11-bit).
namespace id {
inline constexpr std::uint32_t kBrakeCmd = 0x060;
inline constexpr std::uint32_t kBrakeReport = 0x061;
inline constexpr std::uint32_t kThrottleCmd = 0x062;
inline constexpr std::uint32_t kThrottleReport = 0x063;
inline constexpr std::uint32_t kSteeringCmd = 0x064;
inline constexpr std::uint32_t kSteeringReport = 0x065;
inline constexpr std::uint32_t kGearCmd = 0x066;
inline constexpr std::uint32_t kGearReport = 0x067;
inline constexpr std::uint32_t kTurnSignalCmd = 0x068;
inline constexpr std::uint32_t kMiscReport = 0x069;
inline constexpr std::uint32_t kWheelSpeedReport = 0x06A;
inline constexpr std::uint32_t kWheelPositionReport = 0x070;
inline constexpr std::uint32_t kBrakeInfoReport = 0x074;
inline constexpr std::uint32_t kThrottleInfoReport = 0x075;
inline constexpr std::uint32_t kUlcCmd = 0x076;
inline constexpr std::uint32_t kUlcCfg = 0x077;
inline constexpr std::uint32_t kUlcReport = 0x078;
inline constexpr std::uint32_t kLicense = 0x07E;
inline constexpr std::uint32_t kVersion = 0x07F;
}  // namespace id

// ---------------------------------------------------------------------------------------------
// 0x060 Brake command (reference csv).
enum class BrakeCmdType : std::uint8_t {
  kNone = 0,
  kPedal = 1,     ///< pedal position, fraction 0..1 (1/65535 per LSB)
  kPercent = 2,   ///< percent of maximum, fraction 0..1 (1/65535 per LSB)
  kTorque = 3,    ///< brake torque, N-m (1 N-m per LSB)
  kTorqueRq = 4,  ///< brake torque request, N-m (1 N-m per LSB)
  kDecel = 6,     ///< deceleration, m/s^2 (0.001 per LSB, 0..10)
};

struct BrakeCmd {
  double pcmd = 0.0;  ///< unit set by cmd_type: fraction 0..1, N-m, or m/s^2
  BrakeCmdType cmd_type = BrakeCmdType::kNone;
  bool en = false;
  bool clear = false;
  bool ignore = false;
  std::uint8_t count = 0;  ///< watchdog counter
};

// 0x061 Brake report (reference csv).
struct BrakeReport {
  double pi = 0.0;  ///< pedal input: fraction (btype 0) or N-m (btype 1)
  double pc = 0.0;  ///< pedal command: fraction (btype 0) or decel m/s^2 (btype 1)
  double po = 0.0;  ///< pedal output: fraction (btype 0) or decel m/s^2 (btype 1)
  std::uint8_t btype = 0;   ///< 0 pedal emulator, 1 ACC/AEB decel braking
  bool wdcbrk = false;      ///< watchdog braking active
  std::uint8_t wdcsrc = 0;  ///< watchdog source enum, 0..15
  bool enabled = false;
  bool override = false;
  bool driver = false;
  bool fltwdc = false;
  bool flt1 = false;
  bool flt2 = false;
  bool fltpwr = false;
  bool tmout = false;
};

// 0x062 Throttle command (reference csv).
enum class ThrottleCmdType : std::uint8_t {
  kNone = 0,
  kPedal = 1,    ///< pedal position, fraction 0.15..0.80 (1/65535 per LSB)
  kPercent = 2,  ///< percent of travel, fraction 0..1 (1/65535 per LSB)
};

struct ThrottleCmd {
  double pcmd = 0.0;  ///< fraction 0..1 (1/65535 per LSB)
  ThrottleCmdType cmd_type = ThrottleCmdType::kNone;
  bool en = false;
  bool clear = false;
  bool ignore = false;
  std::uint8_t count = 0;  ///< watchdog counter
};

// 0x063 Throttle report (reference csv).
struct ThrottleReport {
  double pi = 0.0;  ///< pedal input, fraction 0..1
  double pc = 0.0;  ///< pedal command, fraction 0..1
  double po = 0.0;  ///< pedal output, fraction 0..1
  std::uint8_t wdcsrc = 0;
  bool enabled = false;
  bool override = false;
  bool driver = false;
  bool fltwdc = false;
  bool flt1 = false;
  bool flt2 = false;
  bool fltpwr = false;
  bool tmout = false;
};

// ---------------------------------------------------------------------------------------------
// 0x064 Steering command (spec 4.1.1).
enum class SteerCmdType : std::uint8_t {
  kAngle = 0,   ///< SCMD in deg, 0.1 deg/LSB, left positive, +-550 deg
  kTorque = 1,  ///< SCMD in N-m, 1/128 N-m/LSB, left positive, +-5.0 N-m
};

struct SteeringCmd {
  double scmd = 0.0;  ///< deg (angle mode) or N-m (torque mode), left positive
  bool en = false;
  bool clear = false;
  bool ignore = false;
  bool quiet = false;
  SteerCmdType cmd_type = SteerCmdType::kAngle;
  double svel_degps = 500.0;  ///< steering-wheel rate limit, 2 deg/s/LSB; raw 0 means 500
  std::uint8_t count = 0;     ///< watchdog counter
};

// 0x065 Steering report (spec 4.1.2; CMD is a 15-bit signed field, see NOTES).
struct SteeringReport {
  double angle_deg = 0.0;  ///< steering-wheel angle, left positive
  double cmd = 0.0;        ///< reported command: deg (tmode 0) or N-m (tmode 1)
  bool tmode = false;      ///< 1 = torque mode
  double speed_kph = 0.0;  ///< vehicle speed, 0.01 km/h/LSB, unsigned
  double torque_nm = 0.0;  ///< steering-column torque, 0.0625 N-m/LSB
  bool en = false;
  bool override = false;
  bool fltpwr = false;
  bool fltwdc = false;
  bool flt1 = false;
  bool flt2 = false;
  bool fltcal = false;
  bool tmout = false;
};

// ---------------------------------------------------------------------------------------------
// 0x066 Gear command and 0x067 gear report (reference csv).
enum class Gear : std::uint8_t {
  kNone = 0,
  kPark = 1,
  kReverse = 2,
  kNeutral = 3,
  kDrive = 4,
  kLow = 5,
};

struct GearCmd {
  Gear gcmd = Gear::kNone;
  bool clear = false;
};

enum class GearReject : std::uint8_t {
  kNone = 0,
  kShiftInProgress = 1,
  kOverride = 2,
  kVehicle = 5,
  kUnsupported = 6,
  kFault = 7,
};

struct GearReport {
  Gear state = Gear::kNone;
  bool override = false;
  Gear cmd = Gear::kNone;
  bool fltbus = false;
  GearReject reject = GearReject::kNone;
  bool ready = false;
};

// ---------------------------------------------------------------------------------------------
// 0x068 Turn signal command and 0x069 misc report (spec 4.3, 4.4).
enum class TurnSignal : std::uint8_t { kNone = 0, kLeft = 1, kRight = 2, kNotUsed = 3 };

struct TurnSignalCmd {
  TurnSignal trncmd = TurnSignal::kNone;
};

struct MiscReport {
  TurnSignal trnstat = TurnSignal::kNone;
  bool res = false;
  bool cncl = false;
  bool onoff = false;
  bool sinc = false;
  bool sdec = false;
  bool ginc = false;
  bool gdec = false;
  bool fltbus = false;
  bool ldok = false;
  bool ldup = false;
  bool lddwn = false;
  bool ldlft = false;
  bool ldrht = false;
  bool ccmode = false;
};

// ---------------------------------------------------------------------------------------------
// 0x06A Wheel speed and 0x070 wheel position (spec 4.5, 4.6).
struct WheelSpeedReport {
  double fl_radps = 0.0;  ///< 0.01 rad/s/LSB, signed
  double fr_radps = 0.0;
  double rl_radps = 0.0;
  double rr_radps = 0.0;
};

struct WheelPositionReport {
  std::int16_t fl = 0;  ///< counts, about 125.5 per revolution, wrapping
  std::int16_t fr = 0;
  std::int16_t rl = 0;
  std::int16_t rr = 0;
};

// ---------------------------------------------------------------------------------------------
// 0x074 Brake info and 0x075 throttle info (spec 4.7, 4.8).
struct BrakeInfoReport {
  double brktrqr_nm = 0.0;  ///< brake torque request, 3 N-m/LSB; 0 when invalid
  bool brktrqr_valid = true;  ///< false when the wire says 0xFFF (invalid)
  double brktrqa_nm = 0.0;  ///< brake torque actual, 3 N-m/LSB; 0 when invalid
  bool brktrqa_valid = true;  ///< false when the wire says 0xFFF (invalid)
  double bpedpc_pct = 0.0;  ///< brake pedal, 0.4 %/LSB
  double brkprsr_bar = 0.0;  ///< brake pressure, 0.1 bar/LSB
  bool statnry = false;      ///< vehicle stationary
};

struct ThrottleInfoReport {
  double axltrq_nm = 0.0;   ///< driver-intended axle torque, 15-bit signed, 1.5625 N-m/LSB
  double apedpc_pct = 0.0;  ///< accelerator pedal, 0.4 %/LSB
};

// ---------------------------------------------------------------------------------------------
// 0x076 ULC command, 0x077 ULC config, 0x078 ULC report (spec 4.2).
struct UlcCmd {
  double lin_vel_mps = 0.0;  ///< 0.0025 m/s/LSB; the receiver saturates to [-7, 45]
  double yaw_cmd = 0.0;      ///< rad/s (curv 0, 2.5e-4/LSB) or 1/m (curv 1, 6.1e-6/LSB)
  bool curv = false;         ///< 1 = curvature mode
  bool park = false;         ///< enable shifting out of park
  bool shift = false;        ///< enable control of the shifter
  bool steer = false;        ///< enable steering control
  bool pedals = false;       ///< enable brake and throttle control
  bool clear = false;        ///< request clear of driver override
};

/// Config values as the wire says them; 0 means "use the default" (see core's intake).
struct UlcCfg {
  double lin_accel_mps2 = 0.0;  ///< 0.025 m/s^2/LSB
  double lin_decel_mps2 = 0.0;  ///< 0.025 m/s^2/LSB
  double lat_accel_mps2 = 0.0;  ///< 0.05 m/s^2/LSB
  double ang_accel_radps2 = 0.0;  ///< 0.02 rad/s^2/LSB
};

struct UlcReport {
  double speed_ref_mps = 0.0;  ///< 13-bit signed, 0.02 m/s/LSB
  bool tmout = false;
  bool pedals = false;
  bool mode = false;  ///< 0 loose, 1 tight tracking
  double speed_meas_mps = 0.0;  ///< 13-bit signed, 0.02 m/s/LSB
  bool override = false;
  bool steer = false;
  bool curv = false;
  double accel_ref_mps2 = 0.0;   ///< int8, 0.05 m/s^2/LSB
  double accel_meas_mps2 = 0.0;  ///< int8, 0.05 m/s^2/LSB
  double max_ang_deg = 0.0;      ///< uint7, 5 deg/LSB (steering wheel)
  double max_rate_degps = 0.0;   ///< uint6, 8 deg/s/LSB (steering wheel)
  bool pre_st = false;
  bool pre_pd = false;
};

// ---------------------------------------------------------------------------------------------
// 0x07E License (spec 4.9), multiplexed by MUX; 0x07F Version (spec 4.10).
namespace license_mux {
inline constexpr std::uint8_t kFeatureBase = 0x00;
inline constexpr std::uint8_t kMac = 0x80;
inline constexpr std::uint8_t kDate0 = 0x81;
inline constexpr std::uint8_t kDate1 = 0x82;
inline constexpr std::uint8_t kVin0 = 0x83;
inline constexpr std::uint8_t kVin1 = 0x84;
inline constexpr std::uint8_t kVin2 = 0x85;
}  // namespace license_mux

/// One page of 0x07E. Which of the payload members are meaningful depends on mux.
struct License {
  std::uint8_t mux = 0;
  bool ready = false;
  bool trial = false;
  bool expired = false;
  // mux 0x00 (feature Base)
  bool feature_enabled = false;
  bool feature_trial = false;
  std::uint16_t trials_used = 0;
  std::uint16_t trials_remaining = 0;
  // mux 0x80..0x85: the page's raw characters/bytes (6 for MAC, date 0, VIN 0, VIN 1;
  // 4 for date 1; 5 for VIN 2)
  std::array<std::uint8_t, 6> bytes{};
};

struct Version {
  std::uint8_t module = 0;    ///< 0x03 = steering module
  std::uint8_t platform = 0;  ///< 0x10 = FCA_RU
  std::uint16_t major = 0;
  std::uint16_t minor = 0;
  std::uint16_t build = 0;
};

}  // namespace ulc::dbw
