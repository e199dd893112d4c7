// The contact parameter sets load completely (every key read) into the typed structure.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/params/contact_params.hpp"

namespace contact_params_test {
using namespace ttdyn;

std::string set_path(const std::string& name) {
  return std::string(TTDYN_SOURCE_DIR) + "/reference/data/params/" + name;
}

TEST(ContactParams, VehicleSet) {
  const auto tree = harness::ParamTree::from_file(set_path("contact-s1002-uic60.toml"), "contact");
  const auto p = harness::load_contact_parameters(tree);
  EXPECT_NO_THROW(tree.require_all_used());
  EXPECT_EQ(p.wheel_profile, "MBench_S1002_v3.prw");
  EXPECT_DOUBLE_EQ(p.mounting.flange_back_distance, 1.353);
  EXPECT_DOUBLE_EQ(p.mounting.nominal_radius, 0.43);
  // 1:40 in the track, 1:40 already in the file: nothing added to the points.
  EXPECT_DOUBLE_EQ(p.mounting.rail_inclination, 0.0249948);
  EXPECT_EQ(p.profile_mounting().rail_inclination, 0.0);
  EXPECT_DOUBLE_EQ(p.material.friction, 0.3);
  EXPECT_EQ(p.material.normal_model, contact::NormalModel::hertz);
  // The profiles it names exist and load.
  const auto profiles =
      harness::load_contact_profiles(p, std::string(TTDYN_SOURCE_DIR) + "/reference/data/profiles");
  EXPECT_EQ(profiles.wheel.point_count(), 399u);
}

TEST(ContactParams, BenchmarkSet) {
  const auto tree =
      harness::ParamTree::from_file(set_path("contact-benchmark-manchester.toml"), "contact");
  const auto p = harness::load_contact_parameters(tree);
  EXPECT_NO_THROW(tree.require_all_used());
  EXPECT_DOUBLE_EQ(p.mounting.flange_back_distance, 1.360);
  EXPECT_DOUBLE_EQ(p.mounting.nominal_radius, 0.46);
}

TEST(ContactParams, InconsistentShearModulusIsRefusedWithItsLine) {
  std::ifstream in(set_path("contact-s1002-uic60.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find("G_m = 8.2e10");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 12, "G_m = 7.0e10");
  const auto tree = harness::ParamTree::from_string(text, "edited.toml", "contact");
  try {
    harness::load_contact_parameters(tree);
    FAIL() << "accepted";
  } catch (const harness::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("edited.toml:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("contact.material.G_m"));
  }
}

}  // namespace contact_params_test
