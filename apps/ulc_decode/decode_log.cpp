#include "apps/ulc_decode/decode_log.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>


namespace ulc::apps {

namespace {

/// "00" "01" .. "99": two decimal digits per lookup.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (std::size_t i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

constexpr std::array<std::uint64_t, 20> kPow10 = [] {
  std::array<std::uint64_t, 20> t{};
  std::uint64_t p = 1;
  for (auto& x : t) {
    x = p;
    p *= 10;
  }
  return t;
}();

/// The number of decimal digits of v (1..20), from its bit length (1233 / 4096 ~ log10 2).
inline int decimal_length(std::uint64_t v) {
  const std::uint64_t w = v | 1;  // the same length; 0 has one digit
  const int t = ((64 - __builtin_clzll(w)) * 1233) >> 12;  // the length, or one more
  return t + (w >= kPow10[static_cast<std::size_t>(t)] ? 1 : 0);
}

/// Writes the n = decimal_length(v) digits of v at d, two per step from the end.
inline void put_digits(std::uint64_t v, char* d, int n) {
  char* p = d + n;
  while (v >= 100) {
    const std::uint64_t r = v % 100;
    v /= 100;
    p -= 2;
    std::memcpy(p, &kDigitPairs[2 * r], 2);
  }
  if (v >= 10) {
    std::memcpy(p - 2, &kDigitPairs[2 * v], 2);
  } else {
    p[-1] = static_cast<char>('0' + v);
  }
}

/// Writes |v| in decimal; returns the number of digits written into d (at most 20).
inline int digits_of(std::uint64_t v, char (&d)[20]) {
  const int n = decimal_length(v);
  put_digits(v, d, n);
  return n;
}

/// put_decimal for 0.001 <= v / 10^k < 100000, where the fixed form is never longer than the
/// scientific one: the integer part, then the k fraction digits without their trailing zeros.
char* put_fixed_decimal(char* p, std::uint64_t v, int k) {
  const std::uint64_t ip = v / kPow10[static_cast<std::size_t>(k)];
  std::uint64_t fp = v % kPow10[static_cast<std::size_t>(k)];
  const int il = decimal_length(ip);
  put_digits(ip, p, il);
  p += il;
  if (fp == 0) return p;
  while (fp % 10 == 0) {  // trailing zeros of the fraction are not printed
    fp /= 10;
    --k;
  }
  *p++ = '.';
  const int fl = decimal_length(fp);
  for (int i = fl; i < k; ++i) *p++ = '0';
  put_digits(fp, p, fl);
  return p + fl;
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
  if (k >= 0 && k < 17) {
    const std::uint64_t unit = kPow10[static_cast<std::size_t>(k)];
    if (v / unit < 100000 && (k < 3 || v >= kPow10[static_cast<std::size_t>(k) - 3])) {
      if (neg) *p++ = '-';
      return put_fixed_decimal(p, v, k);
    }
  }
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

// Lines are written through a bare cursor (p = put(p, ...)) that stays in a register. Room is
// checked once per piece (the header, one signal, one flag, the reason) against kPieceRoom
// instead of at every byte: every piece is bounded by construction (names at most kMaxName
// characters, units kMaxUnit, labels and notes kMaxWord, numbers 32: "  NAME=value unit (note)"
// is 2 + 40 + 1 + 64 + 1 + 16 + 2 + 64 + 1 = 191), and a line that would pass kMaxLine ends at
// the last piece that fits. No name, unit, label or note of the protocol comes near the bounds.
constexpr std::size_t kPieceRoom = 192;
constexpr std::size_t kMaxName = 40;
constexpr std::size_t kMaxUnit = 16;
constexpr std::size_t kMaxWord = 64;
static_assert(2 + kMaxName + 1 + kMaxWord + 1 + kMaxUnit + 2 + kMaxWord + 1 <= kPieceRoom, "a signal fits a piece");
static_assert(2 + 2 * kMaxName + 4 + 4 * dbw::kMaxSignals + 1 <= kPieceRoom, "a run of characters fits a piece");


/// Copies len bytes (at most kPieceRoom) to p; short ones, names and units, as two overlapping
/// word copies instead of a call.
inline char* put(char* p, const char* s, std::size_t len) {
  if (len >= 8 && len <= 16) {
    std::memcpy(p, s, 8);
    std::memcpy(p + len - 8, s + len - 8, 8);
  } else if (len >= 4 && len < 8) {
    std::memcpy(p, s, 4);
    std::memcpy(p + len - 4, s + len - 4, 4);
  } else if (len > 0 && len < 4) {
    p[0] = s[0];
    p[len / 2] = s[len / 2];
    p[len - 1] = s[len - 1];
  } else if (len != 0) {
    std::memcpy(p, s, len);
  }
  return p + len;
}
inline char* put(char* p, std::string_view s) { return put(p, s.data(), s.size()); }
/// A literal, its length known when compiling.
template <std::size_t N>
inline char* put_lit(char* p, const char (&s)[N]) {
  std::memcpy(p, s, N - 1);
  return p + N - 1;
}
/// A string of unknown length, at most `room` bytes of it.
inline char* put_cstr(char* p, const char* s, std::size_t room = kPieceRoom) {
  return put(p, s, std::min(std::strlen(s), room));
}

inline char* put_uint(char* p, std::uint64_t v) {
  const int n = decimal_length(v);
  put_digits(v, p, n);
  return p + n;
}

inline char* put_hex(char* p, std::uint64_t v, int digits) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  for (int i = digits - 1; i >= 0; --i) *p++ = kDigits[(v >> (4 * i)) & 0xF];
  return p;
}

/// Seconds with microseconds, as candump writes them; exact from the integer nanoseconds.
inline char* put_seconds(char* p, std::int64_t t_ns) {
  p = put_uint(p, static_cast<std::uint64_t>(t_ns / 1'000'000'000));
  const auto us = static_cast<std::uint64_t>((t_ns % 1'000'000'000) / 1000);
  *p = '.';
  std::memcpy(p + 1, &kDigitPairs[2 * (us / 10000)], 2);
  std::memcpy(p + 3, &kDigitPairs[2 * (us / 100 % 100)], 2);
  std::memcpy(p + 5, &kDigitPairs[2 * (us % 100)], 2);
  return p + 7;
}

}  // namespace

char* put_general6(char* p, std::int64_t n, std::int64_t den) {
  if (n == 0) {
    *p = '0';
    return p + 1;
  }
  constexpr std::uint64_t kExact = std::uint64_t{1} << 53;  // n and den convert to double exactly
  const std::uint64_t big = n < 0 ? 0 - static_cast<std::uint64_t>(n) : static_cast<std::uint64_t>(n);
  if (den <= 0 || big >= kExact || static_cast<std::uint64_t>(den) >= kExact) return nullptr;
  const auto d0 = static_cast<std::uint64_t>(den);
  // q = round(|n| / den * 10^(5 - e)) with 10^5 <= q < 10^6: e is the decimal exponent.
  int e = decimal_length(big) - decimal_length(d0);
  std::uint64_t q = 0;
  std::uint64_t r = 0;
  std::uint64_t d = 0;
  for (int tries = 0;; ++tries) {
    const int s = 5 - e;
    if (s < -19 || s > 19 || tries == 3) return nullptr;
    const std::uint64_t scale = kPow10[static_cast<std::size_t>(s < 0 ? -s : s)];
    std::uint64_t num = big;
    d = d0;
    if (s >= 0) {
      if (big > (std::uint64_t{1} << 62) / scale) return nullptr;
      num = big * scale;
    } else {
      if (d0 > (std::uint64_t{1} << 62) / scale) return nullptr;
      d = d0 * scale;
    }
    q = num / d;
    r = num % d;
    if (q >= 1'000'000) {
      ++e;
    } else if (q < 100'000) {
      --e;
    } else {
      break;
    }
  }
  // Round to nearest. The double to_chars sees is within 3 ulp of |n| / den: 3.4e-10 of a
  // unit of q. Nearer than that to a tie (2r = d) the double's side is unknown: give up.
  const std::uint64_t two_r = 2 * r;
  const std::uint64_t off = two_r > d ? two_r - d : d - two_r;
  if (off <= (d >> 28)) return nullptr;
  if (two_r > d && ++q == 1'000'000) {
    q = 100'000;
    ++e;
  }
  char digits[6];
  put_digits(q, digits, 6);
  int nd = 6;
  while (nd > 1 && digits[nd - 1] == '0') --nd;
  if (n < 0) *p++ = '-';
  if (e < -4 || e >= 6) {  // %g: scientific below 1e-4 and from 1e6 (precision 6)
    *p++ = digits[0];
    if (nd > 1) {
      *p++ = '.';
      p = put(p, digits + 1, static_cast<std::size_t>(nd) - 1);
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int ae = e < 0 ? -e : e;
    if (ae >= 100) *p++ = static_cast<char>('0' + ae / 100);
    std::memcpy(p, &kDigitPairs[2 * static_cast<std::size_t>(ae % 100)], 2);
    return p + 2;
  }
  if (e >= 0) {
    p = put(p, digits, static_cast<std::size_t>(e) + 1);
    if (nd > e + 1) {
      *p++ = '.';
      p = put(p, digits + e + 1, static_cast<std::size_t>(nd) - static_cast<std::size_t>(e) - 1);
    }
    return p;
  }
  *p++ = '0';
  *p++ = '.';
  for (int i = 0; i < -e - 1; ++i) *p++ = '0';
  return put(p, digits, static_cast<std::size_t>(nd));
}

namespace {

/// The shortest round-trip form of a signal's value (what std::to_chars(double) writes),
/// made from the raw integer when the field's scale is decimal.
char* put_number(char* p, const dbw::Signal& x) {
  if (const dbw::FieldSpec* f = x.field; f != nullptr && !(x.special && f->special == dbw::Special::kNoLimit)) {
    if (f->kind != dbw::FieldKind::kValue) return put_decimal(p, x.raw, 0);
    if (f->decimal_digits >= 0) return put_decimal(p, x.raw * f->decimal_mult, f->decimal_digits);
  }
  return std::to_chars(p, p + 32, x.value).ptr;
}

/// The exact shortest form when it is short (at most 10 characters: 0.0078125, 25598.4375,
/// -0.1998848), otherwise 6 significant digits (a pedal fraction at 1/65535 per LSB, whose
/// shortest form is short only at k/5, where 6 digits give the same text).
char* put_readable(char* p, const dbw::Signal& x) {
  const dbw::FieldSpec* f = x.field;
  const bool decimal = f != nullptr && (f->kind != dbw::FieldKind::kValue || f->decimal_digits >= 0) &&
                       !(x.special && f->special == dbw::Special::kNoLimit);
  if (decimal || x.special) {
    char* const end = put_number(p, x);
    if (end - p <= 10) return end;
  }
  if (f != nullptr && !x.special) {  // the value is raw * num / den exactly: no double needed
    const bool scaled = f->kind == dbw::FieldKind::kValue;
    if (char* const end = put_general6(p, scaled ? x.raw * f->scale.num : x.raw, scaled ? f->scale.den : 1)) return end;
  }
  return std::to_chars(p, p + 32, x.value, std::chars_format::general, 6).ptr;
}

inline char* put_json_string(char* p, std::string_view s) {
  *p++ = '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      *p++ = '\\';
      *p++ = c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      p = put_lit(p, "\\u00");
      p = put_hex(p, static_cast<unsigned char>(c), 2);
    } else {
      *p++ = c;
    }
  }
  *p++ = '"';
  return p;
}

inline char* put_id(char* p, const CanFrame& f) { return put_hex(p, f.id, f.extended || f.error ? 8 : 3); }

/// "short length (4 of 8 bytes)", "undefined value in CMD_TYPE", ... (at most kPieceRoom).
char* put_reason(char* p, const dbw::FrameSignals& s, const CanFrame& f) {
  p = put_cstr(p, dbw::to_string(s.status.error), 64);
  switch (s.status.error) {
    case dbw::DecodeError::kShortLength:
      p = put_lit(p, " (");
      p = put_uint(p, f.len);
      p = put_lit(p, " of ");
      p = put_uint(p, s.descriptor->length);
      p = put_lit(p, " bytes)");
      break;
    case dbw::DecodeError::kUndefinedValue:
    case dbw::DecodeError::kUnknownMux:
      p = put_lit(p, " in ");
      p = put_cstr(p, s.status.field, 64);
      break;
    case dbw::DecodeError::kReservedBitsSet:
      p = put_lit(p, " (");
      p = put_cstr(p, s.status.field, 64);
      p = put_lit(p, ": 0x");
      p = put_hex(p, s.status.reserved_bits, 16);
      p = put_lit(p, ")");
      break;
    default: break;
  }
  return p;
}

/// The header both forms share the room of: time, interface (<= 15), id, name; < kPieceRoom.
static_assert(20 + 1 + 15 + 1 + 8 + 1 + kMaxName + 3 < kPieceRoom, "the header fits one piece");

}  // namespace

std::size_t format_text(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  char* p = buf;
  const char* const limit = buf + kMaxLine - 1 - kPieceRoom;  // a piece may start before limit
  const CanFrame& f = record.frame.frame;
  p = put_seconds(p, record.frame.t_ns);
  *p++ = ' ';
  p = put(p, record.iface.substr(0, 15));
  *p++ = ' ';
  p = put_id(p, f);
  *p++ = ' ';
  char* const name_at = p;
  p = s.descriptor != nullptr ? put_cstr(p, s.descriptor->name, kMaxName) : put_lit(p, "?");
  if (p < name_at + 19) {  // names padded to the longest, WheelPositionReport
    std::memset(p, ' ', static_cast<std::size_t>(name_at + 19 - p));
    p = name_at + 19;
  }
  if (!s.status.ok()) {
    p = put_lit(p, " ! ");
    p = put_reason(p, s, f);
    *p = '\0';
    return static_cast<std::size_t>(p - buf);
  }
  // Values first ("NAME=value unit", two spaces apart); flags that are set collected in
  // brackets; runs of characters as one string.
  const dbw::Signal* first_value = s.begin();
  while (first_value != s.end() && first_value->flag) ++first_value;
  for (const dbw::Signal* x = s.begin(); x != s.end() && p < limit; ++x) {
    if (x->flag) continue;
    p = x == first_value ? put_lit(p, " ") : put_lit(p, "  ");
    if (x->kind == dbw::FieldKind::kChar) {
      const dbw::Signal* last = x;
      while (last + 1 != s.end() && (last + 1)->kind == dbw::FieldKind::kChar) ++last;
      p = put(p, x->name, std::min<std::size_t>(x->field->name_len, kMaxName));
      if (last != x) {
        p = put_lit(p, "..");
        const std::size_t prefix = std::strspn(last->name, "ABCDEFGHIJKLMNOPQRSTUVWXYZ");
        p = put(p, last->name + prefix, std::min<std::size_t>(last->field->name_len - prefix, kMaxName));
      }
      p = put_lit(p, "=\"");
      for (const dbw::Signal* c = x; c <= last; ++c) {
        if (c->raw >= 0x20 && c->raw < 0x7F) {
          *p++ = static_cast<char>(c->raw);
        } else {
          p = put_lit(p, "\\x");
          p = put_hex(p, static_cast<std::uint64_t>(c->raw), 2);
        }
      }
      *p++ = '"';
      x = last;
      continue;
    }
    p = put(p, x->name, std::min<std::size_t>(x->field->name_len, kMaxName));
    *p++ = '=';
    if (x->label != nullptr) {
      p = put_cstr(p, x->label, kMaxWord);
      continue;
    }
    if (x->special && x->field->special == dbw::Special::kInvalid) {
      p = put_cstr(p, x->note, kMaxWord);
      continue;
    }
    p = put_readable(p, *x);
    if (x->kind == dbw::FieldKind::kValue && x->field->unit_len != 0) {
      *p++ = ' ';
      p = put(p, x->field->unit, std::min<std::size_t>(x->field->unit_len, kMaxUnit));
    }
    if (x->note != nullptr) {
      p = put_lit(p, " (");
      p = put_cstr(p, x->note, kMaxWord);
      *p++ = ')';
    }
  }
  bool any_flag = false;
  for (const dbw::Signal& x : s) {
    if (!x.flag || x.raw == 0 || p >= limit) continue;
    p = any_flag ? put_lit(p, " ") : put_lit(p, "  [");
    p = put(p, x.name, std::min<std::size_t>(x.field->name_len, kMaxName));
    any_flag = true;
  }
  if (any_flag) *p++ = ']';
  if (s.status.reserved_set() && p < limit) {
    p = put_lit(p, "  reserved bits 0x");
    p = put_hex(p, s.status.reserved_bits, 16);
  }
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
}

std::size_t format_json(const can_io::CandumpRecord& record, const dbw::FrameSignals& s, char (&buf)[kMaxLine]) {
  char* p = buf;
  const char* const limit = buf + kMaxLine - 1 - kPieceRoom;
  const CanFrame& f = record.frame.frame;
  p = put_lit(p, "{\"t\": ");
  p = put_seconds(p, record.frame.t_ns);
  p = put_lit(p, ", \"iface\": ");
  p = put_json_string(p, record.iface.substr(0, 15));
  p = put_lit(p, ", \"id\": ");
  p = put_uint(p, f.id);
  p = put_lit(p, ", \"name\": ");
  p = s.descriptor != nullptr ? put_json_string(p, std::string_view(s.descriptor->name).substr(0, kMaxName)) : put_lit(p, "null");
  if (!s.status.ok()) {
    char reason[kPieceRoom];
    const auto n = static_cast<std::size_t>(put_reason(reason, s, f) - reason);
    p = put_lit(p, ", \"error\": ");
    p = put_json_string(p, std::string_view(reason, n).substr(0, (kMaxLine - 1 - static_cast<std::size_t>(p - buf) - 2) / 6));
    p = put_lit(p, "}");
    *p = '\0';
    return static_cast<std::size_t>(p - buf);
  }
  p = put_lit(p, ", \"signals\": {");
  for (const dbw::Signal* x = s.begin(); x != s.end() && p < limit; ++x) {
    if (x != s.begin()) p = put_lit(p, ", ");
    *p++ = '"';
    p = put(p, x->name, std::min<std::size_t>(x->field->name_len, kMaxName));
    p = put_lit(p, "\": ");
    p = put_number(p, *x);
  }
  p = put_lit(p, "}}");
  *p = '\0';
  return static_cast<std::size_t>(p - buf);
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

bool print_summary(const DecodeLogSummary& s, std::FILE* err) {
  bool ok = true;  // every write checked: a summary that cannot be written is reported
  ok = std::fprintf(err, "ulc_decode: %llu frames from %llu lines (%llu decoded, %llu undecodable; %llu lines ignored, %llu malformed)\n",
               static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.lines),
               static_cast<unsigned long long>(s.decoded), static_cast<unsigned long long>(s.frames - s.decoded),
               static_cast<unsigned long long>(s.ignored_lines), static_cast<unsigned long long>(s.malformed_lines)) >= 0 && ok;
  ok = std::fprintf(err, "  %-8s %-20s %8s %12s\n", "id", "message", "frames", "undecodable") >= 0 && ok;
  for (std::size_t i = 0; i < dbw::kDescriptors.size(); ++i) {
    if (s.frames_per_message[i] == 0) continue;
    ok = std::fprintf(err, "  %03X      %-20s %8llu %12llu\n", static_cast<unsigned>(dbw::kDescriptors[i].id),
                 dbw::kDescriptors[i].name, static_cast<unsigned long long>(s.frames_per_message[i]),
                 static_cast<unsigned long long>(s.undecodable_per_message[i])) >= 0 && ok;
  }
  for (const auto& [key, count] : s.unknown_ids) {
    const bool extended = (key >> 32) & 1u;
    const bool error = (key >> 33) & 1u;
    const auto id = static_cast<unsigned>(key & 0xFFFFFFFFu);
    const char* what = error ? "(error frame)" : extended ? "(extended, unknown)" : "(unknown)";
    ok = std::fprintf(err, extended || error ? "  %08X %-20s %8llu %12llu\n" : "  %03X      %-20s %8llu %12llu\n", id, what,
                 static_cast<unsigned long long>(count), static_cast<unsigned long long>(count)) >= 0 && ok;
  }
  bool any = false;
  for (std::size_t r = 1; r < kDecodeErrorCount; ++r) {
    if (s.rejected_by_reason[r] == 0) continue;
    ok = std::fprintf(err, "%s%s %llu", any ? ", " : "  undecodable: ", dbw::to_string(static_cast<dbw::DecodeError>(r)),
                 static_cast<unsigned long long>(s.rejected_by_reason[r])) >= 0 && ok;
    any = true;
  }
  if (any) ok = std::fprintf(err, "\n") >= 0 && ok;
  if (s.reserved_bits_frames != 0) {
    ok = std::fprintf(err, "  reserved bits set in %llu decoded frames (accepted, see docs/protocol.md)\n",
                 static_cast<unsigned long long>(s.reserved_bits_frames)) >= 0 && ok;
  }
  const dbw::LicenseAssembler& a = s.license;
  if (a.pages_seen != 0) {
    ok = std::fprintf(err, "  license:") >= 0 && ok;
    if (dbw::vin_complete(a)) {
      ok = std::fprintf(err, " VIN %s", escaped(dbw::vin(a)).c_str()) >= 0 && ok;
    } else {
      ok = std::fprintf(err, " VIN incomplete") >= 0 && ok;
    }
    if (dbw::date_complete(a)) {
      ok = std::fprintf(err, ", build date %s", escaped(dbw::build_date(a)).c_str()) >= 0 && ok;
    } else {
      ok = std::fprintf(err, ", build date incomplete") >= 0 && ok;
    }
    if (dbw::mac_complete(a)) {
      ok = std::fprintf(err, ", MAC %02X:%02X:%02X:%02X:%02X:%02X\n", a.mac[0], a.mac[1], a.mac[2], a.mac[3], a.mac[4], a.mac[5]) >= 0 && ok;
    } else {
      ok = std::fprintf(err, ", MAC incomplete\n") >= 0 && ok;
    }
  }
  return std::fflush(err) == 0 && ok;
}

}  // namespace ulc::apps
