// Fuzzes the candump parser. The input is a log: CandumpReader reads it line by line (every
// line a frame, ignored or malformed; the counters add up) and parse_candump_line reads the
// whole input as one line. Every frame it yields is one the wire can carry (check_frame) and
// survives the round trip: format_candump_line writes it back, and the written line parses to
// the same frame, interface and direction (negative times aside, which candump cannot write).
// A second reader takes the frames in runs (next_frames, then next() for the lines between):
// the same frames and statuses in the same order, and the same counts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "can_io/candump.hpp"
#include "can_io/frame_check.hpp"

namespace {

using namespace ulc;
using namespace ulc::can_io;

void require(bool cond, const char* what) {
  if (!cond) {
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
  }
}

void check_record(const CandumpRecord& rec) {
  require(check_frame(rec.frame.frame) == FrameFault::none, "a parsed frame is a legal frame");
  if (rec.frame.t_ns < 0) return;
  char buf[kCandumpLineMax];
  FormatFault why = FormatFault::none;
  const std::size_t n = format_candump_line(rec.frame, rec.iface, rec.direction, buf, why);
  require(n > 0, "a parsed record formats back (interface accepted by the writer)");
  CandumpRecord back;
  ParseError perr;
  require(parse_candump_line(std::string_view(buf, n), back, perr) == LineKind::frame,
          "a formatted line parses");
  require(back.frame.frame == rec.frame.frame, "the round trip keeps the frame");
  // candump keeps microseconds: the time comes back truncated to them.
  require(back.frame.t_ns == rec.frame.t_ns - rec.frame.t_ns % 1000, "the round trip keeps the time");
  require(back.iface == rec.iface, "the round trip keeps the interface");
  require(back.direction == rec.direction, "the round trip keeps the direction");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  CandumpRecord rec;
  ParseError why;
  if (parse_candump_line(text, rec, why) == LineKind::frame) check_record(rec);

  std::istringstream in(text);
  CandumpReader reader(in);
  std::uint64_t frames = 0;
  std::uint64_t malformed = 0;
  std::vector<std::pair<CandumpReader::Status, CanFrame>> seen;
  for (;;) {
    const CandumpReader::Status s = reader.next(rec);
    if (s == CandumpReader::Status::end) break;
    require(s != CandumpReader::Status::read_failed, "a string stream never fails to read");
    if (s == CandumpReader::Status::malformed) {
      ++malformed;
      seen.emplace_back(s, CanFrame{});
      require(!reader.error_message().empty(), "a malformed line is described");
      continue;
    }
    ++frames;
    seen.emplace_back(s, rec.frame.frame);
    check_record(rec);
  }
  require(reader.frames_read() == frames, "frames counted");
  require(reader.lines_malformed() == malformed, "malformed lines counted");
  require(reader.lines_read() == frames + malformed + reader.lines_ignored(), "lines add up");

  std::istringstream again(text);
  CandumpReader runs(again);
  CanFrame run[4];
  std::size_t k = 0;
  for (;;) {
    const std::size_t n = runs.next_frames(run, 4);
    for (std::size_t i = 0; i < n; ++i, ++k) {
      require(k < seen.size() && seen[k].first == CandumpReader::Status::frame && seen[k].second == run[i],
              "a run's frame is the frame next() reads there");
    }
    if (n != 0) continue;
    const CandumpReader::Status s = runs.next(rec);
    if (s == CandumpReader::Status::end) break;
    require(k < seen.size() && seen[k].first == s, "between runs, next() reads what it reads alone");
    if (s == CandumpReader::Status::frame) require(seen[k].second == rec.frame.frame, "the same frame");
    ++k;
  }
  require(k == seen.size(), "no line lost or added by the runs");
  require(runs.lines_read() == reader.lines_read() && runs.frames_read() == frames &&
              runs.lines_ignored() == reader.lines_ignored() && runs.lines_malformed() == malformed,
          "the runs count as next() counts");
  return 0;
}
