// The case-file [irregularity] table → model objects (tools/harness/excitation/README.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/excitation/local_defect.hpp"
#include "model/excitation/measured_irregularity.hpp"
#include "model/excitation/random_track.hpp"
#include "tools/harness/excitation/irregularity_loader.hpp"
#include "tools/harness/input_error.hpp"
#include "suites/support/scratch_folder.hpp"

namespace irregularity_loader_test {

namespace ex = ttdyn::excitation;
using ttdyn::harness::InputError;
using ttdyn::harness::load_irregularity;
using ttdyn::harness::ParamTree;

TEST(IrregularityLoader, SineDefectOfCaseV1) {
  const auto t = ParamTree::from_string(
      "[irregularity]\nkind = \"sine-defect\"\ndirection = \"lateral\"\nwavelength = 20.0\n"
      "amplitude = 0.01\nstart = 50.0\n", "case.toml");
  const auto irr = load_irregularity(t);
  t.require_all_used();
  const auto w = irr->at(55.0);  // quarter period: +A laterally on both rails
  EXPECT_NEAR(w.left.lateral, 0.01, 1e-15);
  EXPECT_NEAR(w.right.lateral, 0.01, 1e-15);
  EXPECT_EQ(w.left.vertical, 0.0);
  ASSERT_NE(dynamic_cast<const ex::LocalDefect*>(irr.get()), nullptr);
}

TEST(IrregularityLoader, RandomTrackWithBandAndSeed) {
  const auto t = ParamTree::from_string(
      "[irregularity]\nkind = \"random\"\nspectrum = \"german-high\"\nseed = 3\nlength = 500.0\n"
      "band = [1.0, 120.0]\nds = 0.2\n", "case.toml");
  const auto irr = load_irregularity(t);
  t.require_all_used();
  const auto* r = dynamic_cast<const ex::RandomTrack*>(irr.get());
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->settings().seed, 3u);
  EXPECT_EQ(r->settings().min_wavelength, 1.0);
  EXPECT_EQ(r->settings().max_wavelength, 120.0);
  EXPECT_EQ(r->ds(), 0.2);
  // The same table twice gives the same track (the loader adds no state of its own).
  const auto again = load_irregularity(t);
  EXPECT_EQ(again->at(123.4).left.vertical, irr->at(123.4).left.vertical);
}

TEST(IrregularityLoader, MeasuredFileRelativeToTheCaseFile) {
  const auto dir = ttdyn::test::scratch_folder();
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data" / "track.csv")
      << "s[m],left_vertical[mm],right_vertical[mm],left_lateral[mm],right_lateral[mm]\n"
         "0,0,0,0,0\n1,2,2,0,0\n2,0,0,0,0\n";
  std::ofstream(dir / "case.toml") << "[irregularity]\nkind = \"measured\"\nfile = \"data/track.csv\"\n";
  const auto t = ParamTree::from_file((dir / "case.toml").string());
  const auto irr = load_irregularity(t);
  t.require_all_used();
  EXPECT_NEAR(irr->at(1.0).left.vertical, 2e-3, 1e-15);
}

TEST(IrregularityLoader, NoTableIsAPerfectTrackAndBadInputNamesTheKey) {
  const auto empty = ParamTree::from_string("[run]\ndt = 1e-4\n", "case.toml");
  EXPECT_EQ(load_irregularity(empty)->at(10.0).left.vertical, 0.0);

  auto expect_error = [](const std::string& toml, std::initializer_list<std::string> fragments) {
    const auto t = ParamTree::from_string(toml, "case.toml");
    try {
      (void)load_irregularity(t);
      ADD_FAILURE() << "accepted:\n" << toml;
    } catch (const InputError& e) {
      for (const auto& f : fragments)
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " (missing " << f << ")";
    }
  };
  expect_error("[irregularity]\nkind = \"cosine\"\n", {"case.toml:2", "irregularity.kind"});
  expect_error("[irregularity]\nkind = \"sine-defect\"\nwavelength = 20.0\namplitude = 0.01\n",
               {"irregularity.start"});
  expect_error("[irregularity]\nkind = \"sine-defect\"\nwavelength = -1.0\namplitude = 0.01\nstart = 0.0\n",
               {"case.toml:3", "irregularity.wavelength"});
  expect_error("[irregularity]\nkind = \"random\"\nspectrum = \"chinese-hsr\"\nseed = 1\nlength = 100.0\n"
               "ds = 1.0\n", {"case.toml:2", "irregularity.ds"});
  expect_error("[irregularity]\nkind = \"random\"\nspectrum = \"chinese-hsr\"\nseed = 1\nlength = 100.0\n"
               "band = [200.0, 2.0]\n", {"case.toml:6", "band"});
  expect_error("[irregularity]\nkind = \"measured\"\nfile = \"/no/such/file.csv\"\n", {"/no/such/file.csv"});
}

}  // namespace irregularity_loader_test
