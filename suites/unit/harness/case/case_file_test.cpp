// Case and parameter files: resolution, overrides and every kind of bad input (issue 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_case.hpp"
#include "suites/support/scratch_folder.hpp"
#include "suites/support/read_back.hpp"

namespace case_file_test {

using namespace ttdyn::harness;
namespace fs = std::filesystem;

const std::string h0 = std::string(TTDYN_SOURCE_DIR) + "/suites/cases/H0-quarter-car.toml";

std::string read(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Writes a variant of H0 with one textual replacement and returns its path.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read(h0);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const fs::path dir = ttdyn::test::scratch_folder();
  const std::string p = (dir / (name + ".toml")).string();
  std::ofstream(p) << text;
  return p;
}

// Expects load + validate to fail with an InputError whose message contains every fragment.
void expect_refused(const std::string& path, std::vector<std::string> fragments,
                    const std::vector<Override>& ov = {}) {
  try {
    const auto c = load_case(path, ov);
    validate_case(c);
    FAIL() << "accepted: " << path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' not in: " << m;
  }
}

TEST(CaseFile, H0ResolvesWithItsParameterSetAndSources) {
  const auto c = load_case(h0);
  EXPECT_EQ(c.id, "H0-quarter-car");
  EXPECT_EQ(c.kind, "quarter-car");
  EXPECT_EQ(c.tags, (std::vector<std::string>{"quick", "harness"}));
  EXPECT_DOUBLE_EQ(c.tree.number("quarter_car.sprung_mass", ttdyn::test::kReadBack), 5105.0);
  const auto& e = c.tree.entries().at("quarter_car.sprung_mass");
  EXPECT_NE(e.file.find("reference/data/params/quarter-car-h0.toml"), std::string::npos);
  EXPECT_GT(e.line, 0);
  EXPECT_FALSE(e.provenance.empty());
  EXPECT_NO_THROW(validate_case(c));
}

TEST(CaseFile, SetAndScaleOverrideByPath) {
  const auto c = load_case(h0, {{Override::Kind::scale, "quarter_car.contact_stiffness", "1.01"},
                                {Override::Kind::set, "run.speed_kmh", "250"}});
  EXPECT_DOUBLE_EQ(c.tree.number("quarter_car.contact_stiffness", ttdyn::test::kReadBack),
                   1.37e9 * 1.01);
  EXPECT_DOUBLE_EQ(c.tree.number("run.speed_kmh", ttdyn::test::kReadBack), 250.0);
  EXPECT_NE(c.params_hash, load_case(h0).params_hash);
  EXPECT_EQ(c.case_hash, load_case(h0).case_hash);
}

TEST(CaseFile, UnknownOverridePathIsRefused) {
  expect_refused(h0, {"--set", "quarter_car.no_such_key", "unknown key"},
                 {{Override::Kind::set, "quarter_car.no_such_key", "1"}});
  expect_refused(h0, {"--scale", "run.nope"}, {{Override::Kind::scale, "run.nope", "2"}});
}

TEST(CaseFile, WrongTypeOverrideIsRefused) {
  expect_refused(h0, {"run.dt", "expected a number"}, {{Override::Kind::set, "run.dt", "fast"}});
}

TEST(CaseFile, UnknownKeyIsRefusedWithFileAndLine) {
  const auto p = variant("unknown_key", "[output]\n", "[output]\nrate_hzz = 3.0\n");
  expect_refused(p, {"unknown_key.toml:", "output.rate_hzz", "unknown key"});
}

TEST(CaseFile, WrongTypeIsRefused) {
  const auto p = variant("wrong_type", "duration = 8.0", "duration = \"eight\"");
  expect_refused(p, {"wrong_type.toml:20", "run.duration", "expected a number"});
}

TEST(CaseFile, MissingFileIsRefused) {
  expect_refused("/nonexistent/case.toml", {"/nonexistent/case.toml", "no such case file"});
}

TEST(CaseFile, OutOfRangeValueIsRefused) {
  const auto p = variant("negative_dt", "dt = 1.0e-4", "dt = -1.0e-4");
  expect_refused(p, {"negative_dt.toml:21", "run.dt", "out of range"});
  const auto m = variant("negative_mass", "[run]", "[quarter_car]\nsprung_mass = -5.0\n\n[run]");
  expect_refused(m, {"quarter_car.sprung_mass", "out of range"});
}

TEST(CaseFile, DuplicateKeyIsRefused) {
  const auto p = variant("duplicate", "duration = 8.0", "duration = 8.0\nduration = 9.0");
  expect_refused(p, {"duplicate.toml", "duration"});
}

TEST(CaseFile, UnknownParameterSetIsRefused) {
  const auto p = variant("unknown_set", "\"quarter-car-h0\"", "\"no-such-set\"");
  expect_refused(p, {"parameter_sets.quarter_car", "no-such-set", "not found"});
}

TEST(CaseFile, OverrideOfAKeyTheSetDoesNotHaveIsRefused) {
  const auto p = variant("bad_slot_override", "[run]", "[quarter_car]\nspring = 1.0\n\n[run]");
  expect_refused(p, {"quarter_car.spring", "unknown key"});
}

TEST(CaseFile, UnstableTimeStepIsRefusedWithTheLimit) {
  const auto p = variant("unstable_dt", "dt = 1.0e-4", "dt = 2.0e-3");
  expect_refused(p, {"run.dt", "stability limit", "use dt <="});
}

TEST(CaseFile, UnknownCaseKindIsRefused) {
  const auto p = variant("unknown_kind", "kind = \"quarter-car\"", "kind = \"hovercraft\"");
  expect_refused(p, {"case.kind", "hovercraft", "known: quarter-car"});
}

// H0 with two declared variants appended (the helper above rewrites one fragment).
std::string h0_with_variants() {
  return variant("with_variants", "[output]\n",
                 "[variants.slow]\ndescription = \"250 km/h\"\nset = [\"run.speed_kmh=250\"]\n\n"
                 "[variants.stiff]\nset = [\"quarter_car.contact_stiffness=2.0e9\", \"run.dt=5e-5\"]\n\n"
                 "[output]\n");
}

TEST(CaseVariant, DeclaredVariantsAreListedInFileOrderAndNeverReachTheTree) {
  const auto p = h0_with_variants();
  const auto c = load_case(p);
  EXPECT_EQ(c.variants, (std::vector<std::string>{"slow", "stiff"}));
  EXPECT_EQ(c.id, "H0-quarter-car");
  EXPECT_TRUE(c.variant.empty());
  EXPECT_TRUE(c.tree.keys_under("variants").empty());
  EXPECT_DOUBLE_EQ(c.tree.number("run.speed_kmh", ttdyn::test::kReadBack), 300.0);
  EXPECT_NO_THROW(validate_case(c));  // every key read: the variant tables are not "unknown"
  EXPECT_EQ(expand_variants(p), (std::vector<std::string>{p, p + "@slow", p + "@stiff"}));
  EXPECT_EQ(expand_variants(p + "@stiff"), (std::vector<std::string>{p + "@stiff"}));
}

TEST(CaseVariant, VariantAppliesItsSettingsWithTheVariantsLineAndItsOwnId) {
  const auto p = h0_with_variants();
  const auto base = load_case(p);
  const auto c = load_case(p + "@stiff");
  EXPECT_EQ(c.id, "H0-quarter-car@stiff");
  EXPECT_EQ(c.base_id, "H0-quarter-car");
  EXPECT_EQ(c.variant, "stiff");
  EXPECT_DOUBLE_EQ(c.tree.number("quarter_car.contact_stiffness", ttdyn::test::kReadBack), 2.0e9);
  EXPECT_DOUBLE_EQ(c.tree.number("run.dt", ttdyn::test::kReadBack), 5e-5);
  const auto& e = c.tree.entries().at("run.dt");
  EXPECT_NE(e.file.find("with_variants.toml"), std::string::npos);
  EXPECT_GT(e.line, 20);  // the variant's `set` line, after the run table
  EXPECT_EQ(c.case_hash, base.case_hash);
  EXPECT_NE(c.params_hash, base.params_hash);
  // CLI overrides come after the variant's.
  const auto o = load_case(p + "@slow", {{Override::Kind::set, "run.speed_kmh", "200"}});
  EXPECT_DOUBLE_EQ(o.tree.number("run.speed_kmh", ttdyn::test::kReadBack), 200.0);
  EXPECT_NE(load_case(p + "@slow").description.find("250 km/h"), std::string::npos);
}

TEST(CaseVariant, UnknownVariantOrBadSettingIsRefusedNamingIt) {
  const auto p = h0_with_variants();
  expect_refused(p + "@fast", {"with_variants.toml", "no variant 'fast'", "slow, stiff"});
  const auto bad = variant("bad_variant", "[output]\n",
                           "[variants.typo]\nset = [\"run.speed_kmhh=250\"]\n\n[output]\n");
  expect_refused(bad + "@typo", {"bad_variant.toml:", "variants.typo.set", "run.speed_kmhh",
                                 "unknown key"});
  const auto extra = variant("extra_variant_key", "[output]\n",
                             "[variants.v]\nset = [\"run.dt=5e-5\"]\nsett = 1\n\n[output]\n");
  expect_refused(extra + "@v", {"variants.v.sett", "unknown key of a variant"});
}

}  // namespace case_file_test
