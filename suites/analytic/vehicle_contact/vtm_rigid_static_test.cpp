// The car on the profile contact (S1002/UIC60, vehicle mounting) at static equilibrium on rigid
// tangent track (issue 4, docs/model.md §7.3, §10.11): wheel loads sum to the weight and each is P0.
#include <gtest/gtest.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "suites/support/read_back.hpp"
#include "suites/support/rel_near.hpp"

namespace vtm_rigid_static_test {

using namespace ttdyn::harness;

constexpr double kTotalWeight = 1e-12;  // the same masses times g, summed in another order
constexpr double kWheelLoadSum = 1e-9;  // the bound; Newton converges to round-off level
// A wheel's load against P0 = weight/8: the car body's pitch shares the load unevenly by ~1e-4 only.
constexpr double kWheelLoadIsP0 = 5e-3;

TEST(VtmRigidStatic, WheelLoadsSumToTheWeightAndEachIsP0) {
  const auto c = load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/VTM-rigid-tangent-quick.toml");
  const auto r = static_vehicle_case(c);
  // P0 = (Mc + 2Mb + 4Mw)·g/8 from the parameter set (≈ 64.7 kN, docs/model.md §4.1).
  const auto mass = [&](const char* key) { return c.tree.number(key, ttdyn::test::kReadBack); };
  const double mc = mass("vehicle.carbody.mass"), mb = mass("vehicle.bogie.mass"),
               mw = mass("vehicle.wheelset.mass");
  const double g = 9.81;  // VehicleParameters::gravity default (the set has no gravity key)
  const double weight = (mc + 2 * mb + 4 * mw) * g;
  EXPECT_REL_NEAR(r.total_weight, weight, kTotalWeight);
  // Sum of wheel loads: the residual bound 1e-9 of each body's weight bounds this to ~1e-8; the
  // issue asks 1e-9 relative, which Newton's round-off-level convergence meets.
  EXPECT_REL_NEAR(r.wheel_load_sum, weight, kWheelLoadSum);
  ASSERT_EQ(r.wheel_loads.size(), 1u);
  for (int w = 0; w < 4; ++w)
    for (int s = 0; s < 2; ++s)
      EXPECT_REL_NEAR(r.wheel_loads[0][w][s], weight / 8.0, kWheelLoadIsP0)
          << "ws" << w + 1 << " side " << s;
  EXPECT_NEAR(weight / 8.0, 64.7e3, 0.05e3);
  EXPECT_LE(r.max_relative_residual, r.bound);
}

}  // namespace vtm_rigid_static_test
