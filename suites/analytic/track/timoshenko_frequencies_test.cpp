// docs/model.md §10.1, §10.2: the model's modal matrices vs closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "model/track/flexible_track.hpp"
#include "model/track/rail_modal.hpp"
#include "model/track/sleeper_modal.hpp"
#include "reference/analytic/euler_free_free_beam.hpp"
#include "reference/analytic/pinned_pinned_frequency.hpp"
#include "reference/analytic/timoshenko_simply_supported.hpp"
#include "suites/support/rel_near.hpp"

namespace timoshenko_frequencies_test {

using namespace ttdyn::track;
namespace ref = ttdyn::reference;

// Both evaluate the same quadratic in ω² in double precision from independently written
// expressions; cancellation-free forms keep both within a few ulps, so 1e-9 leaves margin for the
// rounding of the model's matrix entries (b = κGA/ρI + EI/ρI·λ² is stored, and its bending
// part is 2.4e-7 of it for the lateral k = 1 mode: ~1e-16/2.4e-7 ≈ 4e-10).
constexpr double kTol = 1e-9;
// The model's √(G·K_r/(ρ·I_0)·λ_k²) and (kπ/l)·√(G·K_r/(ρ·I_0)): one formula, another order.
constexpr double kTorsionString = 1e-13;
// Free–free roots by Newton (model) and by bisection (reference) agree to ~1e-15.
constexpr double kFreeFreeRoots = 1e-12;

void check_family(const TimoshenkoModalFamily& fam, double I, double kappa, const char* what) {
  const RailParameters r;
  double worst = 0.0;
  for (int k = 1; k <= fam.modes(); ++k) {
    const auto f = ref::timoshenko_simply_supported(r.E, r.G, r.rho, r.A, I, kappa, fam.length(), k);
    const double eb = std::abs(fam.omega_bending(k) / f.bending - 1.0);
    const double es = std::abs(fam.omega_shear(k) / f.shear - 1.0);
    worst = std::max({worst, eb, es});
    ASSERT_LT(eb, kTol) << what << " bending k = " << k;
    ASSERT_LT(es, kTol) << what << " shear k = " << k;
  }
  ::testing::Test::RecordProperty(std::string(what) + "_worst_rel", std::to_string(worst * 1e12) + "e-12");
}

TEST(RailModal, TimoshenkoBothBranchesLateralAndVerticalMatchClosedForm) {
  const RailParameters r;
  const double L = 420.0;
  check_family(TimoshenkoModalFamily(r.E, r.G, r.rho, r.A, r.I_vertical, r.kappa_vertical, L, 1000),
               r.I_vertical, r.kappa_vertical, "vertical");
  check_family(TimoshenkoModalFamily(r.E, r.G, r.rho, r.A, r.I_lateral, r.kappa_lateral, L, 1000),
               r.I_lateral, r.kappa_lateral, "lateral");
}

TEST(RailModal, PaperMode1000FrequenciesAsInDesign) {
  // docs/model.md §6: 1000th bending modes 1.96 kHz (vertical), 1.05 kHz (lateral), torsion 0.97 kHz,
  // shear branches 5.7–14 kHz (quoted to 2–3 digits: 1 % tolerance).
  const RailParameters r;
  const TimoshenkoModalFamily v(r.E, r.G, r.rho, r.A, r.I_vertical, r.kappa_vertical, 420.0, 1000);
  const TimoshenkoModalFamily l(r.E, r.G, r.rho, r.A, r.I_lateral, r.kappa_lateral, 420.0, 1000);
  const TorsionModalFamily t(r.G, r.K_torsion, r.rho, r.I_polar, 420.0, 1000);
  const double hz = 1.0 / (2.0 * M_PI);
  EXPECT_NEAR(v.omega_bending(1000) * hz, 1960.0, 20.0);
  EXPECT_NEAR(l.omega_bending(1000) * hz, 1050.0, 11.0);
  EXPECT_NEAR(t.omega(1000) * hz, 970.0, 10.0);
  for (const auto* f : {&v, &l}) {
    for (int k : {1, 1000}) {
      EXPECT_GT(f->omega_shear(k) * hz, 5.6e3);
      EXPECT_LT(f->omega_shear(k) * hz, 14.2e3);
    }
  }
}

TEST(RailModal, TorsionMatchesStVenantString) {
  // ω_k = (kπ/l)·√(G·K_r/(ρ·I_0)): the torsion "string" of a hinged bar.
  const RailParameters r;
  const TorsionModalFamily t(r.G, r.K_torsion, r.rho, r.I_polar, 420.0, 1000);
  for (int k = 1; k <= 1000; ++k) {
    const double ref = k * M_PI / 420.0 * std::sqrt(r.G * r.K_torsion / (r.rho * r.I_polar));
    ASSERT_REL_NEAR(t.omega(k), ref, kTorsionString) << k;
  }
}

TEST(RailModal, PinnedPinnedReferenceValues) {
  // docs/model.md §10.5: ≈ 1.13 kHz vertical, ≈ 0.55 kHz lateral at 0.6 m (quoted to 2–3 digits).
  const RailParameters r;
  const double fv = ref::pinned_pinned_frequency_hz(r.E, r.G, r.rho, r.A, r.I_vertical,
                                                    r.kappa_vertical, 0.6);
  const double fl = ref::pinned_pinned_frequency_hz(r.E, r.G, r.rho, r.A, r.I_lateral,
                                                    r.kappa_lateral, 0.6);
  RecordProperty("pp_vertical_hz", std::to_string(fv));
  RecordProperty("pp_lateral_hz", std::to_string(fl));
  EXPECT_NEAR(fv, 1130.0, 15.0);
  EXPECT_NEAR(fl, 550.0, 10.0);
  // Shear and rotary inertia lower it below the Euler value.
  EXPECT_LT(fv, ref::pinned_pinned_frequency_euler_hz(r.E, r.rho, r.A, r.I_vertical, 0.6));
}

TEST(SleeperModal, FreeFreeFrequenciesMatchEulerBeam) {
  const SleeperParameters s;
  const SleeperModal m(s, 22);
  EXPECT_EQ(m.omega(0), 0.0);
  EXPECT_EQ(m.omega(1), 0.0);
  for (int j = 2; j < m.modes(); ++j) {
    const double f = m.omega(j) / (2.0 * M_PI);
    const double r = ref::free_free_frequency_hz(j - 1, s.E, s.I, s.mass_per_length, s.length);
    // Newton (model) and bisection (reference) roots agree to ~1e-15; 1e-12 leaves margin.
    EXPECT_REL_NEAR(f, r, kFreeFreeRoots) << "elastic mode " << j - 1;
  }
  // docs/model.md §6: first free–free bending mode 169.6 Hz.
  EXPECT_NEAR(m.omega(2) / (2.0 * M_PI), 169.6, 0.1);
}

TEST(SleeperModal, RootsAndCoefficientsMatchDesignTable) {
  const double al[] = {4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597};
  const double c[] = {0.982502215, 1.000777312, 0.999966450, 1.000001450, 0.999999937};
  for (int j = 1; j <= 5; ++j) {
    // Table quoted to 9 significant digits.
    EXPECT_NEAR(free_free_root(j), al[j - 1], 5e-8);
    EXPECT_NEAR(ref::free_free_alpha_l(j), al[j - 1], 5e-8);
    EXPECT_NEAR(free_free_shape_coefficient(j), c[j - 1], 5e-9);
  }
  // Beyond, α·l → (2k+1)π/2 (the design's "(2k−1)π/2" counting from the rigid modes).
  EXPECT_NEAR(free_free_root(10), 21.0 * M_PI / 2.0, 1e-9);
}

TEST(SleeperModal, ShapesAreMassNormalizedAndOrthogonal) {
  // ∫ μ Z_j Z_m dy = δ_jm over the whole length (the two half integrals added); Gauss–Legendre
  // with 128 points per half is exact to ~1e-13 for these smooth shapes.
  const SleeperParameters s;
  const SleeperModal m(s, 12);
  const Eigen::MatrixXd gram = s.mass_per_length * (m.half_gram(0) + m.half_gram(1));
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(12, 12)).cwiseAbs().maxCoeff(), 1e-10);
  // Symmetric modes (heave, 1st, 3rd elastic) split equally between halves; the roll mode's
  // integral over the left half is +√3/√M·l/4.
  EXPECT_NEAR(m.half_integral(0)[1], std::sqrt(3.0 / s.mass) * s.length / 4.0, 1e-13);
}

TEST(TrackFrequencies, HighestModeIsTheLateralShearBranchAndPaperDtIsStable) {
  TrackDiscretization d;
  TrackParameters p;
  d.window_length = 60.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = 143;  // same density as 1000 on 420 m
  FlexibleTrack t(p, d);
  EXPECT_NE(t.highest_mode_name().find("shear"), std::string::npos) << t.highest_mode_name();
  // ω·Δt ≈ 1.23 at Δt = 1.4e-5 s (docs/model.md §6); must pass, and 2.5e-5 s must be refused.
  EXPECT_NEAR(t.highest_omega() * 1.4e-5, 1.23, 0.05);
  EXPECT_NO_THROW(t.check_time_step(1.4e-5));
  EXPECT_THROW(t.check_time_step(2.5e-5), std::invalid_argument);
}

}  // namespace timoshenko_frequencies_test
