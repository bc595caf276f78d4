// Test helper: checks a ulc_node --record log.
//   record_check FILE [--released]
// Every line must be a frame (can_io::CandumpReader); every frame of an id the dbw codec knows
// must decode; T (sent) frames must all be the ULC's own ids. With --released, the last sent
// 0x064, 0x060 and 0x062 (each that was sent at all) must have EN=0, and at least one of them
// must have been sent. Prints the counts; exit 0 when every check holds, 1 otherwise.

#include <cstdio>
#include <map>
#include <string>

#include "can_io/candump.hpp"
#include "ulc/dbw/codec.hpp"

namespace {

using namespace ulc;

template <class Msg>
bool decodes(const CanFrame& f, Msg& m) {
  return dbw::decode(f, m).ok();
}

bool known_decodes(const CanFrame& f) {
  switch (f.id) {
    case dbw::id::kBrakeCmd: { dbw::BrakeCmd m; return decodes(f, m); }
    case dbw::id::kBrakeReport: { dbw::BrakeReport m; return decodes(f, m); }
    case dbw::id::kThrottleCmd: { dbw::ThrottleCmd m; return decodes(f, m); }
    case dbw::id::kThrottleReport: { dbw::ThrottleReport m; return decodes(f, m); }
    case dbw::id::kSteeringCmd: { dbw::SteeringCmd m; return decodes(f, m); }
    case dbw::id::kSteeringReport: { dbw::SteeringReport m; return decodes(f, m); }
    case dbw::id::kGearCmd: { dbw::GearCmd m; return decodes(f, m); }
    case dbw::id::kGearReport: { dbw::GearReport m; return decodes(f, m); }
    case dbw::id::kWheelSpeedReport: { dbw::WheelSpeedReport m; return decodes(f, m); }
    case dbw::id::kBrakeInfoReport: { dbw::BrakeInfoReport m; return decodes(f, m); }
    case dbw::id::kThrottleInfoReport: { dbw::ThrottleInfoReport m; return decodes(f, m); }
    case dbw::id::kUlcCmd: { dbw::UlcCmd m; return decodes(f, m); }
    case dbw::id::kUlcCfg: { dbw::UlcCfg m; return decodes(f, m); }
    case dbw::id::kUlcReport: { dbw::UlcReport m; return decodes(f, m); }
    default: return true;  // not one of the ids the node receives or sends
  }
}

bool en_of(const CanFrame& f) {
  switch (f.id) {
    case dbw::id::kSteeringCmd: { dbw::SteeringCmd m; return decodes(f, m) && m.en; }
    case dbw::id::kBrakeCmd: { dbw::BrakeCmd m; return decodes(f, m) && m.en; }
    case dbw::id::kThrottleCmd: { dbw::ThrottleCmd m; return decodes(f, m) && m.en; }
    default: return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: record_check FILE [--released]\n");
    return 2;
  }
  const bool released = argc > 2 && std::string(argv[2]) == "--released";
  can_io::CandumpReader reader = can_io::CandumpReader::open(argv[1]);
  can_io::CandumpRecord rec;
  std::uint64_t frames = 0, sent = 0, received = 0, bad = 0;
  std::map<std::uint32_t, CanFrame> last_sent;
  for (;;) {
    const auto status = reader.next(rec);
    if (status == can_io::CandumpReader::Status::end) break;
    if (status != can_io::CandumpReader::Status::frame) {
      std::fprintf(stderr, "record_check: %s\n", reader.error_message().c_str());
      ++bad;
      if (status == can_io::CandumpReader::Status::read_failed) break;
      continue;
    }
    ++frames;
    const CanFrame& f = rec.frame.frame;
    if (!known_decodes(f)) {
      std::fprintf(stderr, "record_check: line %llu: id 0x%03X does not decode\n",
                   static_cast<unsigned long long>(reader.lines_read()), f.id);
      ++bad;
    }
    if (rec.direction == can_io::Direction::tx) {
      ++sent;
      const bool ours = f.id == dbw::id::kSteeringCmd || f.id == dbw::id::kBrakeCmd ||
                        f.id == dbw::id::kThrottleCmd || f.id == dbw::id::kGearCmd ||
                        f.id == dbw::id::kUlcReport;
      if (!ours) {
        std::fprintf(stderr, "record_check: sent a frame of id 0x%03X\n", f.id);
        ++bad;
      }
      last_sent[f.id] = f;
    } else if (rec.direction == can_io::Direction::rx) {
      ++received;
    } else {
      std::fprintf(stderr, "record_check: line %llu has no R/T flag\n",
                   static_cast<unsigned long long>(reader.lines_read()));
      ++bad;
    }
  }
  if (released) {
    int commands = 0;
    for (std::uint32_t id : {dbw::id::kSteeringCmd, dbw::id::kBrakeCmd, dbw::id::kThrottleCmd}) {
      const auto it = last_sent.find(id);
      if (it == last_sent.end()) continue;
      ++commands;
      if (en_of(it->second)) {
        std::fprintf(stderr, "record_check: the last 0x%03X sent has EN=1\n", id);
        ++bad;
      }
    }
    if (commands == 0) {
      std::fprintf(stderr, "record_check: no command was ever sent\n");
      ++bad;
    }
  }
  std::printf("record_check: %llu frames (%llu received, %llu sent), %llu problems\n",
              static_cast<unsigned long long>(frames), static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(bad));
  return bad == 0 && frames > 0 ? 0 : 1;
}
