#include "ulc/dbw/signals.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <utility>

#include "ulc/dbw/frame_rules.hpp"
#include "ulc/dbw/pacifica.hpp"

namespace ulc::dbw {

static_assert(std::size(pacifica::kMessages) == kDescriptors.size(), "one description per descriptor");

namespace {

constexpr bool descriptions_in_descriptor_order() {
  for (std::size_t i = 0; i < kDescriptors.size(); ++i) {
    if (pacifica::kMessages[i]->descriptor != &kDescriptors[i]) return false;
  }
  return true;
}
static_assert(descriptions_in_descriptor_order(), "kMessages[i] describes kDescriptors[i]");

constexpr bool listing_fits() {
  for (const MessageSpec* m : pacifica::kMessages) {
    for (std::uint8_t i = 0; i < m->mode_count; ++i) {
      std::size_t n = 0;
      for (const FieldSpec& f : *m) n += f.mode == kAnyMode || f.mode == m->modes[i].mode ? 1 : 0;
      if (n > kMaxSignals) return false;
    }
  }
  return true;
}
static_assert(listing_fits(), "kMaxSignals holds every mode's fields");

constexpr bool closed_fields_fit_their_bitmap() {
  for (const MessageSpec* m : pacifica::kMessages) {
    for (const FieldSpec& f : *m) {
      if (f.closed && f.len > 8) return false;
    }
  }
  return true;
}
static_assert(closed_fields_fit_their_bitmap(), "FieldSpec::defined_bits covers 8-bit fields");

template <const MessageSpec& S, std::size_t I>
inline void list_field(std::uint64_t p, std::int64_t mode, FrameSignals& out) {
  // The description's properties as constants (detail::kConst), so the static analyzer does
  // not split its paths on them.
  constexpr const FieldSpec& f = S.fields[I];
  if constexpr (f.mode != kAnyMode) {
    if (mode != detail::kConst<static_cast<std::int64_t>(f.mode)>) return;
  }
  const std::int64_t raw = detail::raw_at<S, I>(p);
  Signal& s = out.signals[out.count++];
  // Every member set once (no zeroing first: a listing fills up to 16 of them per frame).
  s.name = f.name;
  s.raw = raw;
  s.field = &f;
  s.kind = f.kind;
  if constexpr (f.kind == FieldKind::kValue) {
    s.value = f.scale.value(raw);
    s.unit = f.unit;
  } else {
    s.value = static_cast<double>(raw);
    if constexpr (f.kind == FieldKind::kChar) {
      s.unit = "char";
    } else {
      s.unit = "";
    }
  }
  s.flag = detail::kConst<f.kind == FieldKind::kFlag>;
  s.special = false;
  s.note = nullptr;
  s.label = nullptr;
  if constexpr (f.special != Special::kNone) {
    if (raw == detail::kConst<f.special_raw>) {
      s.special = true;
      s.note = f.special_note;
      if constexpr (f.special == Special::kNoLimit) s.value = f.special_value;  // invalid keeps raw * scale
    }
  }
  if constexpr (f.kind == FieldKind::kEnum) s.label = detail::value_name_at<S, I>(raw);
}

template <const MessageSpec& S, std::size_t... I>
void list_fields(std::uint64_t p, std::int64_t mode, FrameSignals& out, std::index_sequence<I...>) {
  (list_field<S, I>(p, mode, out), ...);
}

template <const MessageSpec& S>
void list_message(const CanFrame& frame, FrameSignals& out) {
  std::uint64_t p = 0;
  std::int64_t mode = kAnyMode;
  out.status = detail::open_frame<S>(frame, p, mode);
  if (!out.status.ok()) return;
  list_fields<S>(p, mode, out, std::make_index_sequence<S.field_count>{});
}

using Lister = void (*)(const CanFrame&, FrameSignals&);

template <std::size_t... I>
constexpr std::array<Lister, sizeof...(I)> make_listers(std::index_sequence<I...>) {
  return {{&list_message<*pacifica::kMessages[I]>...}};
}
/// One lister per message, kListers[i] for kDescriptors[i].
constexpr auto kListers = make_listers(std::make_index_sequence<std::size(pacifica::kMessages)>{});

/// decode_signals' work: the frame's message by its id, then that message's lister.
void decode_with(const CanFrame& frame, FrameSignals& out) {
  out.descriptor = nullptr;
  out.spec = nullptr;
  out.status = DecodeStatus{};
  out.count = 0;
  const std::size_t i = detail::message_index(frame, out.status.error);
  if (i == kDescriptors.size()) return;
  out.spec = pacifica::kMessages[i];
  out.descriptor = out.spec->descriptor;
  kListers[i](frame, out);
}

}  // namespace

const MessageSpec* find_spec(std::uint32_t can_id) {
  const std::size_t i = descriptor_index(can_id);
  return i == kDescriptors.size() ? nullptr : pacifica::kMessages[i];
}

void decode_signals(const CanFrame& frame, FrameSignals& out) { decode_with(frame, out); }

FrameSignals decode_signals(const CanFrame& frame) {
  FrameSignals out;
  decode_signals(frame, out);
  return out;
}

}  // namespace ulc::dbw
