// Spectra (docs/model.md §8): units (published → SI in one place), continuity of the Chinese piecewise
// fits at their break points within the published rounding, band integrals against closed forms
// computed here independently of the model's quadrature, the German Ω → n conversion and the
// cross-level angle → rail-height factor.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "model/excitation/track_spectra.hpp"
#include "suites/support/rel_near.hpp"

namespace track_spectra_test {

namespace ex = ttdyn::excitation;
using ex::Component;

// The same formula in published units and in SI (× 1e-6 m²/mm²): round-off.
constexpr double kUnitConversion = 1e-14;
// The model's band quadrature against the closed-form integrals.
constexpr double kBandQuadrature = 1e-10;
// The German spectra's published forms and the n-form evaluated twice: round-off.
constexpr double kPublishedForm = 1e-14;

// ∫ A n^−k dn over [lo, hi] (k ≠ 1).
double power_law_integral(double A, double k, double lo, double hi) {
  return A * (std::pow(lo, 1 - k) - std::pow(hi, 1 - k)) / (k - 1);
}

TEST(ChineseSpectrum, PublishedUnitsAreConvertedToSi) {
  const ex::ChineseHsrSpectrum s;
  // Vertical profile, second segment (0.0187 < n < 0.0474): A = 3.5588e-3 mm²/(1/m), k = 1.9271.
  const double n = 0.03;
  EXPECT_REL_NEAR(s.psd(Component::vertical_profile, n), 1e-6 * 3.5588e-3 / std::pow(n, 1.9271),
                  kUnitConversion);
  // Gauge, last segment (n > 0.2938): A = 1.8778e-4, k = 4.5948.
  EXPECT_REL_NEAR(s.psd(Component::gauge, 0.4), 1e-6 * 1.8778e-4 / std::pow(0.4, 4.5948),
                  kUnitConversion);
}

TEST(ChineseSpectrum, ContinuousAtBreakPointsWithinPublishedRounding) {
  // The fits are continuous up to the rounding of the printed numbers: A to 5 significant digits
  // (relative ±0.5 in the last digit), k to 4 decimals (±5e-5, i.e. a relative ±5e-5·|ln n| in n^k)
  // and the break n_b to 4 decimals (±5e-5, moving the crossing by |k1 − k2|·5e-5/n_b).
  const ex::ChineseHsrSpectrum s;
  for (Component c : ex::all_components) {
    const auto& law = s.law(c);
    for (std::size_t i = 0; i < law.breaks.size(); ++i) {
      const double nb = law.breaks[i];
      const double left = law.A[i] / std::pow(nb, law.k[i]);
      const double right = law.A[i + 1] / std::pow(nb, law.k[i + 1]);
      auto a_round = [](double A) {
        const double e = std::floor(std::log10(A));
        return 0.5e-4 * std::pow(10.0, e) / A;
      };
      const double tol = a_round(law.A[i]) + a_round(law.A[i + 1]) + 2 * 5e-5 * std::abs(std::log(nb)) +
                         std::abs(law.k[i] - law.k[i + 1]) * 5e-5 / nb;
      EXPECT_LE(std::abs(right / left - 1.0), tol)
          << ex::component_name(c) << " at n = " << nb << " (mismatch " << right / left - 1.0 << ")";
    }
  }
}

TEST(ChineseSpectrum, BandVarianceMatchesClosedFormOfTheCoefficients) {
  // ∫ over 2–200 m (n = 0.005 … 0.5) of the piecewise power laws, evaluated segment by segment
  // in closed form; the same numbers were also computed by hand (python) when writing this test:
  // vertical 1.48914 mm², alignment 0.445947, cross-level 0.274093, gauge 0.118137 mm².
  const ex::ChineseHsrSpectrum s;
  const double hand[4] = {1.48914, 0.445947, 0.274093, 0.118137};
  for (Component c : ex::all_components) {
    const auto& law = s.law(c);
    double closed = 0.0, lo = 0.005;
    for (std::size_t i = 0; i < law.A.size(); ++i) {
      const double hi = i < law.breaks.size() ? law.breaks[i] : 0.5;
      closed += power_law_integral(law.A[i], law.k[i], lo, hi);
      lo = hi;
    }
    const double model = ex::band_variance(s, c, 0.005, 0.5);  // m²
    EXPECT_REL_NEAR(model, 1e-6 * closed, kBandQuadrature) << ex::component_name(c);
    EXPECT_NEAR(1e6 * model, hand[static_cast<std::size_t>(c)], 1e-5) << ex::component_name(c);
  }
}

// Independent closed forms of the German spectra's integrals over Ω (partial fractions):
//   ∫ dΩ/(Ω² + r²) = atan(Ω/r)/r,
//   Ωc²/((Ω²+r²)(Ω²+c²)) = Ωc²/(c² − r²)·[1/(Ω²+r²) − 1/(Ω²+c²)],
//   Ω²/Π_i(Ω² + r_i²) = Σ_i α_i/(Ω² + r_i²),  α_i = −r_i² / Π_{j≠i}(r_j² − r_i²).
double I1(double r, double a, double b) { return (std::atan(b / r) - std::atan(a / r)) / r; }
double two_pole(const ex::GermanSpectrumCoefficients& k, double A, double a, double b) {
  const double c2 = k.omega_c * k.omega_c, r2 = k.omega_r * k.omega_r;
  return A * c2 / (c2 - r2) * (I1(k.omega_r, a, b) - I1(k.omega_c, a, b));
}
double three_pole(const ex::GermanSpectrumCoefficients& k, double A, double a, double b) {
  const double r[3] = {k.omega_r, k.omega_c, k.omega_s};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    double prod = 1.0;
    for (int j = 0; j < 3; ++j)
      if (j != i) prod *= r[j] * r[j] - r[i] * r[i];
    sum += -r[i] * r[i] / prod * I1(r[i], a, b);
  }
  return A * k.omega_c * k.omega_c * sum;
}

TEST(GermanSpectrum, VarianceInCyclesPerMetreEqualsThePublishedOmegaForm) {
  // S_n(n) = 2π·S_Ω(2πn) must carry the same variance: ∫_{1/200}^{1/2} S_n dn = ∫_{2π/200}^{π} S_Ω dΩ.
  for (const char* name : {"german-low", "german-high"}) {
    const auto s = ex::make_track_spectrum(name);
    const auto& k = dynamic_cast<const ex::GermanSpectrum&>(*s).coefficients();
    const double a = 2 * M_PI / 200.0, b = M_PI;
    const double b2 = 4.0 * k.b * k.b;  // (2b)²: angle → rail-height difference
    const double expect[4] = {two_pole(k, k.A_v, a, b), two_pole(k, k.A_a, a, b),
                              b2 * three_pole(k, k.A_v / (k.b * k.b), a, b), three_pole(k, k.A_g, a, b)};
    for (Component c : ex::all_components)
      EXPECT_REL_NEAR(ex::band_variance(*s, c, 0.005, 0.5), expect[static_cast<std::size_t>(c)],
                      kBandQuadrature)
          << name << " " << ex::component_name(c);
  }
  // Hand check of the magnitude (python, same closed form): low-disturbance vertical profile
  // rms over 2–200 m = 3.2579 mm, cross-level angle 1.2322 mrad (→ 2b·θ = 1.8484 mm).
  const auto low = ex::make_track_spectrum("german-low");
  EXPECT_NEAR(1e3 * std::sqrt(ex::band_variance(*low, Component::vertical_profile, 0.005, 0.5)), 3.2579, 1e-4);
  EXPECT_NEAR(1e3 * std::sqrt(ex::band_variance(*low, Component::cross_level, 0.005, 0.5)), 1.8484, 1e-4);
}

TEST(GermanSpectrum, PublishedFormsAndCrossLevelAngleFactor) {
  const ex::GermanSpectrum s(ex::GermanSpectrumCoefficients::high_disturbance(), "german-high");
  const double W = 0.3;  // rad/m
  const double w2 = W * W, c2 = 0.8246 * 0.8246, r2 = 0.0206 * 0.0206, s2 = 0.438 * 0.438;
  EXPECT_REL_NEAR(s.S_v(W), 1.08e-6 * c2 / ((w2 + r2) * (w2 + c2)), kPublishedForm);
  EXPECT_REL_NEAR(s.S_a(W), 6.125e-7 * c2 / ((w2 + r2) * (w2 + c2)), kPublishedForm);
  EXPECT_REL_NEAR(s.S_c_angle(W), 1.08e-6 / 0.5625 * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2)),
                  kPublishedForm);
  EXPECT_REL_NEAR(s.S_g(W), 1.032e-7 * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2)),
                  kPublishedForm);
  const double n = W / (2 * M_PI);
  EXPECT_REL_NEAR(s.psd(Component::vertical_profile, n), 2 * M_PI * s.S_v(W), kPublishedForm);
  // Rails move by ∓b·θ_c, so the rail-height difference is 2b·θ_c: factor (2·0.75)² = 2.25.
  EXPECT_NEAR(s.psd(Component::cross_level, n) / (2 * M_PI * s.S_c_angle(W)), 2.25, 1e-13);
}

TEST(TrackSpectrum, UnknownNameIsRefusedNamingTheKey) {
  try {
    (void)ex::make_track_spectrum("american-6");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("irregularity.spectrum"), std::string::npos);
  }
}

}  // namespace track_spectra_test
