// Encode and decode of every DBW message, derived from the messages' descriptions
// (pacifica.hpp). The rules (rejection order, reserved-bits policy, rounding, saturation) are
// stated in codec.hpp. What is here per message is only:
//   - the binding of each struct member to the description's field of that name (a member of
//     a mode-dependent field takes the field of the frame's mode);
//   - the License's page bytes, the one place the spec has logic a table cannot say.
// Everything else (bits, sign, scale, range, mode, value sets, SVEL's "raw 0 = 500", the 0xFFF
// "invalid" brake torque, reserved bits) comes from the description at compile time: each
// member's field is found by a constexpr lookup, so the code the compiler emits is the same
// straight-line bit arithmetic a hand-written decoder would be.

#include "ulc/dbw/codec.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

#include "ulc/dbw/frame_rules.hpp"
#include "ulc/dbw/pacifica.hpp"

namespace ulc::dbw {

const char* to_string(DecodeError error) {
  switch (error) {
    case DecodeError::kNone: return "ok";
    case DecodeError::kUnknownId: return "unknown id";
    case DecodeError::kErrorFrame: return "error frame";
    case DecodeError::kExtendedFrame: return "extended frame";
    case DecodeError::kRemoteFrame: return "remote frame";
    case DecodeError::kWrongId: return "wrong id";
    case DecodeError::kBadDlc: return "DLC above 8";
    case DecodeError::kShortLength: return "short length";
    case DecodeError::kUndefinedValue: return "undefined value";
    case DecodeError::kUnknownMux: return "unknown MUX";
    case DecodeError::kReservedBitsSet: return "reserved bits set";
  }
  return "invalid DecodeError";
}

const char* to_string(EncodeError error) {
  switch (error) {
    case EncodeError::kNone: return "ok";
    case EncodeError::kNotANumber: return "not a number";
    case EncodeError::kUndefinedValue: return "undefined value";
  }
  return "invalid EncodeError";
}

namespace {

// ---------------------------------------------------------------------------------------------
// Binding of struct members to fields

enum class Role : std::uint8_t {
  kValue,  ///< the member holds the field's value
  kValid,  ///< a bool that is false when the field holds its kInvalid raw value
};

template <class Msg, class T>
struct Member {
  T Msg::*member;
  const char* name;
  Role role;
};

template <class Msg, class T>
constexpr Member<Msg, T> bind(T Msg::*member, const char* name, Role role = Role::kValue) {
  return {member, name, role};
}

constexpr bool same(const char* a, const char* b) {
  for (std::size_t i = 0;; ++i) {
    if (a[i] != b[i]) return false;
    if (a[i] == '\0') return true;
  }
}

/// The fields of a message with one spec name: one, or one per mode.
struct FieldSet {
  std::uint8_t count = 0;
  std::uint8_t index[kMaxModes] = {};
};

constexpr FieldSet fields_named(const MessageSpec& spec, const char* name) {
  FieldSet s;
  for (std::uint8_t i = 0; i < spec.field_count; ++i) {
    if (same(spec.fields[i].name, name) && s.count < kMaxModes) s.index[s.count++] = i;
  }
  return s;
}

template <class Msg>
struct Binding;

#define ULC_DBW_BINDING(Msg, Spec, ...)                                   \
  template <>                                                             \
  struct Binding<Msg> {                                                   \
    static constexpr const MessageSpec& kSpec = pacifica::Spec;           \
    static constexpr auto kMembers = std::make_tuple(__VA_ARGS__);        \
    static_assert(pacifica::Spec.descriptor->id == MessageTraits<Msg>::kId, \
                  "binding and description of different messages");     \
  };

ULC_DBW_BINDING(BrakeCmd, kBrakeCmd, bind(&BrakeCmd::cmd_type, "CMD_TYPE"), bind(&BrakeCmd::pcmd, "PCMD"),
                bind(&BrakeCmd::en, "EN"), bind(&BrakeCmd::clear, "CLEAR"), bind(&BrakeCmd::ignore, "IGNORE"),
                bind(&BrakeCmd::count, "COUNT"))
ULC_DBW_BINDING(BrakeReport, kBrakeReport, bind(&BrakeReport::btype, "BTYPE"), bind(&BrakeReport::pi, "PI"),
                bind(&BrakeReport::pc, "PC"), bind(&BrakeReport::po, "PO"), bind(&BrakeReport::wdcbrk, "WDCBRK"),
                bind(&BrakeReport::wdcsrc, "WDCSRC"), bind(&BrakeReport::enabled, "ENABLED"),
                bind(&BrakeReport::override, "OVERRIDE"), bind(&BrakeReport::driver, "DRIVER"),
                bind(&BrakeReport::fltwdc, "FLTWDC"), bind(&BrakeReport::flt1, "FLT1"),
                bind(&BrakeReport::flt2, "FLT2"), bind(&BrakeReport::fltpwr, "FLTPWR"),
                bind(&BrakeReport::tmout, "TMOUT"))
ULC_DBW_BINDING(ThrottleCmd, kThrottleCmd, bind(&ThrottleCmd::cmd_type, "CMD_TYPE"), bind(&ThrottleCmd::pcmd, "PCMD"),
                bind(&ThrottleCmd::en, "EN"), bind(&ThrottleCmd::clear, "CLEAR"),
                bind(&ThrottleCmd::ignore, "IGNORE"), bind(&ThrottleCmd::count, "COUNT"))
ULC_DBW_BINDING(ThrottleReport, kThrottleReport, bind(&ThrottleReport::pi, "PI"), bind(&ThrottleReport::pc, "PC"),
                bind(&ThrottleReport::po, "PO"), bind(&ThrottleReport::wdcsrc, "WDCSRC"),
                bind(&ThrottleReport::enabled, "ENABLED"), bind(&ThrottleReport::override, "OVERRIDE"),
                bind(&ThrottleReport::driver, "DRIVER"), bind(&ThrottleReport::fltwdc, "FLTWDC"),
                bind(&ThrottleReport::flt1, "FLT1"), bind(&ThrottleReport::flt2, "FLT2"),
                bind(&ThrottleReport::fltpwr, "FLTPWR"), bind(&ThrottleReport::tmout, "TMOUT"))
ULC_DBW_BINDING(SteeringCmd, kSteeringCmd, bind(&SteeringCmd::cmd_type, "CMD_TYPE"), bind(&SteeringCmd::scmd, "SCMD"),
                bind(&SteeringCmd::en, "EN"), bind(&SteeringCmd::clear, "CLEAR"),
                bind(&SteeringCmd::ignore, "IGNORE"), bind(&SteeringCmd::quiet, "QUIET"),
                bind(&SteeringCmd::svel_degps, "SVEL"), bind(&SteeringCmd::count, "COUNT"))
ULC_DBW_BINDING(SteeringReport, kSteeringReport, bind(&SteeringReport::angle_deg, "ANGLE"),
                bind(&SteeringReport::tmode, "TMODE"), bind(&SteeringReport::cmd, "CMD"),
                bind(&SteeringReport::speed_kph, "SPEED"), bind(&SteeringReport::torque_nm, "TORQUE"),
                bind(&SteeringReport::en, "EN"), bind(&SteeringReport::override, "OVERRIDE"),
                bind(&SteeringReport::fltpwr, "FLTPWR"), bind(&SteeringReport::fltwdc, "FLTWDC"),
                bind(&SteeringReport::flt1, "FLT1"), bind(&SteeringReport::flt2, "FLT2"),
                bind(&SteeringReport::fltcal, "FLTCAL"), bind(&SteeringReport::tmout, "TMOUT"))
ULC_DBW_BINDING(GearCmd, kGearCmd, bind(&GearCmd::gcmd, "GCMD"), bind(&GearCmd::clear, "CLEAR"))
ULC_DBW_BINDING(GearReport, kGearReport, bind(&GearReport::state, "STATE"), bind(&GearReport::override, "OVERRIDE"),
                bind(&GearReport::cmd, "CMD"), bind(&GearReport::fltbus, "FLTBUS"),
                bind(&GearReport::reject, "REJECT"), bind(&GearReport::ready, "READY"))
ULC_DBW_BINDING(TurnSignalCmd, kTurnSignalCmd, bind(&TurnSignalCmd::trncmd, "TRNCMD"))
ULC_DBW_BINDING(MiscReport, kMiscReport, bind(&MiscReport::trnstat, "TRNSTAT"), bind(&MiscReport::res, "RES"),
                bind(&MiscReport::cncl, "CNCL"), bind(&MiscReport::onoff, "ONOFF"), bind(&MiscReport::sinc, "SINC"),
                bind(&MiscReport::sdec, "SDEC"), bind(&MiscReport::ginc, "GINC"), bind(&MiscReport::gdec, "GDEC"),
                bind(&MiscReport::fltbus, "FLTBUS"), bind(&MiscReport::ldok, "LDOK"), bind(&MiscReport::ldup, "LDUP"),
                bind(&MiscReport::lddwn, "LDDWN"), bind(&MiscReport::ldlft, "LDLFT"),
                bind(&MiscReport::ldrht, "LDRHT"), bind(&MiscReport::ccmode, "CCMODE"))
ULC_DBW_BINDING(WheelSpeedReport, kWheelSpeedReport, bind(&WheelSpeedReport::fl_radps, "FL"),
                bind(&WheelSpeedReport::fr_radps, "FR"), bind(&WheelSpeedReport::rl_radps, "RL"),
                bind(&WheelSpeedReport::rr_radps, "RR"))
ULC_DBW_BINDING(WheelPositionReport, kWheelPositionReport, bind(&WheelPositionReport::fl, "FL"),
                bind(&WheelPositionReport::fr, "FR"), bind(&WheelPositionReport::rl, "RL"),
                bind(&WheelPositionReport::rr, "RR"))
ULC_DBW_BINDING(BrakeInfoReport, kBrakeInfoReport, bind(&BrakeInfoReport::brktrqr_nm, "BRKTRQR"),
                bind(&BrakeInfoReport::brktrqr_valid, "BRKTRQR", Role::kValid),
                bind(&BrakeInfoReport::brktrqa_nm, "BRKTRQA"),
                bind(&BrakeInfoReport::brktrqa_valid, "BRKTRQA", Role::kValid),
                bind(&BrakeInfoReport::bpedpc_pct, "BPEDPC"), bind(&BrakeInfoReport::brkprsr_bar, "BRKPRSR"),
                bind(&BrakeInfoReport::statnry, "STATNRY"))
ULC_DBW_BINDING(ThrottleInfoReport, kThrottleInfoReport, bind(&ThrottleInfoReport::axltrq_nm, "AXLTRQ"),
                bind(&ThrottleInfoReport::apedpc_pct, "APEDPC"))
ULC_DBW_BINDING(UlcCmd, kUlcCmd, bind(&UlcCmd::lin_vel_mps, "LIN_VEL"), bind(&UlcCmd::curv, "CURV"),
                bind(&UlcCmd::yaw_cmd, "YAW_CMD"), bind(&UlcCmd::park, "PARK"), bind(&UlcCmd::shift, "SHIFT"),
                bind(&UlcCmd::steer, "STEER"), bind(&UlcCmd::pedals, "PEDALS"), bind(&UlcCmd::clear, "CLEAR"))
ULC_DBW_BINDING(UlcCfg, kUlcCfg, bind(&UlcCfg::lin_accel_mps2, "LIN_ACCEL"), bind(&UlcCfg::lin_decel_mps2, "LIN_DECEL"),
                bind(&UlcCfg::lat_accel_mps2, "LAT_ACCEL"), bind(&UlcCfg::ang_accel_radps2, "ANG_ACCEL"))
ULC_DBW_BINDING(UlcReport, kUlcReport, bind(&UlcReport::speed_ref_mps, "SPEED_REF"), bind(&UlcReport::tmout, "TMOUT"),
                bind(&UlcReport::pedals, "PEDALS"), bind(&UlcReport::mode, "MODE"),
                bind(&UlcReport::speed_meas_mps, "SPEED_MEAS"), bind(&UlcReport::override, "OVERRIDE"),
                bind(&UlcReport::steer, "STEER"), bind(&UlcReport::curv, "CURV"),
                bind(&UlcReport::accel_ref_mps2, "ACCEL_REF"), bind(&UlcReport::accel_meas_mps2, "ACCEL_MEAS"),
                bind(&UlcReport::max_ang_deg, "MAX_ANG"), bind(&UlcReport::max_rate_degps, "MAX_RATE"),
                bind(&UlcReport::pre_st, "PRE_ST"), bind(&UlcReport::pre_pd, "PRE_PD"))
ULC_DBW_BINDING(License, kLicense, bind(&License::mux, "MUX"), bind(&License::ready, "READY"),
                bind(&License::trial, "TRIAL"), bind(&License::expired, "EXPIRED"),
                bind(&License::feature_enabled, "ENABLED"), bind(&License::feature_trial, "FEATURE_TRIAL"),
                bind(&License::trials_used, "TRIALS_USED"), bind(&License::trials_remaining, "TRIALS_REMAINING"))
ULC_DBW_BINDING(Version, kVersion, bind(&Version::module, "MODULE"), bind(&Version::platform, "PLATFORM"),
                bind(&Version::major, "MAJOR"), bind(&Version::minor, "MINOR"), bind(&Version::build, "BUILD"))
#undef ULC_DBW_BINDING

template <class Msg>
constexpr std::size_t kMemberCount = std::tuple_size_v<std::decay_t<decltype(Binding<Msg>::kMembers)>>;

/// Member I of Msg's binding, and the fields of its name: variable templates, not local
/// `constexpr` variables, so the static analyzer never explores their search as code
/// (detail::kConst).
template <class Msg, std::size_t I>
inline constexpr auto kMember = std::get<I>(Binding<Msg>::kMembers);
template <class Msg, std::size_t I>
inline constexpr FieldSet kFieldsOf = fields_named(Binding<Msg>::kSpec, kMember<Msg, I>.name);

template <class Msg, std::size_t I>
using MemberType = std::decay_t<decltype(std::declval<Msg&>().*(kMember<Msg, I>.member))>;

/// The binding (index) of the member with `name` and `role`, or kMemberCount when none.
template <class Msg, std::size_t I = 0>
constexpr std::size_t member_named(const char* name, Role role) {
  if constexpr (I == kMemberCount<Msg>) {
    return I;
  } else {
    return same(kMember<Msg, I>.name, name) && kMember<Msg, I>.role == role ? I : member_named<Msg, I + 1>(name, role);
  }
}

/// The integer type a member of type T holds (an enum's underlying type).
template <class T, bool = std::is_enum_v<T>>
struct RawTypeOf {
  using type = T;
};
template <class T>
struct RawTypeOf<T, true> {
  using type = std::underlying_type_t<T>;
};
template <class T>
using RawType = typename RawTypeOf<T>::type;

template <class T>
constexpr std::int64_t raw_of(T v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<std::int64_t>(static_cast<std::underlying_type_t<T>>(v));
  } else {
    return static_cast<std::int64_t>(v);
  }
}

/// Every member's binding names a field of the description, once per mode at most.
template <class Msg, std::size_t... I>
constexpr bool bindings_complete(std::index_sequence<I...>) {
  return ((kFieldsOf<Msg, I>.count > 0) && ...);
}

// ---------------------------------------------------------------------------------------------
// Decoding

using detail::kConst;

template <class Msg, std::size_t F, Role R, class T>
inline void read_field(T& dst, std::uint64_t p) {
  constexpr const FieldSpec& f = Binding<Msg>::kSpec.fields[F];
  const std::int64_t raw = detail::raw_at<Binding<Msg>::kSpec, F>(p);
  if constexpr (std::is_same_v<T, double>) {
    if constexpr (f.special == Special::kNone) {
      dst = f.scale.value(raw);
    } else if constexpr (f.special == Special::kNoLimit) {
      dst = raw == kConst<f.special_raw> ? f.special_value : f.scale.value(raw);
    } else {
      dst = raw == kConst<f.special_raw> ? 0.0 : f.scale.value(raw);
    }
  } else if constexpr (std::is_same_v<T, bool>) {
    if constexpr (R == Role::kValid) {
      dst = raw != kConst<f.special_raw>;
    } else {
      dst = raw != 0;
    }
  } else {
    // NOLINTNEXTLINE(clang-analyzer-optin.core.EnumCastOutOfRange): open_frame has rejected every raw value outside a closed field's value set; the analyzer cannot read that set's bitmap (kDefinedBits)
    dst = static_cast<T>(raw);
  }
}

template <class Msg, std::size_t I, std::size_t... K>
inline void read_in_mode(Msg& m, std::uint64_t p, std::int64_t mode, std::index_sequence<K...>) {
  constexpr const auto& b = kMember<Msg, I>;
  constexpr const FieldSet& set = kFieldsOf<Msg, I>;
  // The field of the frame's mode; none (the member keeps its default) when the mode has none.
  (void)(((mode == kConst<static_cast<std::int64_t>(Binding<Msg>::kSpec.fields[set.index[K]].mode)>) &&
          (read_field<Msg, set.index[K], b.role>(m.*(b.member), p), true)) ||
         ...);
}

template <class Msg, std::size_t I>
inline void read_member(Msg& m, std::uint64_t p, std::int64_t mode) {
  constexpr const auto& b = kMember<Msg, I>;
  constexpr const FieldSet& set = kFieldsOf<Msg, I>;
  if constexpr (set.count == 1 && Binding<Msg>::kSpec.fields[set.index[0]].mode == kAnyMode) {
    read_field<Msg, set.index[0], b.role>(m.*(b.member), p);
  } else {
    read_in_mode<Msg, I>(m, p, mode, std::make_index_sequence<kFieldsOf<Msg, I>.count>{});
  }
}

template <class Msg, std::size_t... I>
inline void read_members(Msg& m, std::uint64_t p, std::int64_t mode, std::index_sequence<I...>) {
  (read_member<Msg, I>(m, p, mode), ...);
}

/// The spec's logic past the table: a 0x07E page's string or MAC bytes (bytes 2.. of the
/// page; as many as the page's description uses, the others 0).
inline void read_extra(License& m, std::uint64_t p, std::int64_t mode) {
  if (mode == license_mux::kFeatureBase) return;
  const std::uint64_t used = detail::used_bits<pacifica::kLicense>(mode, std::make_index_sequence<pacifica::kLicense.mode_count>{});
  const std::uint64_t bytes = (p & used) >> 16;
  for (unsigned i = 0; i < m.bytes.size(); ++i) m.bytes[i] = static_cast<std::uint8_t>(bytes >> (8 * i));
}
template <class Msg>
inline void read_extra(Msg&, std::uint64_t, std::int64_t) {}

template <class Msg>
DecodeStatus decode_message(const CanFrame& frame, Msg& out) {
  static_assert(bindings_complete<Msg>(std::make_index_sequence<kMemberCount<Msg>>{}),
                "a member is bound to a field its message's description lacks");
  std::uint64_t p = 0;
  std::int64_t mode = kAnyMode;
  const DecodeStatus s = detail::open_frame<Binding<Msg>::kSpec>(frame, p, mode);
  if (!s.ok()) return s;
  Msg m;
  read_members<Msg>(m, p, mode, std::make_index_sequence<kMemberCount<Msg>>{});
  read_extra(m, p, mode);
  out = m;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Encoding

/// Accumulates one frame's payload and the status of its encoding. After the first refusal
/// it stops writing; the caller then leaves the output frame untouched.
class Writer {
 public:
  explicit Writer(const EncodeOptions& options) : options_(options) {}

  bool ok() const { return status_.ok(); }

  /// An engineering value: NaN is refused; otherwise value / step, rounded, saturated to the
  /// field's encode range. The field is field F of S, its properties constants (detail::kConst).
  template <const MessageSpec& S, std::size_t F>
  [[gnu::always_inline]] void scaled(double value) {
    constexpr const FieldSpec& f = S.fields[F];
    if (!status_.ok()) return;
    if (std::isnan(value)) {
      refuse(EncodeError::kNotANumber, f, value);
      return;
    }
    const double ratio = value / f.scale.step();
    const double r = options_.rounding == Rounding::kNearest ? std::round(ratio) : std::trunc(ratio);
    // Clamped first, then one test of whether that moved it: the bookkeeping is one branch,
    // not one per bound (each branch doubles the paths the static analyzer explores).
    constexpr double kLow = static_cast<double>(kConst<f.raw_min>);
    constexpr double kHigh = static_cast<double>(kConst<f.raw_max>);
    const double clamped = r < kLow ? kLow : (r > kHigh ? kHigh : r);
    if (clamped != r) saturated(f, value);
    put<S, F>(static_cast<std::int64_t>(clamped));
  }

  /// An integer or enum value for field F of S: refused when the field's value set is closed
  /// and lacks it, otherwise saturated to the encode range. The caller says at compile time
  /// which bound the member's C++ type can cross (a uint8_t COUNT cannot leave an 8-bit
  /// unsigned field), so only the checks that can act are emitted.
  template <const MessageSpec& S, std::size_t F, bool kCanBeLow, bool kCanBeHigh>
  [[gnu::always_inline]] void integer(std::int64_t raw) {
    constexpr const FieldSpec& f = S.fields[F];
    if (!status_.ok()) return;
    if constexpr (f.closed) {
      if (!detail::defined_at<S, F>(raw)) {
        refuse(EncodeError::kUndefinedValue, f, static_cast<double>(raw));
        return;
      }
    }
    if constexpr (kCanBeLow) {
      if (raw < kConst<f.raw_min>) {
        saturated(f, static_cast<double>(raw));
        raw = kConst<f.raw_min>;
      }
    }
    if constexpr (kCanBeHigh) {
      if (raw > kConst<f.raw_max>) {
        saturated(f, static_cast<double>(raw));
        raw = kConst<f.raw_max>;
      }
    }
    put<S, F>(raw);
  }

  /// `raw` into field F of S's bits.
  template <const MessageSpec& S, std::size_t F>
  [[gnu::always_inline]] void put(std::int64_t raw) {
    payload_ |= (static_cast<std::uint64_t>(raw) << kConst<S.fields[F].start>) & kConst<S.fields[F].mask()>;
  }
  void put_bits(unsigned start, std::uint64_t bits) { payload_ |= bits << start; }

  /// Finishes: writes the frame when nothing was refused. The message's id and length are
  /// constants and the payload is stored as one word (a byte loop over the length was a sixth
  /// of MiscReport's and License's encode).
  template <std::uint32_t Id, std::uint8_t Length>
  EncodeStatus finish(CanFrame& out) const {
    static_assert(Length <= 8, "a classic CAN frame");
    if (status_.ok()) {
      CanFrame f;
      f.id = Id;
      f.len = Length;
      // Bytes past the length stay zero (CanFrame's invariant).
      constexpr std::uint64_t kKept = Length >= 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * Length)) - 1;
      const std::uint64_t p = payload_ & kKept;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
      std::memcpy(f.data.data(), &p, sizeof p);  // the payload is little-endian, as the host
#else
      for (unsigned i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(p >> (8 * i));
#endif
      out = f;
    }
    return status_;
  }

 private:
  void refuse(EncodeError e, const FieldSpec& f, double value) {
    status_.error = e;
    status_.refused = {f.name, value, f.min_value(), f.max_value()};
  }
  void saturated(const FieldSpec& f, double value) {
    ++status_.saturated_count;
    if (status_.first_saturated.field == nullptr) {
      status_.first_saturated = {f.name, value, f.min_value(), f.max_value()};
    }
  }

  const EncodeOptions& options_;
  EncodeStatus status_;
  std::uint64_t payload_ = 0;
};

template <class Msg, std::size_t F, std::size_t I>
inline void write_field(const Msg& m, Writer& w) {
  constexpr const MessageSpec& spec = Binding<Msg>::kSpec;
  constexpr const FieldSpec& f = spec.fields[F];
  constexpr const auto& b = kMember<Msg, I>;
  using T = MemberType<Msg, I>;
  if constexpr (b.role == Role::kValid) {
    return;  // written with its value
  } else if constexpr (f.special == Special::kInvalid) {
    constexpr std::size_t kValid = kConst<member_named<Msg>(b.name, Role::kValid)>;
    static_assert(kValid < kMemberCount<Msg>, "a field with an invalid value needs a valid flag");
    if (!(m.*(kMember<Msg, kValid>.member))) {
      w.put<spec, F>(kConst<f.special_raw>);
      return;
    }
    w.scaled<spec, F>(m.*(b.member));
  } else if constexpr (std::is_same_v<T, double>) {
    w.scaled<spec, F>(m.*(b.member));
  } else if constexpr (std::is_same_v<T, bool>) {
    w.put_bits(kConst<f.start>, std::uint64_t{m.*(b.member)});  // 0 or 1, no branch
  } else {
    using Limits = std::numeric_limits<RawType<T>>;
    constexpr bool kCanBeLow = kConst<(Limits::min() < f.raw_min)>;
    constexpr bool kCanBeHigh = kConst<(Limits::max() > f.raw_max)>;
    w.integer<spec, F, kCanBeLow, kCanBeHigh>(raw_of(m.*(b.member)));
  }
}

template <class Msg, std::size_t I, std::size_t... K>
inline void write_in_mode(const Msg& m, Writer& w, std::int64_t mode, std::index_sequence<K...>) {
  constexpr const FieldSet& set = kFieldsOf<Msg, I>;
  (void)(((mode == kConst<static_cast<std::int64_t>(Binding<Msg>::kSpec.fields[set.index[K]].mode)>) &&
          (write_field<Msg, set.index[K], I>(m, w), true)) ||
         ...);
}

template <class Msg, std::size_t I>
inline void write_member(const Msg& m, Writer& w, std::int64_t mode) {
  constexpr const FieldSet& set = kFieldsOf<Msg, I>;
  if constexpr (set.count == 1 && Binding<Msg>::kSpec.fields[set.index[0]].mode == kAnyMode) {
    write_field<Msg, set.index[0], I>(m, w);
  } else {
    write_in_mode<Msg, I>(m, w, mode, std::make_index_sequence<kFieldsOf<Msg, I>.count>{});
  }
}

template <class Msg, std::size_t... I>
inline void write_members(const Msg& m, Writer& w, std::int64_t mode, std::index_sequence<I...>) {
  (write_member<Msg, I>(m, w, mode), ...);
}

/// The raw value of the message's mode field, from the member bound to it.
template <class Msg>
inline std::int64_t mode_of(const Msg& m) {
  constexpr const MessageSpec& spec = Binding<Msg>::kSpec;
  if constexpr (spec.mode_field < 0) {
    return kAnyMode;
  } else {
    constexpr std::size_t kMode = kConst<member_named<Msg>(spec.fields[spec.mode_field].name, Role::kValue)>;
    static_assert(kMode < kMemberCount<Msg>, "the mode field needs a member");
    return raw_of(m.*(kMember<Msg, kMode>.member));
  }
}

inline void write_extra(const License& m, Writer& w, std::int64_t mode) {
  if (mode == license_mux::kFeatureBase) return;
  const std::uint64_t used = detail::used_bits<pacifica::kLicense>(mode, std::make_index_sequence<pacifica::kLicense.mode_count>{});
  std::uint64_t bytes = 0;
  for (unsigned i = 0; i < m.bytes.size(); ++i) bytes |= std::uint64_t{m.bytes[i]} << (8 * i);
  w.put_bits(16, bytes & (used >> 16));
}
template <class Msg>
inline void write_extra(const Msg&, Writer&, std::int64_t) {}

template <class Msg>
EncodeStatus encode_message(const Msg& m, CanFrame& out, const EncodeOptions& options) {
  Writer w(options);
  const std::int64_t mode = mode_of(m);
  write_members<Msg>(m, w, mode, std::make_index_sequence<kMemberCount<Msg>>{});
  write_extra(m, w, mode);
  constexpr const MessageDescriptor& d = *Binding<Msg>::kSpec.descriptor;
  return w.finish<d.id, d.length>(out);
}

}  // namespace

#define ULC_DBW_CODEC(Msg)                                                                   \
  /* NOLINTNEXTLINE(bugprone-macro-parentheses): Msg is a type name, (Msg)& would not compile */ \
  DecodeStatus decode(const CanFrame& frame, Msg& out) { return decode_message(frame, out); } \
  EncodeStatus encode(const Msg& msg, CanFrame& out, const EncodeOptions& options) {         \
    return encode_message(msg, out, options);                                                \
  }
ULC_DBW_CODEC(BrakeCmd)
ULC_DBW_CODEC(BrakeReport)
ULC_DBW_CODEC(ThrottleCmd)
ULC_DBW_CODEC(ThrottleReport)
ULC_DBW_CODEC(SteeringCmd)
ULC_DBW_CODEC(SteeringReport)
ULC_DBW_CODEC(GearCmd)
ULC_DBW_CODEC(GearReport)
ULC_DBW_CODEC(TurnSignalCmd)
ULC_DBW_CODEC(MiscReport)
ULC_DBW_CODEC(WheelSpeedReport)
ULC_DBW_CODEC(WheelPositionReport)
ULC_DBW_CODEC(BrakeInfoReport)
ULC_DBW_CODEC(ThrottleInfoReport)
ULC_DBW_CODEC(UlcCmd)
ULC_DBW_CODEC(UlcCfg)
ULC_DBW_CODEC(UlcReport)
ULC_DBW_CODEC(License)
ULC_DBW_CODEC(Version)
#undef ULC_DBW_CODEC

}  // namespace ulc::dbw
