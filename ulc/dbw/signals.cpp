#include "ulc/dbw/signals.hpp"

#include <cstdint>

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

Signal signal_of(const FieldSpec& f, std::uint64_t p) {
  const std::int64_t raw = f.raw(p);
  Signal s;
  s.name = f.name;
  s.field = &f;
  s.kind = f.kind;
  s.value = f.kind == FieldKind::kValue ? f.scale.value(raw) : static_cast<double>(raw);
  s.unit = f.kind == FieldKind::kValue ? f.unit : f.kind == FieldKind::kChar ? "char" : "";
  s.flag = f.kind == FieldKind::kFlag;
  if (f.special != Special::kNone && raw == f.special_raw) {
    s.special = true;
    s.note = f.special_note;
    if (f.special == Special::kNoLimit) s.value = f.special_value;  // an invalid value keeps raw * scale
  }
  if (f.kind == FieldKind::kEnum) s.label = f.value_name(raw);
  return s;
}

}  // namespace

const MessageSpec* find_spec(std::uint32_t can_id) {
  const MessageDescriptor* d = find_descriptor(can_id);
  return d == nullptr ? nullptr : pacifica::kMessages[static_cast<std::size_t>(d - kDescriptors.data())];
}

void decode_signals(const CanFrame& frame, FrameSignals& out) {
  out.descriptor = nullptr;
  out.spec = nullptr;
  out.status = DecodeStatus{};
  out.count = 0;
  if (frame.error) {
    out.status.error = DecodeError::kErrorFrame;
    return;
  }
  if (frame.extended) {
    out.status.error = DecodeError::kExtendedFrame;
    return;
  }
  out.spec = find_spec(frame.id);
  if (out.spec == nullptr) {
    out.status.error = DecodeError::kUnknownId;
    return;
  }
  out.descriptor = out.spec->descriptor;
  std::uint64_t p = 0;
  std::int64_t mode = kAnyMode;
  out.status = detail::open_frame(frame, *out.spec, p, mode);
  if (!out.status.ok()) return;
  for (const FieldSpec& f : *out.spec) {
    if (f.mode != kAnyMode && f.mode != mode) continue;
    out.signals[out.count++] = signal_of(f, p);
  }
}

FrameSignals decode_signals(const CanFrame& frame) {
  FrameSignals out;
  decode_signals(frame, out);
  return out;
}

}  // namespace ulc::dbw
