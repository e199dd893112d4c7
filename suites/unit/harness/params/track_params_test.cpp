// The ballast-track-chn60 parameter set and its loader (docs/model.md §6).
#include <gtest/gtest.h>

#include <string>

#include "tools/harness/input_error.hpp"
#include "tools/harness/params/track_params.hpp"

namespace track_params_test {

using namespace ttdyn;

TEST(TrackParams, SetLoadsCompletelyAndEqualsTheDesignValues) {
  const auto tree = harness::ParamTree::from_file(
      harness::track_parameter_set_path("ballast-track-chn60"), "track_structure");
  const track::TrackParameters p = harness::load_track_parameters(tree);
  EXPECT_NO_THROW(tree.require_all_used());
  // The struct's defaults are docs/model.md §6 too; the file must agree with them exactly.
  const track::TrackParameters d;
  EXPECT_EQ(p.rail.E, d.rail.E);
  EXPECT_EQ(p.rail.I_vertical, 3.217e-5);
  EXPECT_EQ(p.rail.I_lateral, 5.24e-6);
  EXPECT_EQ(p.rail.K_torsion, 2.473346e-6);
  EXPECT_EQ(p.rail.kappa_lateral, 0.4057);
  EXPECT_EQ(p.fastener.K_vertical, 60e6);
  EXPECT_EQ(p.fastener.C_lateral, 50e3);
  EXPECT_EQ(p.sleeper.mass, 237.0);
  EXPECT_EQ(p.sleeper.E, 3.75e10);
  EXPECT_EQ(p.sleeper.K_lateral_ballast, 50e6);
  EXPECT_EQ(p.ballast.block_mass, 341.3);
  EXPECT_EQ(p.ballast.K_shear, 78e6);
  EXPECT_EQ(p.ballast.C_subgrade, 31e3);
  EXPECT_EQ(p.sleeper.rail_seat_offset, d.sleeper.rail_seat_offset);
  EXPECT_NE(tree.entries().at("track_structure.rail.E").provenance.find("Ling"), std::string::npos);
}

TEST(TrackParams, InconsistentSleeperMassIsReportedAtItsLine) {
  auto tree = harness::ParamTree::from_file(
      harness::track_parameter_set_path("ballast-track-chn60"), "track_structure");
  tree.set("track_structure.sleeper.mass_per_length", "120.0");
  try {
    harness::load_track_parameters(tree);
    FAIL() << "expected InputError";
  } catch (const harness::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("track_structure.sleeper.mass_per_length"),
              std::string::npos)
        << e.what();
  }
}

TEST(TrackParams, OutOfRangeValueIsBadInput) {
  auto tree = harness::ParamTree::from_file(
      harness::track_parameter_set_path("ballast-track-chn60"), "track_structure");
  tree.set("track_structure.fastener.K_vertical", "-1.0");
  EXPECT_THROW(harness::load_track_parameters(tree), harness::InputError);
}

}  // namespace track_params_test
