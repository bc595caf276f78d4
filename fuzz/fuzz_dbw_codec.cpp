// Fuzzes every dbw decoder with the encode round trip. Input: byte 0 picks the message, byte 1
// the frame's length and flags, the rest is the payload. Properties:
//   - decode never crashes and, when it rejects the frame, leaves its output untouched;
//   - whatever decodes encodes (no refusal), and the encoded frame is a fixed point: it decodes
//     with no reserved bit set and re-encodes to the same bytes;
//   - a legal frame (no reserved bits, nothing saturated on the way back) re-encodes to itself.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ulc/dbw/codec.hpp"

namespace {

using namespace ulc;
using namespace ulc::dbw;

void require(bool cond, const char* msg_name, const char* what) {
  if (!cond) {
    std::fprintf(stderr, "%s: %s\n", msg_name, what);
    std::abort();
  }
}

template <class Msg>
void round_trip(const CanFrame& f, const char* name) {
  const MessageDescriptor& d = descriptor_of<Msg>();
  CanFrame wire = f;
  wire.id = d.id;

  Msg m;
  CanFrame untouched;
  require(encode(m, untouched).ok(), name, "a default message encodes");
  const DecodeStatus s = decode(wire, m);
  CanFrame g;
  const EncodeStatus e = encode(m, g);
  require(e.ok(), name, "whatever decodes encodes");
  if (!s.ok()) {
    require(g == untouched, name, "a rejected frame left the output untouched");
    return;
  }
  Msg again;
  const DecodeStatus s2 = decode(g, again);
  require(s2.ok(), name, "the encoded frame decodes");
  require(s2.reserved_bits == 0, name, "the encoder writes reserved bits as 0");
  CanFrame h;
  const EncodeStatus e2 = encode(again, h);
  require(e2.ok() && !e2.saturated(), name, "the re-decoded message encodes unsaturated");
  require(h == g, name, "encode(decode(encode(m))) == encode(m)");
  if (s.reserved_bits == 0 && !e.saturated() && wire.len == d.length) {
    // SVEL raw 0 means 500 deg/s and re-encodes as 0xFA (tests/dbw covers it): the one
    // spec-defined alias of the protocol besides BRKTRQ 0xFFF (invalid, re-encoded as 0xFFF).
    const bool svel_alias = d.id == 0x064 && wire.data[3] == 0;
    CanFrame sent = wire;  // what is on the wire: the len bytes (junk past them is not data)
    for (std::size_t i = sent.len; i < sent.data.size(); ++i) sent.data[i] = 0;
    if (!svel_alias) require(g == sent, name, "a legal frame re-encodes to the same bytes");
  }
}

using RoundTrip = void (*)(const CanFrame&, const char*);
struct Entry {
  RoundTrip run;
  const char* name;
};

constexpr Entry kMessages[] = {
    {round_trip<BrakeCmd>, "BrakeCmd"},
    {round_trip<BrakeReport>, "BrakeReport"},
    {round_trip<ThrottleCmd>, "ThrottleCmd"},
    {round_trip<ThrottleReport>, "ThrottleReport"},
    {round_trip<SteeringCmd>, "SteeringCmd"},
    {round_trip<SteeringReport>, "SteeringReport"},
    {round_trip<GearCmd>, "GearCmd"},
    {round_trip<GearReport>, "GearReport"},
    {round_trip<TurnSignalCmd>, "TurnSignalCmd"},
    {round_trip<MiscReport>, "MiscReport"},
    {round_trip<WheelSpeedReport>, "WheelSpeedReport"},
    {round_trip<WheelPositionReport>, "WheelPositionReport"},
    {round_trip<BrakeInfoReport>, "BrakeInfoReport"},
    {round_trip<ThrottleInfoReport>, "ThrottleInfoReport"},
    {round_trip<UlcCmd>, "UlcCmd"},
    {round_trip<UlcCfg>, "UlcCfg"},
    {round_trip<UlcReport>, "UlcReport"},
    {round_trip<License>, "License"},
    {round_trip<Version>, "Version"},
};
constexpr std::size_t kMessageCount = sizeof kMessages / sizeof kMessages[0];

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const Entry& entry = kMessages[data[0] % kMessageCount];
  CanFrame f;
  f.len = static_cast<std::uint8_t>(data[1] & 0x0F);  // 0..15: DLCs above 8 must be refused
  f.extended = (data[1] & 0x10) != 0;
  f.remote = (data[1] & 0x20) != 0;
  f.error = (data[1] & 0x40) != 0;
  const std::size_t n = size - 2 < f.data.size() ? size - 2 : f.data.size();
  std::memcpy(f.data.data(), data + 2, n);
  if ((data[1] & 0x80) == 0) {  // the usual case: bytes past len are zero, as can_io delivers
    for (std::size_t i = f.len; i < f.data.size(); ++i) f.data[i] = 0;
  }
  entry.run(f, entry.name);
  return 0;
}
