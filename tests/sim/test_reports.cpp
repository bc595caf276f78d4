// What the car transmits: report periods, license and version, sensor quantisation and noise,
// determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "harness.hpp"
#include "ulc/dbw/license.hpp"

namespace ulc::sim {
namespace {

using namespace test;  // NOLINT: the bench's vocabulary
namespace id = dbw::id;

constexpr double kPi = 3.14159265358979323846;

TEST(Reports, EveryReportAtItsSpecifiedPeriodOver10s) {
  Bench b(sim_params());
  b.run_until(10 * kSec);
  // Spec periods (0x061/0x063/0x067: the Dataspeed DBW1 convention of 20 ms).
  const std::map<std::uint32_t, std::int64_t> period_ms{
      {id::kSteeringReport, 20}, {id::kBrakeInfoReport, 20}, {id::kWheelSpeedReport, 10},
      {id::kThrottleInfoReport, 10}, {id::kMiscReport, 50}, {id::kWheelPositionReport, 20},
      {id::kLicense, 250}, {id::kVersion, 1000}, {id::kBrakeReport, 20},
      {id::kThrottleReport, 20}, {id::kGearReport, 20}};
  std::size_t total = 0;
  for (const auto& [report, period] : period_ms) {
    const std::vector<std::int64_t> t = b.rec.times(report);
    ASSERT_EQ(static_cast<std::int64_t>(t.size()), 10000 / period) << "id 0x" << std::hex << report;
    for (std::size_t i = 1; i < t.size(); ++i) {
      ASSERT_EQ(t[i] - t[i - 1], period * kMs) << "id 0x" << std::hex << report << " frame " << i;
    }
    total += t.size();
  }
  EXPECT_EQ(total, b.rec.frames.size());  // nothing else is sent
  EXPECT_EQ(b.car.counters().encode_failures, 0u);
}

TEST(Reports, LicensePagesRotateAndReassembleToTheVin) {
  Bench b(sim_params());
  b.run_until(2 * kSec);
  const auto pages = b.rec.all<dbw::License>(id::kLicense);
  ASSERT_EQ(pages.size(), 8u);
  const std::uint8_t order[7] = {0x00, 0x80, 0x81, 0x82, 0x83, 0x84, 0x85};
  dbw::LicenseAssembler assembler;
  for (std::size_t i = 0; i < pages.size(); ++i) {
    EXPECT_EQ(pages[i].second.mux, order[i % 7]) << "page " << i;
    EXPECT_TRUE(pages[i].second.ready);
    dbw::add_page(assembler, pages[i].second);
  }
  const params::SimParams p = sim_params();
  EXPECT_EQ(dbw::vin(assembler), p.identity.vin);
  EXPECT_EQ(dbw::build_date(assembler), p.identity.build_date);
  EXPECT_EQ(assembler.mac, p.identity.mac);
  EXPECT_TRUE(pages[0].second.feature_enabled);
}

TEST(Reports, VersionSaysSteeringModuleOnFcaRu) {
  Bench b(sim_params());
  b.run_until(1 * kSec);
  const dbw::Version v = b.rec.last<dbw::Version>(id::kVersion);
  EXPECT_EQ(v.module, 0x03);
  EXPECT_EQ(v.platform, 0x10);
  EXPECT_EQ(v.major, sim_params().identity.firmware_major);
}

// --- Sensors -----------------------------------------------------------------------------------

/// Runs a car coasting in Neutral at an odd speed and wheel angle, to the time of a report.
Bench coasting_to(std::int64_t t_ns, const params::SimParams& p = quiet_sim_params()) {
  Bench b(p);
  b.car.reset(InitialState{0, 0, 0, 13.3337, 12.34, dbw::Gear::kNeutral});
  b.run_until(t_ns);
  return b;
}

TEST(Sensors, QuantisedToEachFieldsResolution) {
  Bench b = coasting_to(1001 * kMs);  // 0x065 goes out at 1001 ms
  const Truth& t = b.car.truth();
  const dbw::SteeringReport s = b.rec.last<dbw::SteeringReport>(id::kSteeringReport);
  EXPECT_DOUBLE_EQ(s.angle_deg, 12.3);  // 0.1 deg
  EXPECT_NEAR(s.speed_kph, std::round(t.speed_mps * 3.6 / 0.01) * 0.01, 1e-9);  // 0.01 km/h
  EXPECT_NE(s.speed_kph, t.speed_mps * 3.6);

  b.car.advance_to(1002 * kMs, b.rec);  // 0x06A at 1002 ms
  const dbw::WheelSpeedReport w = b.rec.last<dbw::WheelSpeedReport>(id::kWheelSpeedReport);
  const auto& truth_w = b.car.truth().wheel_speed_radps;
  EXPECT_NEAR(w.fl_radps, std::round(truth_w[0] / 0.01) * 0.01, 1e-9);  // 0.01 rad/s
  EXPECT_NEAR(w.rr_radps, std::round(truth_w[3] / 0.01) * 0.01, 1e-9);
  EXPECT_GT(truth_w[1], truth_w[0]);  // steered left: the right wheels run faster
  EXPECT_GT(truth_w[3], truth_w[2]);
}

TEST(Sensors, BrakeTorqueIn3NmSteps) {
  Bench b;
  b.brake = {brake_torque_cmd(1000.0), true, 0};
  b.run_until(1011 * kMs);  // 0x074 at 1011 ms
  const auto info = b.rec.last<dbw::BrakeInfoReport>(id::kBrakeInfoReport);
  EXPECT_DOUBLE_EQ(info.brktrqr_nm, 999.0);  // 1000 / 3 = 333.3 -> 333 LSB
  EXPECT_DOUBLE_EQ(std::fmod(info.brktrqa_nm, 3.0), 0.0);
}

TEST(Sensors, NoiseIsSeededGaussianWithTheConfiguredSigma) {
  params::SimParams p = quiet_sim_params();
  p.noise.steering_angle_deg = 1.0;
  Bench b(p);
  b.car.reset(InitialState{0, 0, 0, 0.0, 40.0, dbw::Gear::kPark});
  b.run_until(20 * kSec);
  const auto reports = b.rec.all<dbw::SteeringReport>(id::kSteeringReport);
  ASSERT_EQ(reports.size(), 1000u);
  double sum = 0.0;
  double sum2 = 0.0;
  for (const auto& [t, r] : reports) {
    sum += r.angle_deg - 40.0;
    sum2 += (r.angle_deg - 40.0) * (r.angle_deg - 40.0);
  }
  const double mean = sum / 1000.0;
  const double sd = std::sqrt(sum2 / 1000.0 - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);  // 3 standard errors
  EXPECT_NEAR(sd, std::sqrt(1.0 + 0.1 * 0.1 / 12.0), 0.07);  // noise plus quantisation
}

TEST(Sensors, WheelPositionCounts125p5PerRevolutionAndWrapsAsInt16) {
  Bench b;
  const double r = vehicle_params().wheel_radius_m;
  b.car.reset(InitialState{0, 0, 0, 30.0, 0.0, dbw::Gear::kNeutral});
  b.run_until(9 * kMs);  // first 0x070
  const double s_first = b.car.truth().distance_m;
  b.run_until(29989 * kMs);  // last 0x070 within 30 s
  const double s_last = b.car.truth().distance_m;
  const auto pos = b.rec.all<dbw::WheelPositionReport>(id::kWheelPositionReport);
  ASSERT_EQ(pos.size(), 1500u);
  // Unwrap the int16 counts of the rear-left wheel.
  std::int64_t travelled = 0;
  bool wrapped = false;
  for (std::size_t i = 1; i < pos.size(); ++i) {
    const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(pos[i].second.rl) -
                                                static_cast<std::uint16_t>(pos[i - 1].second.rl));
    wrapped = wrapped || pos[i].second.rl < pos[i - 1].second.rl;
    travelled += step;
  }
  EXPECT_TRUE(wrapped);  // more than 32767 counts: the int16 wrapped to negative
  const double expected = (s_last - s_first) / (2.0 * kPi * r) * 125.5;
  EXPECT_GT(expected, 32768.0);
  EXPECT_NEAR(static_cast<double>(travelled), expected, 1.5);
}

TEST(Sensors, WheelSpeedsAreSignedInReverse) {
  Bench b;
  b.car.reset(InitialState{0, 0, 0, -2.0, 0.0, dbw::Gear::kReverse});
  b.run_until(100 * kMs);
  const auto w = b.rec.last<dbw::WheelSpeedReport>(id::kWheelSpeedReport);
  for (const double v : {w.fl_radps, w.fr_radps, w.rl_radps, w.rr_radps}) {
    EXPECT_LT(v, -4.0);
  }
  EXPECT_GT(b.rec.last<dbw::SteeringReport>(id::kSteeringReport).speed_kph, 0.0);  // SPEED is unsigned
}

TEST(Sensors, StationaryOnlyAtRest) {
  Bench b;
  b.run_until(100 * kMs);
  EXPECT_TRUE(b.rec.last<dbw::BrakeInfoReport>(id::kBrakeInfoReport).statnry);
  b.car.reset(InitialState{0, 0, 0, 1.0, 0.0, dbw::Gear::kNeutral});
  b.run_until(200 * kMs);
  EXPECT_FALSE(b.rec.last<dbw::BrakeInfoReport>(id::kBrakeInfoReport).statnry);
}

// --- Determinism -------------------------------------------------------------------------------

std::vector<TimedFrame> scenario(std::uint64_t seed) {
  Bench b(sim_params(), seed);  // with the shipped noise
  b.car.reset(InitialState{0, 0, 0, 10.0, 0.0, dbw::Gear::kDrive});
  b.steering = {angle_cmd(60.0), true, 1};
  b.throttle = {throttle_percent_cmd(0.25), true, 1};
  b.car.driver().grab_wheel(3 * kSec, 5.0, 200 * kMs);
  b.run_until(5 * kSec);
  return b.rec.frames;
}

bool same(const std::vector<TimedFrame>& a, const std::vector<TimedFrame>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].t_ns != b[i].t_ns || a[i].frame != b[i].frame) return false;
  }
  return true;
}

TEST(Determinism, SameSeedGivesIdenticalFrames) { EXPECT_TRUE(same(scenario(7), scenario(7))); }

TEST(Determinism, AnotherSeedGivesOtherNoise) { EXPECT_FALSE(same(scenario(7), scenario(8))); }

}  // namespace
}  // namespace ulc::sim
