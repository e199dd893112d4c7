// The shipped parameter sets load into their typed structures, every key is read, and a value out
// of range is refused by name (issue 2).
#include <gtest/gtest.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/intercar_params.hpp"
#include "suites/support/read_back.hpp"

namespace param_sets_test {

using namespace ttdyn::harness;

const std::string params_dir = std::string(TTDYN_SOURCE_DIR) + "/reference/data/params/";

TEST(ParamSets, IntercarLoadsWithEveryKeyReadAndItsEstimateFlag) {
  const auto tree = ParamTree::from_file(params_dir + "crh380a-intercar.toml", "intercar");
  const auto p = load_intercar_parameters(tree);
  EXPECT_NO_THROW(tree.require_all_used());
  // docs/model.md §5: pivots 0.6 m inside each end, 0.5 m gap → 1.7 m between pivots.
  EXPECT_NEAR(p.car_centre_spacing - p.car_body_length + 2.0 * p.coupler.pivot_inset, 1.7, 1e-12);
  EXPECT_NE(tree.entries().at("intercar.coupler.slack").provenance.find("ESTIMATES"),
            std::string::npos);
}

TEST(ParamSets, IntercarValueOutOfRangeIsRefusedByName) {
  auto tree = ParamTree::from_file(params_dir + "crh380a-intercar.toml", "intercar");
  tree.set("intercar.coupler.stiffness_stage1", "-1.0");
  try {
    (void)load_intercar_parameters(tree);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("intercar.coupler.stiffness_stage1"), std::string::npos);
  }
  auto tree2 = ParamTree::from_file(params_dir + "crh380a-intercar.toml", "intercar");
  tree2.set("intercar.coupler.stage_change", "0.0005");  // below the slack
  EXPECT_THROW((void)load_intercar_parameters(tree2), InputError);
}

// Every numeric read states its key's range (issue 18: "every numeric key needs a range that says
// why"): a read without one does not compile.
template <class Tree>
concept ReadsANumberWithoutARange =
    requires(const Tree& t, const std::string& k) { t.number(k); } ||
    requires(const Tree& t, const std::string& k) { t.number_or(k, 0.0); } ||
    requires(const Tree& t, const std::string& k) { t.integer(k); } ||
    requires(const Tree& t, const std::string& k) { t.numbers(k); };
static_assert(!ReadsANumberWithoutARange<ttdyn::harness::ParamTree>);

TEST(ParamTree, ScaleMultipliesAndSetKeepsKinds) {
  auto t = ParamTree::from_string("a = 2.0\nb = [1.0, 2.0]\nc = \"x\"\n", "mem");
  t.scale("a", 1.5);
  t.scale("b", 2.0);
  EXPECT_DOUBLE_EQ(t.number("a", ttdyn::test::kReadBack), 3.0);
  EXPECT_EQ(t.numbers("b", ttdyn::test::kReadBack), (std::vector<double>{2.0, 4.0}));
  EXPECT_THROW(t.scale("c", 2.0), InputError);
  EXPECT_THROW(t.set("c", "3.0"), InputError);
  t.set("c", "y");
  EXPECT_EQ(t.text("c"), "y");
}

TEST(ParamTree, ArraysOfTablesFlattenToIndexedPaths) {
  auto t = ParamTree::from_string(
      "[[line.segment]]\nkind = \"tangent\"\nlength = 200.0\n"
      "[[line.segment]]\nkind = \"circle\"\nradius = 600.0\n", "mem");
  EXPECT_EQ(t.count_elements("line.segment"), 2u);
  EXPECT_EQ(t.text("line.segment.0.kind"), "tangent");
  EXPECT_DOUBLE_EQ(t.number("line.segment.1.radius", ttdyn::test::kReadBack), 600.0);
  EXPECT_EQ(t.where("line.segment.1.radius"), "mem:6: line.segment.1.radius");
}

TEST(ParamTree, ChoicesAreEnforcedWithTheListInTheMessage) {
  auto t = ParamTree::from_string("model = \"elastic\"\n", "mem");
  try {
    (void)t.text("model", {"flexible", "equivalent", "rigid"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flexible | equivalent | rigid"), std::string::npos);
  }
}

}  // namespace param_sets_test
