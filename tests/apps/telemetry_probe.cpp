// Test helper for the cross-process telemetry tests (telemetry_netns_test.sh):
//   telemetry_probe publish URL CHANNEL MAX_S        sample messages at 100 Hz until SIGTERM
//   telemetry_probe receive URL CHANNEL N READY      N messages, each checked against the sample
//   telemetry_probe read-log FILE CHANNEL MIN        an lcm-logger log holds >= MIN good ones
// A message is good when it re-encodes to exactly the bytes of sample_telemetry(its cycle).
// With ULC_PROBE_NODE=1 in the environment the messages come from ulc_node instead: good means
// its cycle number grows, its limit table is complete and its times are positive.
// Exit status 0 on success, 1 with a message on stderr otherwise.

#include <lcm/lcm-cpp.hpp>
#include <poll.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "apps/lcm/lcm_open.hpp"
#include "apps/lcm/telemetry_publisher.hpp"
#include "tests/apps/sample_telemetry.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::vector<std::uint8_t> encoded(const ulc_lcm::telemetry_t& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

bool from_node() {
  const char* v = std::getenv("ULC_PROBE_NODE");
  return v != nullptr && std::string(v) == "1";
}

bool is_sample(const ulc_lcm::telemetry_t& m) {
  if (from_node()) {
    return m.cycle >= 0 && m.utime >= 0 && m.diagnostics.n_limits > 0 &&
           m.diagnostics.limit_name.size() == static_cast<std::size_t>(m.diagnostics.n_limits) &&
           !m.modes.tracking.empty() && m.timing.step_ns > 0;
  }
  return encoded(m) == encoded(ulc::test::sample_telemetry(m.cycle));
}

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

int publish(const std::string& url, const std::string& channel, double max_s) {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  const std::unique_ptr<lcm::LCM> lcm = ulc::lcm_io::open_lcm(url);
  ulc::lcm_io::TelemetryPublisher pub(*lcm, channel);
  const double end = now_s() + max_s;
  for (std::int64_t cycle = 0; g_stop == 0 && now_s() < end; ++cycle) {
    if (!pub.publish(ulc::test::sample_telemetry(cycle))) {
      std::fprintf(stderr, "probe: publish failed at cycle %lld\n", static_cast<long long>(cycle));
      return 1;
    }
    const timespec ten_ms{0, 10'000'000};
    nanosleep(&ten_ms, nullptr);
  }
  std::fprintf(stderr, "probe: published %lld\n", static_cast<long long>(pub.published()));
  return 0;
}

struct Receiver {
  int got = 0;
  int bad = 0;
  std::int64_t last_cycle = -1;
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const ulc_lcm::telemetry_t* m) {
    if (!is_sample(*m) || m->cycle <= last_cycle) ++bad;
    last_cycle = m->cycle;
    ++got;
  }
};

int receive(const std::string& url, const std::string& channel, int n, const std::string& ready) {
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "probe: LCM cannot open %s\n", url.c_str());
    return 1;
  }
  Receiver r;
  lcm.subscribe(channel, &Receiver::on_message, &r);
  std::ofstream(ready) << "ready\n";
  const double end = now_s() + 20.0;
  while (r.got < n && now_s() < end) lcm.handleTimeout(100);
  std::fprintf(stderr, "probe: received %d (%d bad)\n", r.got, r.bad);
  return r.got >= n && r.bad == 0 ? 0 : 1;
}

int read_log(const std::string& file, const std::string& channel, int min) {
  lcm::LogFile log(file, "r");
  if (!log.good()) {
    std::fprintf(stderr, "probe: cannot read log %s\n", file.c_str());
    return 1;
  }
  int good = 0;
  int bad = 0;
  std::int64_t last_cycle = -1;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    if (e->channel != channel) continue;
    ulc_lcm::telemetry_t m;
    if (m.decode(e->data, 0, e->datalen) != e->datalen || !is_sample(m) || m.cycle <= last_cycle) {
      ++bad;
      continue;
    }
    last_cycle = m.cycle;
    ++good;
  }
  std::fprintf(stderr, "probe: log holds %d good telemetry messages (%d bad)\n", good, bad);
  return good >= min && bad == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv, argv + argc);
  try {
    if (a.size() == 5 && a[1] == "publish") return publish(a[2], a[3], std::atof(a[4].c_str()));
    if (a.size() == 6 && a[1] == "receive") return receive(a[2], a[3], std::atoi(a[4].c_str()), a[5]);
    if (a.size() == 5 && a[1] == "read-log") return read_log(a[2], a[3], std::atoi(a[4].c_str()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: see the comment at the top of telemetry_probe.cpp\n");
  return 2;
}
