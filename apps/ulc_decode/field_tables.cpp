#include "apps/ulc_decode/field_tables.hpp"
#include "apps/ulc_decode/shortest_text.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace ulc::apps {

namespace {

std::string number(double v) { return shortest_text(v); }
std::string integer(std::int64_t v) { return shortest_text(v); }

/// 0x0NN, 0xNN: `digits` upper-case hex digits.
std::string hex(std::int64_t v, int digits) {
  char buf[24];
  const int n = std::snprintf(buf, sizeof buf, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return n > 0 ? std::string(buf) : std::string();
}

/// The scale as a decimal when that is short (0.1, 0.0625, 6.1e-06), else as the exact
/// fraction (1/65535, 1/128).
std::string scale_text(const dbw::Scale& s) {
  std::string decimal = number(s.step());
  if (s.den == 1 || decimal.size() <= 8) return decimal;
  return integer(s.num) + "/" + integer(s.den);
}

std::string mode_text(const dbw::MessageSpec& m, std::int64_t mode) {
  return m.mode_is_page ? hex(mode, 2) : integer(mode);
}

std::string bits_text(unsigned start, unsigned len) {
  return len == 1 ? integer(start) : integer(start) + "-" + integer(start + len - 1);
}

std::string type_text(const dbw::MessageSpec& m, const dbw::FieldSpec& f) {
  std::string t = f.kind == dbw::FieldKind::kFlag
                      ? "bit"
                      : (f.sign == dbw::Sign::kSigned ? "int" : "uint") + integer(f.len);
  if (f.mode != dbw::kAnyMode) t += " (mux " + mode_text(m, f.mode) + ")";
  return t;
}

/// The runs of set bits of `bits`, as "2-12, 15, 17"; "none" when there are none.
std::string bit_ranges(std::uint64_t bits) {
  std::string out;
  for (unsigned b = 0; b < 64;) {
    if (((bits >> b) & 1U) == 0) {
      ++b;
      continue;
    }
    unsigned e = b;
    while (e + 1 < 64 && ((bits >> (e + 1)) & 1U) != 0) ++e;
    if (!out.empty()) out += ", ";
    out += bits_text(b, e - b + 1);
    b = e + 1;
  }
  return out.empty() ? "none" : out;
}

std::string reserved_text(const dbw::MessageSpec& m) {
  const unsigned len = m.descriptor->length;
  const std::uint64_t in_frame = len >= 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * len)) - 1;
  if (m.mode_field < 0 || m.mode_count == 0) return bit_ranges(in_frame & ~m.always_used);
  // Modes with the same reserved bits together, in the order the description lists them.
  std::vector<std::pair<std::uint64_t, std::vector<std::int64_t>>> groups;
  for (std::uint8_t i = 0; i < m.mode_count; ++i) {
    const std::uint64_t reserved = in_frame & ~m.modes[i].used;
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == reserved; });
    if (g == groups.end()) {
      groups.push_back({reserved, {m.modes[i].mode}});
    } else {
      g->second.push_back(m.modes[i].mode);
    }
  }
  if (groups.size() == 1) return bit_ranges(groups[0].first);
  std::string out;
  const char* mode_name = m.fields[m.mode_field].name;
  for (const auto& [reserved, modes] : groups) {
    if (!out.empty()) out += "; ";
    out += mode_name;
    for (std::size_t k = 0; k < modes.size(); ++k) out += (k == 0 ? " " : ", ") + mode_text(m, modes[k]);
    out += ": " + bit_ranges(reserved);
  }
  return out;
}

std::string header_text(const dbw::MessageDescriptor& d) {
  std::string out = "DLC " + integer(d.length) + ", ";
  out += d.direction == dbw::Direction::kCommand ? "command" : "report";
  out += d.period_ms == 0 ? ", sent on demand" : ", every " + integer(d.period_ms) + " ms";
  if (d.timeout_ms != 0) out += ", receiver timeout " + integer(d.timeout_ms) + " ms";
  return out + ".";
}

}  // namespace

std::string markdown_field_tables(const dbw::Platform& platform) {
  std::string out;
  for (std::size_t i = 0; i < platform.message_count; ++i) {
    const dbw::MessageSpec& m = *platform.messages[i];
    const dbw::MessageDescriptor& d = *m.descriptor;
    if (i > 0) out += "\n";
    out += "### " + hex(d.id, 3) + " " + d.name + "\n\n" + header_text(d) + "\n\n";
    out += "| Field | Bits | Type | Scale | Unit | Encode range | Notes |\n";
    out += "|---|---|---|---|---|---|---|\n";
    std::vector<const dbw::FieldSpec*> fields;
    for (const dbw::FieldSpec& f : m) fields.push_back(&f);
    std::stable_sort(fields.begin(), fields.end(), [](const dbw::FieldSpec* a, const dbw::FieldSpec* b) {
      return a->start != b->start ? a->start < b->start : std::string(a->dbc_name) < std::string(b->dbc_name);
    });
    for (const dbw::FieldSpec* f : fields) {
      const bool flag = f->kind == dbw::FieldKind::kFlag;
      out += "| " + std::string(f->dbc_name) + " | " + bits_text(f->start, f->len) + " | " + type_text(m, *f) +
             " | " + scale_text(f->scale) + " | " + f->unit + " | " +
             (flag ? std::string() : number(f->min_value()) + " .. " + number(f->max_value())) + " | " +
             f->notes + " |\n";
    }
    out += "\nReserved (Unimplemented) bits: " + reserved_text(m) + ".\n";
  }
  return out;
}

}  // namespace ulc::apps
