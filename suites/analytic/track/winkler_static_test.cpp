// docs/model.md §10.4: static rail deflection under one wheel load per rail vs the Winkler/Zimmermann
// beam with the series pad–ballast–subgrade stiffness per spacing as the foundation modulus.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "model/track/flexible_track.hpp"
#include "reference/analytic/winkler_beam.hpp"
#include "suites/support/rel_near.hpp"

namespace winkler_static_test {

using namespace ttdyn::track;
namespace ref = ttdyn::reference;

constexpr double kWheelLoad = 64.7e3;  // N, static wheel load (docs/model.md §10.4)

// Discrete supports and flexible sleepers against a continuous foundation: the 5 %.
constexpr double kDiscreteSupport = 0.05;
// Euler rail on rigid sleepers: only the supports' discreteness (≈ 1 %, docs/model.md §10.4) is left.
constexpr double kEulerOnRigidSleepers = 0.015;
// Modal truncation: 1000 modes within 2.5 % of 2000 at mid-span (measured 2.0 %).
constexpr double kMidSpanModes = 0.025;
// Modal truncation: 1000 modes within 0.5 % of 2000 over a sleeper (measured 0.3 %).
constexpr double kOverSleeperModes = 5e-3;
// Windows far longer than 1/β ≈ 0.9 m at the same modal density give the same deflection.
constexpr double kWindowLength = 1e-3;

struct Result {
  double z = 0.0;
  int iterations = 0;
};

// Rail deflection under the load(s) at the window centre; `between` puts the load at mid-span
// between two sleepers, otherwise over a sleeper. `both_rails`: a wheelset (the same load on both
// rails) so the sleeper does not roll.
Result static_deflection(double window, int modes, bool shear, bool between, bool both_rails,
                         const TrackParameters& p = {}, int sleeper_modes = 6) {
  TrackDiscretization d;
  d.sleeper_modes = sleeper_modes;
  d.window_length = window;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = modes;
  d.ballast_shear = shear;
  const double xi = 0.5 * window;  // a whole number of spacings from the rear end when N is even
  FlexibleTrackOptions o;
  o.initial_offset = between ? 0.5 * p.sleeper.spacing : 0.0;
  FlexibleTrack t(p, d, o);
  std::vector<LoadPoint> pts{{Rail::left, xi}};
  if (both_rails) pts.push_back({Rail::right, xi});
  t.set_load_points(pts);
  for (int j = 0; j < t.load_point_count(); ++j) t.set_load(j, {kWheelLoad, 0.0, 0.0});
  Vec x = Vec::Zero(t.dofs());
  const auto rep = t.static_equilibrium(0.0, x);
  const Vec v = Vec::Zero(t.dofs());
  return {t.rail_motion(0, x, v).pose.z, rep.iterations};
}

double winkler_w0() {
  const TrackParameters p;
  const double kseat = ref::series_stiffness(
      {p.fastener.K_vertical, p.ballast.K_sleeper, p.ballast.K_subgrade});
  const double k = kseat / p.sleeper.spacing;
  return ref::winkler_deflection(kWheelLoad, k, p.rail.E * p.rail.I_vertical, 0.0);
}

// The full model (Timoshenko rail, elastic sleepers) at the paper's discretization, 1000 modes on
// 420 m.
TEST(WinklerStatic, ShearCouplingOffWithinFivePercentBetweenAndOverSleepers) {
  const double w0 = winkler_w0();
  const auto t0 = std::chrono::steady_clock::now();
  const Result mid = static_deflection(420.0, 1000, false, true, true);
  const Result over = static_deflection(420.0, 1000, false, false, true);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[winkler] w0 = " << w0 * 1e3 << " mm; model mid-span " << mid.z * 1e3
            << " mm (" << mid.iterations << " CG it), over sleeper " << over.z * 1e3 << " mm ("
            << over.iterations << " CG it); " << secs << " s for both\n";
  // The discrete support and the flexible sleeper differ from a continuous Winkler foundation by
  // a few per cent (docs/model.md §10.4); the bound is 5 %.
  EXPECT_REL_NEAR(mid.z, w0, kDiscreteSupport);
  EXPECT_REL_NEAR(over.z, w0, kDiscreteSupport);
  // Mid-span is softer than over a sleeper.
  EXPECT_GT(mid.z, over.z);
}

TEST(WinklerStatic, EulerRailOnRigidSleepersAgreesWithinOnePercent) {
  // The Winkler beam is Euler–Bernoulli on a continuous, locally reacting foundation. Taking the
  // model to the same assumptions — rail shear stiffness κGA → ∞ (G × 1e3: κ is a section's shear
  // area ratio, at most 1, model/track/track_parameter_fields.cpp) and rigid sleepers
  // (heave and roll only) — leaves only the discreteness of the supports, which docs/model.md §10.4
  // puts at ≈ 1 %: assert 1.5 %, with 2000 modes (converged over a sleeper to 0.3 %).
  TrackParameters euler;
  euler.rail.G *= 1e3;
  const double w0 = winkler_w0();
  const double mid = static_deflection(420.0, 2000, false, true, true, euler, 2).z;
  const double over = static_deflection(420.0, 2000, false, false, true, euler, 2).z;
  const double mid_flex = static_deflection(420.0, 2000, false, true, true, euler, 6).z;
  const double mid_full = static_deflection(420.0, 2000, false, true, true).z;
  std::cout << "[winkler] 2000 modes, shear coupling off: Euler rail + rigid sleeper mid "
            << mid * 1e3 << " mm, over " << over * 1e3 << " mm; + elastic sleeper modes "
            << mid_flex * 1e3 << " mm; + Timoshenko shear (full model) " << mid_full * 1e3
            << " mm; Winkler " << w0 * 1e3 << " mm\n";
  EXPECT_REL_NEAR(mid, w0, kEulerOnRigidSleepers);
  EXPECT_REL_NEAR(over, w0, kEulerOnRigidSleepers);
  // Each added flexibility softens the track.
  EXPECT_GT(mid_flex, mid);
  EXPECT_GT(mid_full, mid_flex);
}

TEST(WinklerStatic, ShearCouplingStiffensTheTrack) {
  const double w0 = winkler_w0();
  const Result off = static_deflection(420.0, 1000, false, true, true);
  const Result on = static_deflection(420.0, 1000, true, true, true);
  const Result one_rail = static_deflection(420.0, 1000, true, true, false);
  const double change = on.z / off.z - 1.0;
  std::cout << "[winkler] mid-span, wheelset load: shear off " << off.z * 1e3 << " mm, on "
            << on.z * 1e3 << " mm (" << change * 100.0 << " %); one rail loaded, shear on "
            << one_rail.z * 1e3 << " mm; Winkler " << w0 * 1e3 << " mm\n";
  // docs/model.md §10.4 quotes ≈ −7 %: the shear springs spread the load over more blocks. We assert
  // the sign and a band of −3 … −15 % (the value depends on the block model) and report it.
  EXPECT_LT(change, -0.03);
  EXPECT_GT(change, -0.15);
}

TEST(WinklerStatic, ConvergenceInModesAndWindowLength) {
  // Modal truncation is a Ritz approximation: fewer modes give a stiffer rail, so the deflection
  // grows monotonically with the mode count. Below M = N (700 sleepers) the sleeper grid does not
  // alias and the support acts like a continuous foundation (mid-span = over sleeper); the
  // between-sleeper bending is resolved only for M ≳ 2N, and the Timoshenko shear kink under a
  // point load converges like 1/M (tail Σ 2/(l·κGA·λ_k²)). The window length does not matter once the
  // window is far longer than 1/β ≈ 0.9 m (same modal density: within 0.1 %).
  std::cout << "[convergence] window_m,modes,shear,z_mid_mm,z_over_mm\n";
  std::vector<double> mid, over;
  for (int m : {250, 500, 1000, 2000, 4000}) {
    mid.push_back(static_deflection(420.0, m, true, true, true).z);
    over.push_back(static_deflection(420.0, m, true, false, true).z);
    const double mo = static_deflection(420.0, m, false, true, true).z;
    const double oo = static_deflection(420.0, m, false, false, true).z;
    std::cout << "[convergence] 420," << m << ",on," << mid.back() * 1e3 << "," << over.back() * 1e3
              << "\n[convergence] 420," << m << ",off," << mo * 1e3 << "," << oo * 1e3 << "\n";
  }
  for (std::size_t i = 1; i < mid.size(); ++i) {
    EXPECT_GT(mid[i], mid[i - 1]);
    EXPECT_GT(over[i], over[i - 1]);
  }
  // Beyond 2N the increments shrink (1/M regime), and the paper's 1000 modes are within 2.5 %
  // of 2000 at mid-span, 0.5 % over a sleeper (measured: 2.0 %, 0.3 %).
  EXPECT_LT(mid[4] - mid[3], 0.75 * (mid[3] - mid[2]));
  EXPECT_REL_NEAR(mid[2], mid[3], kMidSpanModes);
  EXPECT_REL_NEAR(over[2], over[3], kOverSleeperModes);
  const double z420 = mid[2];
  for (double L : {60.0, 120.0, 240.0}) {
    const int m = static_cast<int>(std::lround(1000.0 * L / 420.0));
    const double zm = static_deflection(L, m, true, true, true).z;
    std::cout << "[convergence] " << L << "," << m << ",on," << zm * 1e3 << ",\n";
    EXPECT_REL_NEAR(zm, z420, kWindowLength) << L;
  }
}

}  // namespace winkler_static_test
