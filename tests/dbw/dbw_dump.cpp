// Helper for dbc_cross_check.py: decodes frames with the C++ codec and prints the result in a
// form the script parses. Not a user tool (ulc_decode is).
//
//   stdin:  one frame per line, "<hex id>#<hex data>" (data length = DLC)
//   stdout: "ok|<reserved hex>|NAME=value,NAME=value,..."  or  "err|<reason>|<field>|<reserved hex>"
//   --descriptors: one "id|name|length|period_ms|timeout_ms|direction" line per message instead.

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ulc/dbw/descriptors.hpp"
#include "ulc/dbw/signals.hpp"

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool parse(const char* line, ulc::CanFrame& f) {
  f = ulc::CanFrame{};
  char* end = nullptr;
  const unsigned long id = std::strtoul(line, &end, 16);
  if (end == line || *end != '#') return false;
  f.id = static_cast<std::uint32_t>(id);
  const char* p = end + 1;
  while (hex_digit(p[0]) >= 0 && hex_digit(p[1]) >= 0) {
    if (f.len == 8) return false;
    f.data[f.len++] = static_cast<std::uint8_t>(hex_digit(p[0]) * 16 + hex_digit(p[1]));
    p += 2;
  }
  return *p == '\n' || *p == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--descriptors") == 0) {
    for (const ulc::dbw::MessageDescriptor& d : ulc::dbw::kDescriptors) {
      std::printf("%" PRIu32 "|%s|%u|%u|%u|%s\n", d.id, d.name, unsigned{d.length}, unsigned{d.period_ms},
                  unsigned{d.timeout_ms}, d.direction == ulc::dbw::Direction::kCommand ? "command" : "report");
    }
    return 0;
  }
  char line[256];
  unsigned long n = 0;
  while (std::fgets(line, sizeof line, stdin) != nullptr) {
    ++n;
    ulc::CanFrame f;
    if (!parse(line, f)) {
      std::fprintf(stderr, "dbw_dump: line %lu: cannot parse '%s'\n", n, line);
      return 2;
    }
    const ulc::dbw::FrameSignals s = ulc::dbw::decode_signals(f);
    if (!s.status.ok()) {
      std::printf("err|%s|%s|%" PRIx64 "\n", ulc::dbw::to_string(s.status.error),
                  s.status.field != nullptr ? s.status.field : "", s.status.reserved_bits);
      continue;
    }
    std::printf("ok|%" PRIx64 "|", s.status.reserved_bits);
    for (const ulc::dbw::Signal& x : s) std::printf("%s%s=%.17g", &x == s.begin() ? "" : ",", x.name, x.value);
    std::printf("\n");
  }
  return 0;
}
