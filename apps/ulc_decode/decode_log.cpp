#include "apps/ulc_decode/decode_log.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <string>
#include <string_view>

namespace ulc::apps {

namespace {

/// Appends to a fixed buffer; drops what does not fit (the buffer is sized so nothing does).
class Line {
 public:
  explicit Line(char (&buf)[kMaxLine]) : buf_(buf) {}

  void put(char c) {
    if (n_ + 1 < kMaxLine) buf_[n_++] = c;
  }
  void put(std::string_view s) {
    for (char c : s) put(c);
  }
  void put(const char* s) { put(std::string_view(s)); }
  void number(double v) {
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);  // shortest round-trip form
    put(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  /// The exact shortest form when it is short (at most 10 characters: 0.0078125, 25598.4375,
  /// -0.1998848), otherwise 6 significant digits (a pedal fraction at 1/65535 per LSB).
  void readable(double v) {
    char tmp[32];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    if (r.ptr - tmp > 10) r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 6);
    put(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  void uint(std::uint64_t v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    put(std::string_view(tmp, static_cast<std::size_t>(r.ptr - tmp)));
  }
  void hex(std::uint64_t v, int digits) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    for (int i = digits - 1; i >= 0; --i) put(kDigits[(v >> (4 * i)) & 0xF]);
  }
  /// Seconds with microseconds, as candump writes them; exact from the integer nanoseconds.
  void seconds(std::int64_t t_ns) {
    uint(static_cast<std::uint64_t>(t_ns / 1'000'000'000));
    put('.');
    const auto us = static_cast<std::uint64_t>((t_ns % 1'000'000'000) / 1000);
    char tmp[7];
    for (int i = 5; i >= 0; --i) tmp[5 - i] = static_cast<char>('0' + (us / pow10(i)) % 10);
    put(std::string_view(tmp, 6));
  }
  void json_string(std::string_view s) {
    put('"');
    for (char c : s) {
      if (c == '"' || c == '\\') {
        put('\\');
        put(c);
      } else if (static_cast<unsigned char>(c) < 0x20) {
        put("\\u00");
        hex(static_cast<unsigned char>(c), 2);
      } else {
        put(c);
      }
    }
    put('"');
  }
  void pad_to(std::size_t column) {
    while (n_ < column) put(' ');
  }
  std::size_t finish() {
    buf_[n_] = '\0';
    return n_;
  }
  std::size_t size() const { return n_; }

 private:
  static constexpr std::uint64_t pow10(int i) {
    std::uint64_t p = 1;
    while (i-- > 0) p *= 10;
    return p;
  }
  char (&buf_)[kMaxLine];
  std::size_t n_ = 0;
};

void put_id(Line& l, const CanFrame& f) { l.hex(f.id, f.extended || f.error ? 8 : 3); }

/// "short length (4 of 8 bytes)", "undefined value in CMD_TYPE", ...
void put_reason(Line& l, const dbw::FrameSignals& s, const CanFrame& f) {
  l.put(dbw::to_string(s.status.error));
  switch (s.status.error) {
    case dbw::DecodeError::kShortLength:
      l.put(" (");
      l.uint(f.len);
      l.put(" of ");
      l.uint(s.descriptor->length);
      l.put(" bytes)");
      break;
    case dbw::DecodeError::kUndefinedValue:
    case dbw::DecodeError::kUnknownMux:
      l.put(" in ");
      l.put(s.status.field);
      break;
    case dbw::DecodeError::kReservedBitsSet:
      l.put(" (");
      l.put(s.status.field);
      l.put(": 0x");
      l.hex(s.status.reserved_bits, 16);
      l.put(")");
      break;
    default: break;
  }
}

bool printable(double v) { return v >= 0x20 && v < 0x7F; }

}  // namespace

std::size_t format_text(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  Line l(buf);
  const CanFrame& f = record.frame.frame;
  l.seconds(record.frame.t_ns);
  l.put(' ');
  l.put(record.iface);
  l.put(' ');
  put_id(l, f);
  l.put(' ');
  const std::size_t name_at = l.size();
  l.put(s.descriptor != nullptr ? s.descriptor->name : "?");
  l.pad_to(name_at + 19);  // the longest name, WheelPositionReport
  if (!s.status.ok()) {
    l.put(" ! ");
    put_reason(l, s, f);
    return l.finish();
  }
  // Values first ("NAME=value unit", two spaces apart); flags that are set collected in
  // brackets; runs of characters as one string.
  const dbw::Signal* first_value = s.begin();
  while (first_value != s.end() && first_value->flag) ++first_value;
  for (const dbw::Signal* x = s.begin(); x != s.end(); ++x) {
    if (x->flag) continue;
    l.put(x == first_value ? " " : "  ");
    if (std::strcmp(x->unit, "char") == 0) {
      const dbw::Signal* last = x;
      while (last + 1 != s.end() && std::strcmp((last + 1)->unit, "char") == 0) ++last;
      l.put(x->name);
      if (last != x) {
        l.put("..");
        l.put(last->name + std::strspn(last->name, "ABCDEFGHIJKLMNOPQRSTUVWXYZ"));
      }
      l.put("=\"");
      for (const dbw::Signal* c = x; c <= last; ++c) {
        if (printable(c->value)) {
          l.put(static_cast<char>(c->value));
        } else {
          l.put("\\x");
          l.hex(static_cast<std::uint64_t>(c->value), 2);
        }
      }
      l.put('"');
      x = last;
      continue;
    }
    l.put(x->name);
    l.put('=');
    if (x->label != nullptr) {
      l.put(x->label);
      continue;
    }
    if (x->note != nullptr && std::strcmp(x->note, "invalid") == 0) {
      l.put("invalid");
      continue;
    }
    l.readable(x->value);
    if (x->unit[0] != '\0') {
      l.put(' ');
      l.put(x->unit);
    }
    if (x->note != nullptr) {
      l.put(" (");
      l.put(x->note);
      l.put(')');
    }
  }
  bool any_flag = false;
  for (const dbw::Signal& x : s) {
    if (!x.flag || x.value == 0.0) continue;
    l.put(any_flag ? " " : "  [");
    l.put(x.name);
    any_flag = true;
  }
  if (any_flag) l.put(']');
  if (s.status.reserved_set()) {
    l.put("  reserved bits 0x");
    l.hex(s.status.reserved_bits, 16);
  }
  return l.finish();
}

std::size_t format_json(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  Line l(buf);
  const CanFrame& f = record.frame.frame;
  l.put("{\"t\": ");
  l.seconds(record.frame.t_ns);
  l.put(", \"iface\": ");
  l.json_string(record.iface);
  l.put(", \"id\": ");
  l.uint(f.id);
  l.put(", \"name\": ");
  if (s.descriptor != nullptr) {
    l.json_string(s.descriptor->name);
  } else {
    l.put("null");
  }
  if (!s.status.ok()) {
    char reason[kMaxLine];
    Line r(reason);
    put_reason(r, s, f);
    const std::size_t n = r.finish();
    l.put(", \"error\": ");
    l.json_string(std::string_view(reason, n));
    l.put('}');
    return l.finish();
  }
  l.put(", \"signals\": {");
  for (const dbw::Signal* x = s.begin(); x != s.end(); ++x) {
    if (x != s.begin()) l.put(", ");
    l.json_string(x->name);
    l.put(": ");
    l.number(x->value);
  }
  l.put("}}");
  return l.finish();
}

DecodeLogSummary decode_log(can_io::CandumpReader& reader, OutputFormat format, std::FILE* out, std::FILE* err) {
  DecodeLogSummary sum;
  can_io::CandumpRecord rec;
  char line[kMaxLine];
  for (;;) {
    const can_io::CandumpReader::Status st = reader.next(rec);
    if (st == can_io::CandumpReader::Status::end) break;
    if (st == can_io::CandumpReader::Status::read_failed) {
      std::fprintf(err, "ulc_decode: %s\n", reader.error_message().c_str());
      sum.read_failed = true;
      break;
    }
    if (st == can_io::CandumpReader::Status::malformed) {
      std::fflush(out);  // keep the report next to the frames around it on a terminal
      std::fprintf(err, "ulc_decode: malformed log line: %s\n", reader.error_message().c_str());
      continue;
    }
    ++sum.frames;
    const CanFrame& f = rec.frame.frame;
    const dbw::FrameSignals s = dbw::decode_signals(f);
    if (s.descriptor != nullptr) {
      const auto i = static_cast<std::size_t>(s.descriptor - dbw::kDescriptors.data());
      ++sum.frames_per_message[i];
      if (!s.status.ok()) ++sum.undecodable_per_message[i];
    } else {
      const std::uint64_t key = std::uint64_t{f.id} | (std::uint64_t{f.extended} << 32) | (std::uint64_t{f.error} << 33);
      ++sum.unknown_ids[key];
    }
    if (s.status.ok()) {
      ++sum.decoded;
      if (s.status.reserved_set()) ++sum.reserved_bits_frames;
      if (f.id == dbw::id::kLicense) {
        dbw::License page;
        if (dbw::decode(f, page).ok()) dbw::add_page(sum.license, page);
      }
    } else {
      ++sum.rejected_by_reason[static_cast<std::size_t>(s.status.error)];
    }
    if (format == OutputFormat::kNone) continue;
    const std::size_t n = format == OutputFormat::kJson ? format_json(rec, s, line) : format_text(rec, s, line);
    line[n] = '\n';
    if (std::fwrite(line, 1, n + 1, out) != n + 1 || std::ferror(out) != 0) {
      sum.write_failed = true;
      sum.write_errno = errno;
      break;
    }
  }
  sum.lines = reader.lines_read();
  sum.ignored_lines = reader.lines_ignored();
  sum.malformed_lines = reader.lines_malformed();
  return sum;
}

std::string escaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f && c != '\\') {
      out += c;
    } else {
      static constexpr char kDigits[] = "0123456789ABCDEF";
      out += "\\x";
      out += kDigits[u >> 4];
      out += kDigits[u & 0xF];
    }
  }
  return out;
}

void print_summary(const DecodeLogSummary& s, std::FILE* err) {
  std::fprintf(err, "ulc_decode: %llu frames from %llu lines (%llu decoded, %llu undecodable; %llu lines ignored, %llu malformed)\n",
               static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.lines),
               static_cast<unsigned long long>(s.decoded), static_cast<unsigned long long>(s.frames - s.decoded),
               static_cast<unsigned long long>(s.ignored_lines), static_cast<unsigned long long>(s.malformed_lines));
  std::fprintf(err, "  %-8s %-20s %8s %12s\n", "id", "message", "frames", "undecodable");
  for (std::size_t i = 0; i < dbw::kDescriptors.size(); ++i) {
    if (s.frames_per_message[i] == 0) continue;
    std::fprintf(err, "  %03X      %-20s %8llu %12llu\n", static_cast<unsigned>(dbw::kDescriptors[i].id),
                 dbw::kDescriptors[i].name, static_cast<unsigned long long>(s.frames_per_message[i]),
                 static_cast<unsigned long long>(s.undecodable_per_message[i]));
  }
  for (const auto& [key, count] : s.unknown_ids) {
    const bool extended = (key >> 32) & 1u;
    const bool error = (key >> 33) & 1u;
    const auto id = static_cast<unsigned>(key & 0xFFFFFFFFu);
    const char* what = error ? "(error frame)" : extended ? "(extended, unknown)" : "(unknown)";
    std::fprintf(err, extended || error ? "  %08X %-20s %8llu %12llu\n" : "  %03X      %-20s %8llu %12llu\n", id, what,
                 static_cast<unsigned long long>(count), static_cast<unsigned long long>(count));
  }
  bool any = false;
  for (std::size_t r = 1; r < kDecodeErrorCount; ++r) {
    if (s.rejected_by_reason[r] == 0) continue;
    std::fprintf(err, "%s%s %llu", any ? ", " : "  undecodable: ", dbw::to_string(static_cast<dbw::DecodeError>(r)),
                 static_cast<unsigned long long>(s.rejected_by_reason[r]));
    any = true;
  }
  if (any) std::fprintf(err, "\n");
  if (s.reserved_bits_frames != 0) {
    std::fprintf(err, "  reserved bits set in %llu decoded frames (accepted, see docs/protocol.md)\n",
                 static_cast<unsigned long long>(s.reserved_bits_frames));
  }
  const dbw::LicenseAssembler& a = s.license;
  if (a.pages_seen != 0) {
    std::fprintf(err, "  license:");
    if (dbw::vin_complete(a)) {
      std::fprintf(err, " VIN %s", escaped(dbw::vin(a)).c_str());
    } else {
      std::fprintf(err, " VIN incomplete");
    }
    if (dbw::date_complete(a)) {
      std::fprintf(err, ", build date %s", escaped(dbw::build_date(a)).c_str());
    } else {
      std::fprintf(err, ", build date incomplete");
    }
    if (dbw::mac_complete(a)) {
      std::fprintf(err, ", MAC %02X:%02X:%02X:%02X:%02X:%02X\n", a.mac[0], a.mac[1], a.mac[2], a.mac[3], a.mac[4], a.mac[5]);
    } else {
      std::fprintf(err, ", MAC incomplete\n");
    }
  }
}

}  // namespace ulc::apps
