// The speed bound of vehicle cases (tools/harness/params/critical_speed.hpp): the closed form of the
// critical speed of a beam on an elastic foundation against the minimum of its phase velocity found
// numerically from the dispersion relation, and the lumped values of the shipped track worked by
// hand.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/harness/params/critical_speed.hpp"
#include "tools/harness/params/param_tree.hpp"
#include "tools/harness/params/track_params.hpp"
#include "suites/support/rel_near.hpp"

namespace critical_speed_test {

using namespace ttdyn::harness;

// Phase velocity of free waves exp(i(κx − ωt)) in EI·w'''' + m·ẅ + k·w = 0: m·ω² = EI·κ⁴ + k.
double phase_velocity(double EI, double k, double m, double kappa) {
  return std::sqrt((EI * std::pow(kappa, 4) + k) / m) / kappa;
}

// Golden-section search for the minimum over κ on [lo, hi] (c(κ) is unimodal: it falls as
// sqrt(k/m)/κ and rises as sqrt(EI/m)·κ).
double minimum_phase_velocity(double EI, double k, double m) {
  double lo = 1e-3, hi = 1e2;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (phase_velocity(EI, k, m, a) < phase_velocity(EI, k, m, b)) hi = b;
    else lo = a;
  }
  return phase_velocity(EI, k, m, 0.5 * (lo + hi));
}

// The search stops when the κ bracket is at round-off; c is flat at its minimum, so its value there
// is exact to ≈ (relative κ error)² — far below 1e-9.
constexpr double kSearchTolerance = 1e-9;

TEST(CriticalSpeed, ClosedFormIsTheMinimumPhaseVelocity) {
  // Rail-like (EI 6.6 MN·m², 46 MN/m², 827 kg/m) and two far-apart beams.
  const double cases[][3] = {{6.624e6, 4.6e7, 827.0}, {1.0, 1.0, 1.0}, {3.0e8, 2.0e5, 40.0}};
  for (const auto& c : cases) {
    const double closed = beam_on_foundation_critical_speed(c[0], c[1], c[2]);
    EXPECT_REL_NEAR(closed, minimum_phase_velocity(c[0], c[1], c[2]), kSearchTolerance);
  }
}

TEST(CriticalSpeed, ShippedTrackIsGovernedByLateralWaves) {
  const auto tree = ParamTree::from_file(
      std::string(TTDYN_SOURCE_DIR) + "/reference/data/params/ballast-track-chn60.toml",
      "track_structure");
  const CriticalSpeed c = track_critical_speed(load_track_parameters(tree));
  // By hand from ballast-track-chn60.toml: vertical k = (1/60e6 + 1/240e6 + 1/65e6)⁻¹/0.6
  // = 4.602e7 N/m², m = 60.64 + 118.5/0.6 + 341.3/0.6 = 827.0 kg/m, EI = 2.059e11·3.217e-5
  // → 739.7 km/h; lateral k = (1/30e6 + 1/25e6)⁻¹/0.6 = 2.273e7 N/m², m = 258.1 kg/m,
  // EI = 2.059e11·5.24e-6 → 705.1 km/h. Tolerance: the hand values' last digit.
  constexpr double kHandRounding = 0.1;  // km/h
  EXPECT_EQ(c.direction, "lateral");
  EXPECT_NEAR(c.speed * 3.6, 705.1, kHandRounding);
  EXPECT_NEAR(c.mass, 258.1, 0.1);
}

}  // namespace critical_speed_test
