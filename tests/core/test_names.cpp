// The names the diagnostics, the LCM telemetry, the tables and ulc_node's messages print for
// every value of the core's enums (ulc/core/types.hpp): each value has its own name, no two
// share one, and a value past the last (a corrupted byte) reads "unknown", never garbage.

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>

#include "ulc/core/types.hpp"

namespace ulc::core {
namespace {

/// Names of the values 0..last of E, checked distinct and known; the value after last is
/// "unknown".
template <class E>
void check_names(E last) {
  std::set<std::string> seen;
  const auto n = static_cast<unsigned>(last);
  for (unsigned v = 0; v <= n; ++v) {
    const std::string name = to_string(static_cast<E>(v));
    EXPECT_NE(name, "unknown") << v;
    EXPECT_FALSE(name.empty()) << v;
    EXPECT_TRUE(seen.insert(name).second) << "value " << v << " repeats '" << name << "'";
  }
  EXPECT_STREQ(to_string(static_cast<E>(n + 1)), "unknown");
}

TEST(EnumNames, EveryAxisReasonHasItsOwnName) {
  check_names(AxisReason::kPedalsInactive);
  EXPECT_STREQ(to_string(AxisReason::kForeignUlc), "foreign ULC on the bus");
  EXPECT_STREQ(to_string(AxisReason::kCommandTimeout), "command timeout");
}

TEST(EnumNames, EveryInputFieldNamesItsFrameAndSignal) {
  check_names(InputField::kAxleTorque);
  EXPECT_STREQ(to_string(InputField::kBrakeTorque), "0x074 BRKTRQA");
}

TEST(EnumNames, TrackingModesAreTightAndLoose) {
  EXPECT_STREQ(to_string(TrackingMode::kTight), "tight");
  EXPECT_STREQ(to_string(TrackingMode::kLoose), "loose");
}

TEST(EnumNames, EveryLooseReasonLonStateAndTimeStepHasItsOwnName) {
  check_names(LooseReason::kSpeedError);
  check_names(LonState::kLaunching);
  check_names(TimeStep::kGap);
  EXPECT_STREQ(to_string(TimeStep::kBackwards), "backwards");
}

TEST(EnumNames, EveryLimitHasItsOwnNameAndTheCountIsNotALimit) {
  check_names(static_cast<Limit>(kLimitCount - 1));
  EXPECT_STREQ(to_string(Limit::kOutputGuard), "output guard");
  EXPECT_STREQ(to_string(Limit::kCount), "unknown");
}

}  // namespace
}  // namespace ulc::core
