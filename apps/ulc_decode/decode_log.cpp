#include "apps/ulc_decode/decode_log.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace ulc::apps {

namespace {

/// Writes |v| in decimal; returns the number of digits written into d (at most 20).
inline int digits_of(std::uint64_t v, char (&d)[20]) {
  char tmp[20];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  for (int i = 0; i < n; ++i) d[i] = tmp[n - 1 - i];
  return n;
}

/// The exact decimal scaled / 10^k in the form std::to_chars(double) writes for the double
/// nearest it: the shortest round-trip digits (the exact ones: at most 15 significant), fixed
/// or scientific, whichever is shorter (fixed on a tie). Returns the end.
char* put_decimal(char* p, std::int64_t scaled, int k) {
  if (scaled == 0) {
    *p++ = '0';
    return p;
  }
  const bool neg = scaled < 0;
  const std::uint64_t v = neg ? 0 - static_cast<std::uint64_t>(scaled) : static_cast<std::uint64_t>(scaled);
  char d[20];
  const int nd = digits_of(v, d);
  int ns = nd;  // significant digits: trailing zeros dropped
  while (ns > 1 && d[ns - 1] == '0') --ns;
  const int e = nd - 1 - k;  // decimal exponent of the first digit
  const int fixed_len = e >= 0 ? (e + 1) + (ns > e + 1 ? 1 + ns - (e + 1) : 0) : 2 + (-e - 1) + ns;
  const int ae = e < 0 ? -e : e;
  const int exp_digits = ae >= 100 ? 3 : 2;
  const int sci_len = ns + (ns > 1 ? 1 : 0) + 2 + exp_digits;
  if (neg) *p++ = '-';
  if (sci_len < fixed_len) {
    *p++ = d[0];
    if (ns > 1) {
      *p++ = '.';
      for (int i = 1; i < ns; ++i) *p++ = d[i];
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    if (exp_digits == 3) *p++ = static_cast<char>('0' + ae / 100);
    *p++ = static_cast<char>('0' + (ae / 10) % 10);
    *p++ = static_cast<char>('0' + ae % 10);
    return p;
  }
  if (e >= 0) {
    for (int i = 0; i <= e; ++i) *p++ = d[i];
    if (ns > e + 1) {
      *p++ = '.';
      for (int i = e + 1; i < ns; ++i) *p++ = d[i];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -e - 1; ++i) *p++ = '0';
    for (int i = 0; i < ns; ++i) *p++ = d[i];
  }
  return p;
}

/// Appends to a fixed buffer; drops what does not fit (the buffer is sized so nothing does).
class Line {
 public:
  explicit Line(char (&buf)[kMaxLine]) : buf_(buf) {}

  void put(char c) {
    if (n_ + 1 < kMaxLine) buf_[n_++] = c;
  }
  void put(const char* s, std::size_t len) {
    if (n_ + len < kMaxLine) {
      std::memcpy(buf_ + n_, s, len);
      n_ += len;
    }
  }
  void put(std::string_view s) { put(s.data(), s.size()); }
  void put(const char* s) { put(std::string_view(s)); }
  /// The shortest round-trip form of a signal's value (what std::to_chars(double) writes),
  /// made from the raw integer when the field's scale is decimal.
  void number(const dbw::Signal& x) {
    if (n_ + 32 >= kMaxLine) return;
    char* const begin = buf_ + n_;
    char* end = nullptr;
    if (const dbw::FieldSpec* f = x.field; f != nullptr && !(x.special && f->special == dbw::Special::kNoLimit)) {
      if (f->kind != dbw::FieldKind::kValue) {
        end = put_decimal(begin, x.raw, 0);
      } else if (f->decimal_digits >= 0) {
        end = put_decimal(begin, x.raw * f->decimal_mult, f->decimal_digits);
      }
    }
    if (end == nullptr) end = std::to_chars(begin, begin + 32, x.value).ptr;
    n_ += static_cast<std::size_t>(end - begin);
  }
  /// The exact shortest form when it is short (at most 10 characters: 0.0078125, 25598.4375,
  /// -0.1998848), otherwise 6 significant digits (a pedal fraction at 1/65535 per LSB, whose
  /// shortest form is short only at k/5, where 6 digits give the same text).
  void readable(const dbw::Signal& x) {
    if (n_ + 32 >= kMaxLine) return;
    const std::size_t at = n_;
    const dbw::FieldSpec* f = x.field;
    const bool decimal = f != nullptr && (f->kind != dbw::FieldKind::kValue || f->decimal_digits >= 0) &&
                         !(x.special && f->special == dbw::Special::kNoLimit);
    if (decimal || x.special) {
      number(x);
      if (n_ - at <= 10) return;
      n_ = at;
    }
    char* const begin = buf_ + n_;
    n_ += static_cast<std::size_t>(std::to_chars(begin, begin + 32, x.value, std::chars_format::general, 6).ptr - begin);
  }
  void uint(std::uint64_t v) {
    char d[20];
    put(d, static_cast<std::size_t>(digits_of(v, d)));
  }
  void hex(std::uint64_t v, int digits) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    for (int i = digits - 1; i >= 0; --i) put(kDigits[(v >> (4 * i)) & 0xF]);
  }
  /// Seconds with microseconds, as candump writes them; exact from the integer nanoseconds.
  void seconds(std::int64_t t_ns) {
    uint(static_cast<std::uint64_t>(t_ns / 1'000'000'000));
    const auto us = static_cast<std::uint64_t>((t_ns % 1'000'000'000) / 1000);
    char tmp[7];
    tmp[0] = '.';
    std::uint64_t u = us;
    for (int i = 6; i >= 1; --i) {
      tmp[i] = static_cast<char>('0' + u % 10);
      u /= 10;
    }
    put(tmp, 7);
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
    l.put(x == first_value ? " " : "  ", x == first_value ? 1 : 2);
    if (x->kind == dbw::FieldKind::kChar) {
      const dbw::Signal* last = x;
      while (last + 1 != s.end() && (last + 1)->kind == dbw::FieldKind::kChar) ++last;
      l.put(x->name, x->field->name_len);
      if (last != x) {
        l.put("..", 2);
        l.put(last->name + std::strspn(last->name, "ABCDEFGHIJKLMNOPQRSTUVWXYZ"));
      }
      l.put("=\"", 2);
      for (const dbw::Signal* c = x; c <= last; ++c) {
        if (c->raw >= 0x20 && c->raw < 0x7F) {
          l.put(static_cast<char>(c->raw));
        } else {
          l.put("\\x", 2);
          l.hex(static_cast<std::uint64_t>(c->raw), 2);
        }
      }
      l.put('"');
      x = last;
      continue;
    }
    l.put(x->name, x->field->name_len);
    l.put('=');
    if (x->label != nullptr) {
      l.put(x->label);
      continue;
    }
    if (x->special && x->field->special == dbw::Special::kInvalid) {
      l.put(x->note);
      continue;
    }
    l.readable(*x);
    if (x->kind == dbw::FieldKind::kValue && x->field->unit_len != 0) {
      l.put(' ');
      l.put(x->field->unit, x->field->unit_len);
    }
    if (x->note != nullptr) {
      l.put(" (", 2);
      l.put(x->note);
      l.put(')');
    }
  }
  bool any_flag = false;
  for (const dbw::Signal& x : s) {
    if (!x.flag || x.raw == 0) continue;
    l.put(any_flag ? " " : "  [", any_flag ? 1 : 3);
    l.put(x.name, x.field->name_len);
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
    l.put('"');
    l.put(x->name, x->field->name_len);
    l.put("\": ", 3);
    l.number(*x);
  }
  l.put("}}");
  return l.finish();
}

namespace {

/// Collects output lines and hands them to the stream in large blocks, so a frame costs one
/// memcpy instead of a stdio call. Remembers the first failed write.
class OutputBuffer {
 public:
  explicit OutputBuffer(std::FILE* out) : out_(out) {}
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  /// Room for one more line of at most kMaxLine characters and its newline.
  char* line() { return data_.data() + used_; }
  /// Keeps the n characters written at line(); false once writing has failed.
  bool commit(std::size_t n) {
    used_ += n;
    return used_ + kMaxLine + 1 <= data_.size() || flush();
  }
  bool flush() {
    if (used_ != 0 && !failed_) {
      errno = 0;
      if (std::fwrite(data_.data(), 1, used_, out_) != used_ || std::ferror(out_) != 0) {
        failed_ = true;
        errno_ = errno;
      }
    }
    used_ = 0;
    return !failed_;
  }
  bool failed() const { return failed_; }
  int error() const { return errno_; }

 private:
  std::FILE* out_;
  std::array<char, std::size_t{256} * 1024> data_{};
  std::size_t used_ = 0;
  bool failed_ = false;
  int errno_ = 0;
};

}  // namespace

DecodeLogSummary decode_log(can_io::CandumpReader& reader, OutputFormat format, std::FILE* out, std::FILE* err) {
  DecodeLogSummary sum;
  can_io::CandumpRecord rec;
  // Large: on the heap, once per run (the frame loop itself allocates nothing).
  const auto buffer = std::make_unique<OutputBuffer>(out);
  dbw::FrameSignals s;
  for (;;) {
    const can_io::CandumpReader::Status st = reader.next(rec);
    if (st == can_io::CandumpReader::Status::end) break;
    if (st == can_io::CandumpReader::Status::read_failed) {
      (void)std::fprintf(err, "ulc_decode: %s\n", reader.error_message().c_str());
      sum.read_failed = true;
      break;
    }
    if (st == can_io::CandumpReader::Status::malformed) {
      if (!buffer->flush()) break;  // keep the report next to the frames around it on a terminal
      (void)std::fflush(out);
      (void)std::fprintf(err, "ulc_decode: malformed log line: %s\n", reader.error_message().c_str());
      continue;
    }
    ++sum.frames;
    const CanFrame& f = rec.frame.frame;
    if (format == OutputFormat::kNone) {
      dbw::check_signals(f, s);  // the counts need the status only
    } else {
      dbw::decode_signals(f, s);
    }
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
    char (&line)[kMaxLine] = *reinterpret_cast<char(*)[kMaxLine]>(buffer->line());
    const std::size_t n = format == OutputFormat::kJson ? format_json(rec, s, line) : format_text(rec, s, line);
    line[n] = '\n';
    if (!buffer->commit(n + 1)) break;
  }
  if (!buffer->flush() || buffer->failed()) {
    sum.write_failed = true;
    sum.write_errno = buffer->error();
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
