// Decode a candump -L log with the installed ULC: one line per frame, signals in their units.
//
//   decode_log drive.log
//
// ulc::can_io::CandumpReader parses the log; ulc::dbw::decode_signals decodes each frame by
// its id (typed decoders: ulc/dbw/codec.hpp). Exit status 1 when a line is malformed.

#include <cstdio>
#include <exception>

#include "can_io/candump.hpp"
#include "ulc/dbw/signals.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: decode_log LOG\n");
    return 2;
  }
  try {
    ulc::can_io::CandumpReader reader = ulc::can_io::CandumpReader::open(argv[1]);
    ulc::can_io::CandumpRecord rec;
    unsigned long frames = 0;
    unsigned long undecoded = 0;
    for (;;) {
      const auto status = reader.next(rec);
      if (status == ulc::can_io::CandumpReader::Status::end) break;
      if (status != ulc::can_io::CandumpReader::Status::frame) {
        std::fprintf(stderr, "decode_log: %s: %s\n", argv[1], reader.error_message().c_str());
        return 1;
      }
      ++frames;
      const ulc::CanFrame& f = rec.frame.frame;
      const double t_s = static_cast<double>(rec.frame.t_ns) * 1e-9;
      const ulc::dbw::FrameSignals s = ulc::dbw::decode_signals(f);
      if (!s.status.ok()) {
        ++undecoded;
        std::printf("%.6f %03X %s\n", t_s, static_cast<unsigned>(f.id),
                    ulc::dbw::to_string(s.status.error));
        continue;
      }
      std::printf("%.6f %s", t_s, s.descriptor->name);
      for (const ulc::dbw::Signal& x : s) std::printf(" %s=%g%s", x.name, x.value, x.unit);
      std::printf("\n");
    }
    std::fprintf(stderr, "decode_log: %lu frames, %lu did not decode\n", frames, undecoded);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "decode_log: %s\n", e.what());
    return 1;
  }
}
