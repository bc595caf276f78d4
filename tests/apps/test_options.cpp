#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/ulc_node/options.hpp"
#include "ulc/version.hpp"

namespace ulc::node {
namespace {

const std::string kParams = ULC_SOURCE_DIR "/params";

ParseResult parse(std::vector<const char*> args) {
  args.insert(args.begin(), "ulc_node");
  return parse_options(static_cast<int>(args.size()), args.data(), kParams);
}

TEST(NodeOptions, SimWithDefaults) {
  const ParseResult r = parse({"--sim"});
  ASSERT_TRUE(r.run) << r.err;
  EXPECT_TRUE(r.options.sim);
  EXPECT_EQ(r.options.params_path, kParams);
  EXPECT_EQ(r.options.scenario, kDefaultScenario);
  EXPECT_EQ(r.options.channel, kDefaultTelemetryChannel);
  EXPECT_FALSE(r.options.lcm_url_given);
  EXPECT_TRUE(r.options.lcm_url.empty());  // LCM's own default
  EXPECT_FALSE(r.options.fast);
  EXPECT_EQ(r.options.duration_s, 0.0);
  EXPECT_EQ(r.options.rt_priority, 0);
  EXPECT_EQ(r.options.command_source, CommandSource::kCan);
  EXPECT_TRUE(r.options.telemetry);
  EXPECT_TRUE(r.options.needs_lcm());
  EXPECT_EQ(r.options.lcm_command_channel, kDefaultCommandChannel);
  EXPECT_EQ(r.options.lcm_config_channel, kDefaultConfigChannel);
}

TEST(NodeOptions, EveryOptionReachesItsField) {
  const ParseResult r =
      parse({"--sim", "--fast", "--scenario", "lane_change", "--lcm", "memq://", "--channel",
             "T", "--record", "/tmp/x.log", "--duration", "12.5", "--summary", "/tmp/s.json",
             "--rt-priority", "80", "--lock-memory", "--quiet", "--params", kParams.c_str()});
  ASSERT_TRUE(r.run) << r.err;
  const NodeOptions& o = r.options;
  EXPECT_TRUE(o.fast);
  EXPECT_EQ(o.scenario, "lane_change");
  EXPECT_EQ(o.lcm_url, "memq://");
  EXPECT_TRUE(o.lcm_url_given);
  EXPECT_EQ(o.channel, "T");
  EXPECT_EQ(o.record_path, "/tmp/x.log");
  EXPECT_EQ(o.duration_s, 12.5);
  EXPECT_EQ(o.summary_path, "/tmp/s.json");
  EXPECT_EQ(o.rt_priority, 80);
  EXPECT_TRUE(o.lock_memory);
  EXPECT_TRUE(o.quiet);
}

TEST(NodeOptions, LcmCommandInputAndItsChannels) {
  const ParseResult r = parse({"--can", "can0", "--command-source", "lcm", "--no-telemetry",
                               "--lcm-command-channel", "STACK/CMD", "--lcm-config-channel",
                               "STACK/CFG"});
  ASSERT_TRUE(r.run) << r.err;
  EXPECT_EQ(r.options.command_source, CommandSource::kLcm);
  EXPECT_FALSE(r.options.telemetry);
  EXPECT_TRUE(r.options.needs_lcm());  // the commands need it
  EXPECT_EQ(r.options.lcm_command_channel, "STACK/CMD");
  EXPECT_EQ(r.options.lcm_config_channel, "STACK/CFG");
}

TEST(NodeOptions, WithoutTelemetryOrLcmCommandsTheNodeNeedsNoLcm) {
  const ParseResult r = parse({"--sim", "--no-telemetry"});
  ASSERT_TRUE(r.run) << r.err;
  EXPECT_FALSE(r.options.needs_lcm());
  // ...so an LCM option would do nothing: said, not silently ignored.
  for (const char* opt : {"--lcm", "--lcm-command-channel", "--lcm-config-channel"}) {
    const ParseResult bad = parse({"--sim", "--no-telemetry", opt, "X"});
    EXPECT_EQ(bad.exit_code, 2) << opt;
    EXPECT_NE(bad.err.find(std::string(opt) + " has no effect"), std::string::npos) << bad.err;
  }
  EXPECT_EQ(parse({"--sim", "--no-telemetry", "--channel", "T"}).exit_code, 2);
}

TEST(NodeOptions, AnUnknownCommandSourceIsRejected) {
  const ParseResult r = parse({"--sim", "--command-source", "ros"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--command-source"), std::string::npos) << r.err;
}

TEST(NodeOptions, LcmCommandsCannotRunWithFastSimulatedTime) {
  const ParseResult r = parse({"--sim", "--fast", "--command-source", "lcm"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fast cannot run with --command-source lcm"), std::string::npos) << r.err;
  EXPECT_TRUE(parse({"--sim", "--command-source", "lcm"}).run);  // real time is fine
}

TEST(NodeOptions, ChannelsMustBeDistinctAndSubscribable) {
  const ParseResult same =
      parse({"--sim", "--lcm-command-channel", "A", "--lcm-config-channel", "A"});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("both 'A'"), std::string::npos) << same.err;
  const ParseResult telemetry = parse({"--sim", "--channel", "ULC_COMMAND"});
  EXPECT_EQ(telemetry.exit_code, 2);
  EXPECT_NE(telemetry.err.find("'ULC_COMMAND' is also an LCM command channel"), std::string::npos)
      << telemetry.err;
  const ParseResult regex = parse({"--sim", "--lcm-command-channel", "ULC.*"});
  EXPECT_EQ(regex.exit_code, 2);
  EXPECT_NE(regex.err.find("regular expression"), std::string::npos) << regex.err;
  EXPECT_EQ(parse({"--sim", "--lcm-config-channel", ""}).exit_code, 2);
  EXPECT_EQ(parse({"--sim", "--channel", std::string(64, 'x').c_str()}).exit_code, 2);
}

TEST(NodeOptions, EmptyLcmUrlGivenExplicitlyIsStillRecordedAsGiven) {
  const ParseResult r = parse({"--can", "can0", "--lcm", ""});
  ASSERT_TRUE(r.run) << r.err;
  EXPECT_EQ(r.options.can_interface, "can0");
  EXPECT_TRUE(r.options.lcm_url_given);
}

TEST(NodeOptions, NeitherCanNorSimIsAUsageError) {
  const ParseResult r = parse({});
  EXPECT_FALSE(r.run);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--can IFACE"), std::string::npos) << r.err;
}

TEST(NodeOptions, CanAndSimTogetherAreRejected) {
  const ParseResult r = parse({"--can", "can0", "--sim"});
  EXPECT_FALSE(r.run);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
}

TEST(NodeOptions, FastAndScenarioNeedSim) {
  EXPECT_EQ(parse({"--can", "can0", "--fast"}).exit_code, 2);
  EXPECT_EQ(parse({"--can", "can0", "--scenario", "x"}).exit_code, 2);
}

TEST(NodeOptions, OutOfRangeValuesNameTheOption) {
  const ParseResult prio = parse({"--sim", "--rt-priority", "120"});
  EXPECT_EQ(prio.exit_code, 2);
  EXPECT_NE(prio.err.find("--rt-priority"), std::string::npos) << prio.err;
  const ParseResult dur = parse({"--sim", "--duration", "-1"});
  EXPECT_EQ(dur.exit_code, 2);
  EXPECT_NE(dur.err.find("--duration"), std::string::npos) << dur.err;
}

TEST(NodeOptions, DurationErrorGivesAReadableBound) {
  for (const char* bad : {"0", "-1", "1e300", "inf", "nan", "31536001", "soon"}) {
    const ParseResult r = parse({"--sim", "--duration", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("at most 31536000 (one year)"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 300u) << r.err;  // no 309-digit bound
  }
  const ParseResult year = parse({"--sim", "--duration", "31536000"});
  EXPECT_TRUE(year.run) << year.err;
  EXPECT_EQ(year.options.duration_s, 31536000.0);
}

TEST(NodeOptions, MissingParamsPathIsNamed) {
  const ParseResult r = parse({"--sim", "--params", "/nonexistent/params"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/params"), std::string::npos) << r.err;
}

TEST(NodeOptions, HelpListsEveryOptionAndExitsZero) {
  const ParseResult r = parse({"--help"});
  EXPECT_FALSE(r.run);
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--can", "--sim", "--params", "--command-source", "--lcm",
                          "--no-telemetry", "--channel", "--lcm-command-channel",
                          "--lcm-config-channel", "--record", "--scenario", "--fast",
                          "--duration", "--summary", "--rt-priority", "--lock-memory",
                          "--quiet"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << " missing from\n" << r.out;
  }
}

}  // namespace
}  // namespace ulc::node

namespace ulc::node {
namespace {

TEST(NodeOptions, VersionPrintsTheUlcVersionAndExitsZero) {
  const ParseResult r = parse({"--version"});
  EXPECT_FALSE(r.run);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind(std::string("ulc_node ") + ULC_VERSION + "\n", 0), 0U) << r.out;
}

}  // namespace
}  // namespace ulc::node
