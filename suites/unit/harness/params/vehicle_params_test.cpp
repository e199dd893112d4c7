// The crh380a parameter set and its loader (docs/model.md §4.1).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "suites/unit/vehicle/vehicle_fixture.hpp"
#include "tools/harness/input_error.hpp"

namespace vehicle_params_test {

using namespace ttdyn;

std::string set_text() {
  std::ifstream in(std::string(TTDYN_SOURCE_DIR) + "/reference/data/params/crh380a.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VehicleParams, Crh380aValuesOfDesign41) {
  const auto p = vehicle::vtest::crh380a();  // reads every key (require_all_used inside)
  EXPECT_EQ(p.carbody.mass, 40840.0);
  EXPECT_EQ(p.carbody.Iz, 1.5722e6);
  EXPECT_EQ(p.bogie.Iz, 2280.0);
  EXPECT_TRUE(p.bogie_inertia_placeholder);
  EXPECT_EQ(p.wheelset.Iy, 123.0);
  EXPECT_DOUBLE_EQ(p.contact_half_distance(), 0.7465);  // (1353 + 2·70)/2 mm
  EXPECT_EQ(p.primary_kz, 1.176e6);
  EXPECT_EQ(p.yaw_damper.series_stiffness, 8.82e6);
  EXPECT_EQ(p.lateral_damper.c2, 24.6e3);
  ASSERT_EQ(p.bump_stop.deflection_beyond.size(), 5u);
  EXPECT_NEAR(p.bump_stop.deflection_beyond.back(), 0.028, 1e-15);  // 48 mm − 20 mm
  EXPECT_TRUE(p.maxwell_dampers);
  // P0 = (Mc + 2Mb + 4Mw)·g/8 = 64.7 kN (docs/model.md §4.1), to the 3 digits given.
  EXPECT_NEAR(p.static_wheel_load(), 64.7e3, 0.05e3);
  // The yaw damper's relaxation time C1/K_s = 0.28 s quoted in docs/model.md §4.
  EXPECT_NEAR(p.yaw_damper.c1 / p.yaw_damper.series_stiffness, 0.278, 0.001);
}

TEST(VehicleParams, UnknownKeyIsReported) {
  const auto tree = harness::ParamTree::from_string(set_text() + "\n[extra]\nfoo = 1.0\n",
                                                    "crh380a+extra.toml", "vehicle");
  harness::load_vehicle_parameters(tree, "vehicle");
  EXPECT_THROW(tree.require_all_used(), harness::InputError);
}

TEST(VehicleParams, BadValueNamesTheKey) {
  std::string text = set_text();
  const auto pos = text.find("clearance = 0.020");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 17, "clearance = 0.030");  // beyond the first table entry (26 mm)
  const auto tree = harness::ParamTree::from_string(text, "bad.toml", "vehicle");
  try {
    harness::load_vehicle_parameters(tree, "vehicle");
    FAIL() << "expected InputError";
  } catch (const harness::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("total_deflection"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
}

}  // namespace vehicle_params_test
