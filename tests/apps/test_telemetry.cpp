#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "apps/lcm/lcm_open.hpp"
#include "apps/lcm/telemetry_publisher.hpp"
#include "tests/apps/sample_telemetry.hpp"

namespace ulc::lcm_io {
namespace {

struct Collector {
  std::vector<ulc_lcm::telemetry_t> got;
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const ulc_lcm::telemetry_t* m) {
    got.push_back(*m);
  }
};

TEST(TelemetryPublisher, EveryFieldArrivesOnTheChannelInProcess) {
  const std::unique_ptr<lcm::LCM> link = open_lcm("memq://");
  TelemetryPublisher pub(*link, "ULC_TEST");
  lcm::LCM& lcm = *link;
  Collector c;
  lcm::Subscription* sub = lcm.subscribe("ULC_TEST", &Collector::on_message, &c);

  const ulc_lcm::telemetry_t sent = test::sample_telemetry(7);
  ASSERT_TRUE(pub.publish(sent));
  ASSERT_GT(lcm.handleTimeout(1000), 0);
  lcm.unsubscribe(sub);

  ASSERT_EQ(c.got.size(), 1U);
  const ulc_lcm::telemetry_t& m = c.got[0];
  EXPECT_EQ(m.cycle, 7);
  EXPECT_EQ(m.utime, sent.utime);
  EXPECT_EQ(m.command.lin_vel_mps, 12.5);
  EXPECT_TRUE(std::isinf(m.command.cfg_age_s));
  EXPECT_EQ(m.outputs.steering_scmd_deg, -42.5);
  EXPECT_EQ(m.modes.pedals_reason, "stale wheel speed 0x06A");
  EXPECT_EQ(m.diagnostics.limit_name, sent.diagnostics.limit_name);
  EXPECT_EQ(m.diagnostics.limit_cycles, sent.diagnostics.limit_cycles);
  EXPECT_EQ(m.timing.period_ns, 20'000'123);
  EXPECT_EQ(m.bus.frames_received, sent.bus.frames_received);
  // Encoding the received copy gives the bytes that were sent: nothing lost or reordered.
  std::vector<std::uint8_t> a(static_cast<std::size_t>(sent.getEncodedSize()));
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  ASSERT_EQ(a.size(), b.size());
  sent.encode(a.data(), 0, static_cast<int>(a.size()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_EQ(a, b);
  EXPECT_EQ(pub.published(), 1);
  EXPECT_EQ(pub.failed(), 0);
}

TEST(OpenLcm, AnUnknownProviderIsAClearError) {
  try {
    open_lcm("bogus://nowhere");
    FAIL() << "no error";
  } catch (const LcmOpenError& e) {
    EXPECT_NE(std::string(e.what()).find("'bogus://nowhere'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ulc::lcm_io
