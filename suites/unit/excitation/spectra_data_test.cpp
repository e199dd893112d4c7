// The spectrum coefficients in code (model/excitation/track_spectra.cpp) equal the provenance file
// reference/data/spectra/track-spectra.toml (exact: both are the printed decimal numbers).
#include <gtest/gtest.h>

#include <string>

#include "model/excitation/track_spectra.hpp"
#include "tools/harness/params/param_tree.hpp"
#include "suites/support/read_back.hpp"

namespace ex = ttdyn::excitation;
using ttdyn::harness::ParamTree;

TEST(SpectraData, CodeMatchesTheProvenanceFile) {
  const auto t = ParamTree::from_file(std::string(TTDYN_REFERENCE_DATA_DIR) + "/spectra/track-spectra.toml");
  const ex::ChineseHsrSpectrum cn;
  for (ex::Component c : ex::all_components) {
    const std::string p = std::string("chinese_hsr.") + ex::component_name(c);
    EXPECT_EQ(t.numbers(p + ".breaks", ttdyn::test::kReadBack), cn.law(c).breaks) << p;
    EXPECT_EQ(t.numbers(p + ".A", ttdyn::test::kReadBack), cn.law(c).A) << p;
    EXPECT_EQ(t.numbers(p + ".k", ttdyn::test::kReadBack), cn.law(c).k) << p;
  }
  for (const auto& [key, k] : {std::pair{"low_disturbance", ex::GermanSpectrumCoefficients::low_disturbance()},
                               std::pair{"high_disturbance", ex::GermanSpectrumCoefficients::high_disturbance()}}) {
    const std::string p = std::string("german.") + key;
    EXPECT_EQ(t.number(p + ".A_v", ttdyn::test::kReadBack), k.A_v) << p;
    EXPECT_EQ(t.number(p + ".A_a", ttdyn::test::kReadBack), k.A_a) << p;
    EXPECT_EQ(t.number(p + ".A_g", ttdyn::test::kReadBack), k.A_g) << p;
    EXPECT_EQ(t.number("german.omega_c", ttdyn::test::kReadBack), k.omega_c);
    EXPECT_EQ(t.number("german.omega_r", ttdyn::test::kReadBack), k.omega_r);
    EXPECT_EQ(t.number("german.omega_s", ttdyn::test::kReadBack), k.omega_s);
    EXPECT_EQ(t.number("german.b", ttdyn::test::kReadBack), k.b);
  }
  t.require_all_used();  // no coefficient in the file that the code does not carry
}
