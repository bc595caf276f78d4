// The range-checked YAML reader every parameter loader is built on (ulc/params/yaml_fields.hpp):
// each way a field can be wrong (missing, not a scalar, not a number, not finite, outside its
// range, not whole, not a boolean, not a string, not a mapping, unknown) throws ParamError
// naming the file, the dotted field path, the value and the allowed range.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ulc/params/yaml_fields.hpp"

namespace ulc::params {
namespace {

/// The section `s:` of a YAML text, as file "f.yaml".
Section section_of(const std::string& yaml) { return Section(YAML::Load(yaml), "s", "f.yaml"); }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlSection, ANumberInsideItsRangeIsReturnedAndTheBoundsAreInclusive) {
  Section s = section_of("s: {a: 2.5, lo: 1, hi: 3}");
  EXPECT_DOUBLE_EQ(s.number("a", 1.0, 3.0, "m"), 2.5);
  EXPECT_DOUBLE_EQ(s.number("lo", 1.0, 3.0, "m"), 1.0);
  EXPECT_DOUBLE_EQ(s.number("hi", 1.0, 3.0, "m"), 3.0);
}

TEST(YamlSection, ANumberBelowOrAboveItsRangeNamesFieldValueRangeAndUnit) {
  Section s = section_of("s: {low: 0.5, high: 7}");
  EXPECT_EQ(error_of([&] { s.number("low", 1.0, 3.0, "m/s"); }),
            "f.yaml: s.low = 0.5 is outside [1, 3] m/s");
  EXPECT_EQ(error_of([&] { s.number("high", 1.0, 3.0, "m/s"); }),
            "f.yaml: s.high = 7 is outside [1, 3] m/s");
}

TEST(YamlSection, ANonFiniteNumberIsRefusedWithItsText) {
  Section s = section_of("s: {nan: .nan, inf: .inf, minf: -.inf}");
  EXPECT_EQ(error_of([&] { s.number("nan", 0.0, 1.0, "s"); }), "f.yaml: s.nan = '.nan' is not a finite number");
  EXPECT_EQ(error_of([&] { s.number("inf", 0.0, 1.0, "s"); }), "f.yaml: s.inf = '.inf' is not a finite number");
  EXPECT_EQ(error_of([&] { s.number("minf", 0.0, 1.0, "s"); }),
            "f.yaml: s.minf = '-.inf' is not a finite number");
}

TEST(YamlSection, AListOrMappingWhereANumberBelongsIsNotAScalar) {
  Section s = section_of("s: {list: [1, 2], map: {x: 1}}");
  EXPECT_EQ(error_of([&] { s.number("list", 0.0, 1.0, "s"); }),
            "f.yaml: s.list = '<not a scalar>' is not a finite number");
  EXPECT_EQ(error_of([&] { s.number("map", 0.0, 1.0, "s"); }),
            "f.yaml: s.map = '<not a scalar>' is not a finite number");
}

TEST(YamlSection, AnIntegerInsideItsRangeIsReturned) {
  Section s = section_of("s: {n: 4, lo: -2}");
  EXPECT_EQ(s.integer("n", 0, 10), 4);
  EXPECT_EQ(s.integer("lo", -2, 10), -2);
}

TEST(YamlSection, AnIntegerOutsideItsRangeNamesFieldValueAndRange) {
  Section s = section_of("s: {low: -3, high: 11}");
  EXPECT_EQ(error_of([&] { s.integer("low", 0, 10); }), "f.yaml: s.low = -3 is outside [0, 10]");
  EXPECT_EQ(error_of([&] { s.integer("high", 0, 10); }), "f.yaml: s.high = 11 is outside [0, 10]");
}

TEST(YamlSection, AFractionTextOrListWhereAnIntegerBelongsIsNotAWholeNumber) {
  Section s = section_of("s: {frac: 2.5, word: two, list: [2]}");
  EXPECT_EQ(error_of([&] { s.integer("frac", 0, 10); }), "f.yaml: s.frac = '2.5' is not a whole number");
  EXPECT_EQ(error_of([&] { s.integer("word", 0, 10); }), "f.yaml: s.word = 'two' is not a whole number");
  EXPECT_EQ(error_of([&] { s.integer("list", 0, 10); }),
            "f.yaml: s.list = '<not a scalar>' is not a whole number");
}

TEST(YamlSection, BooleansAreTrueOrFalseAndAnythingElseIsNamed) {
  Section s = section_of("s: {yes_: true, no_: false, word: maybe, list: [true]}");
  EXPECT_TRUE(s.boolean("yes_"));
  EXPECT_FALSE(s.boolean("no_"));
  EXPECT_EQ(error_of([&] { s.boolean("word"); }), "f.yaml: s.word = 'maybe' is not true or false");
  EXPECT_EQ(error_of([&] { s.boolean("list"); }), "f.yaml: s.list = '<not a scalar>' is not true or false");
}

TEST(YamlSection, TextIsAScalarAndAListIsRefused) {
  Section s = section_of("s: {name: pacifica, list: [a]}");
  EXPECT_EQ(s.text("name"), "pacifica");
  EXPECT_EQ(error_of([&] { s.text("list"); }), "f.yaml: s.list must be a string");
}

TEST(YamlSection, EveryKindOfFieldNamesItsPathWhenMissing) {
  Section s = section_of("s: {other: 1}");
  EXPECT_EQ(error_of([&] { s.number("x", 0.0, 1.0, "m"); }), "f.yaml: s.x is missing");
  EXPECT_EQ(error_of([&] { s.integer("x", 0, 1); }), "f.yaml: s.x is missing");
  EXPECT_EQ(error_of([&] { s.boolean("x"); }), "f.yaml: s.x is missing");
  EXPECT_EQ(error_of([&] { s.text("x"); }), "f.yaml: s.x is missing");
  EXPECT_EQ(error_of([&] { s.node("x"); }), "f.yaml: s.x is missing");
  EXPECT_EQ(error_of([&] { s.section("x"); }), "f.yaml: missing section s.x");
}

TEST(YamlSection, NestedSectionsPrefixTheirPathAndMustBeMappings) {
  Section s = section_of("s: {inner: {deep: {v: 9}}, scalar: 3, list: [1]}");
  Section inner = s.section("inner");
  EXPECT_EQ(inner.path(), "s.inner");
  EXPECT_EQ(inner.file(), "f.yaml");
  Section deep = inner.section("deep");
  EXPECT_EQ(error_of([&] { deep.number("v", 0.0, 1.0, "m"); }), "f.yaml: s.inner.deep.v = 9 is outside [0, 1] m");
  EXPECT_EQ(error_of([&] { s.section("scalar"); }), "f.yaml: s.scalar must be a mapping of fields");
  EXPECT_EQ(error_of([&] { s.section("list"); }), "f.yaml: s.list must be a mapping of fields");
}

TEST(YamlSection, ADocumentThatIsNotAMappingHasNoSections) {
  EXPECT_EQ(error_of([] { Section(YAML::Load("[1, 2]"), "s", "f.yaml"); }), "f.yaml: missing section s");
  EXPECT_EQ(error_of([] { Section(YAML::Load("just text"), "s", "f.yaml"); }), "f.yaml: missing section s");
  EXPECT_EQ(error_of([] { Section(YAML::Load("s: 3"), "s", "f.yaml"); }), "f.yaml: s must be a mapping of fields");
}

TEST(YamlSection, HasTellsWhetherAFieldIsPresentWithoutAskingForIt) {
  Section s = section_of("s: {a: 1}");
  EXPECT_TRUE(s.has("a"));
  EXPECT_FALSE(s.has("b"));
  // has() does not count as asking: the field is still unknown to reject_unknown().
  EXPECT_EQ(error_of([&] { s.reject_unknown(); }), "f.yaml: s.a is not a known field (misspelt?)");
}

TEST(YamlSection, RejectUnknownPassesWhenEveryFieldWasAskedForEvenOnesThatFailed) {
  Section s = section_of("s: {a: 1, b: x, inner: {c: 2}}");
  EXPECT_DOUBLE_EQ(s.number("a", 0.0, 2.0, "m"), 1.0);
  EXPECT_NE(error_of([&] { s.number("b", 0.0, 2.0, "m"); }), "no error");
  (void)s.section("inner");
  EXPECT_EQ(error_of([&] { s.reject_unknown(); }), "no error");
}

// Found by fuzz_load_scenario: a map as a key threw yaml-cpp's bad conversion out of the loader.
TEST(YamlSection, RejectUnknownNamesAKeyThatIsAMapOrAListInsteadOfThrowingYamlCppsError) {
  Section map_key = section_of("s: {{a: 1}: 2}");
  EXPECT_EQ(error_of([&] { map_key.reject_unknown(); }), "f.yaml: s has a key that is not a name (a map)");
  Section list_key = section_of("s: {[1, 2]: 2}");
  EXPECT_EQ(error_of([&] { list_key.reject_unknown(); }), "f.yaml: s has a key that is not a name (a list)");
  Section null_key = section_of("s: {~: 2}");
  EXPECT_EQ(error_of([&] { null_key.reject_unknown(); }), "f.yaml: s has a key that is not a name (a null)");
}

TEST(YamlSection, NodeReturnsTheRawFieldForListsTheCallerChecks) {
  Section s = section_of("s: {table: [[0, 1], [2, 3]]}");
  const YAML::Node t = s.node("table");
  ASSERT_TRUE(t.IsSequence());
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(s.where("table"), "f.yaml: s.table");
}

TEST(YamlFile, AMissingFileIsNamed) {
  EXPECT_EQ(error_of([] { load_yaml_file("/nonexistent/dir/p.yaml"); }),
            "/nonexistent/dir/p.yaml: cannot open parameter file");
}

TEST(YamlFile, ASyntaxErrorNamesFileAndOneBasedLine) {
  const std::string path = ::testing::TempDir() + "/yaml_fields_bad.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("s:\n  a: 1\n  b: [1,\n", f);
  std::fclose(f);
  const std::string e = error_of([&] { load_yaml_file(path); });
  EXPECT_EQ(e.rfind(path + ": YAML syntax error at line ", 0), 0u) << e;
  std::remove(path.c_str());
}

TEST(YamlFile, AWellFormedFileLoads) {
  const std::string path = ::testing::TempDir() + "/yaml_fields_good.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("s:\n  a: 1.5\n", f);
  std::fclose(f);
  Section s(load_yaml_file(path), "s", path);
  EXPECT_DOUBLE_EQ(s.number("a", 0.0, 2.0, "m"), 1.5);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ulc::params
