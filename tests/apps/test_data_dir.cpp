// apps/common: where programs find their parameters, and what --version prints.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "apps/common/data_dir.hpp"
#include "apps/common/version_text.hpp"
#include "ulc/version.hpp"

namespace ulc::apps {
namespace {

/// Sets ULC_DATA_DIR for one test and restores the environment after it.
class DataDirEnv : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* old = std::getenv("ULC_DATA_DIR");
    had_ = old != nullptr;
    if (had_) old_ = old;
  }
  void TearDown() override {
    if (had_) {
      ::setenv("ULC_DATA_DIR", old_.c_str(), 1);
    } else {
      ::unsetenv("ULC_DATA_DIR");
    }
  }

 private:
  bool had_ = false;
  std::string old_;
};

TEST_F(DataDirEnv, UlcDataDirWinsEvenWhenItDoesNotExist) {
  ::setenv("ULC_DATA_DIR", "/nowhere/ulc", 1);
  EXPECT_EQ(default_params_dir(), "/nowhere/ulc/params");
}

TEST_F(DataDirEnv, AProgramInTheBuildTreeUsesTheSourceTreesParams) {
  ::unsetenv("ULC_DATA_DIR");
  EXPECT_EQ(default_params_dir(), std::string(ULC_SOURCE_DIR) + "/params");
}

TEST_F(DataDirEnv, AnEmptyUlcDataDirCountsAsUnset) {
  ::setenv("ULC_DATA_DIR", "", 1);
  EXPECT_EQ(default_params_dir(), std::string(ULC_SOURCE_DIR) + "/params");
}

TEST(VersionText, FirstLineIsTheProgramAndTheUlcVersion) {
  const std::string t = version_text("ulc_decode");
  EXPECT_EQ(t.substr(0, t.find('\n')), std::string("ulc_decode ") + ULC_VERSION);
  EXPECT_NE(t.find("BSD-3-Clause"), std::string::npos);
}

}  // namespace
}  // namespace ulc::apps
