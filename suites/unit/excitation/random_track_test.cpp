// Random-track synthesis (docs/model.md §8): seeded phases fixed by the standard's generator, the table
// against the direct trigonometric series (at nodes and between them, with the Hermite error
// bound), determinism, the per-rail sign convention, periodicity, and parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include "model/excitation/rail_combination.hpp"
#include "model/excitation/random_track.hpp"
#include "model/excitation/seeded_phases.hpp"

namespace ex = ttdyn::excitation;
using ex::Component;

namespace {
ex::RandomTrackSettings settings(std::uint64_t seed, double length = 2000.0) {
  ex::RandomTrackSettings s;
  s.seed = seed;
  s.length = length;
  return s;
}
double rms(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v * v;
  return std::sqrt(m / static_cast<double>(x.size()));
}
}  // namespace

TEST(SeededPhases, MappingIsTheTop53BitsOfTheStandardGenerator) {
  // C++ [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489) is
  // 9981545732273789042 on every conforming implementation; the mapping is ours.
  ex::SeededPhases p(5489);
  for (int i = 0; i < 9999; ++i) (void)p.next_unit();
  EXPECT_EQ(p.next_unit(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
  ex::SeededPhases q(1);
  for (int i = 0; i < 1000; ++i) {
    const double u = q.next_unit();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(RandomTrack, TableNodesAreTheDirectSeries) {
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack t(spec, settings(11));
  EXPECT_EQ(t.period(), 2048.0);  // 8192 samples of 0.25 m ≥ 2000 m
  for (Component c : ex::all_components) {
    const auto& h = t.series(c);
    const double scale = rms(t.samples(c));
    for (std::size_t j = 0; j < t.table_size(); j += 997) {
      const double s = static_cast<double>(j) * t.ds();
      // The inverse FFT and the direct sum differ by rounding only: ~1e-13 of the rms for
      // ~2000 harmonics (errors of single cos evaluations at arguments up to 2π·0.5·2048).
      EXPECT_NEAR(t.samples(c)[j], h.value(s), 1e-10 * scale) << ex::component_name(c) << " j=" << j;
      EXPECT_NEAR(t.slopes(c)[j], h.slope(s), 1e-10 * rms(t.slopes(c))) << ex::component_name(c);
    }
  }
}

TEST(RandomTrack, HermiteTableAgainstDirectSeriesWithinTheBound) {
  // Between nodes the table differs from the series by the Hermite remainder; the bound
  // Σ a_m(κ_m h)⁴/384 is stated in random_track.hpp. Reported: the actual error relative to the rms.
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack t(spec, settings(3));
  std::mt19937_64 pick(99);
  for (Component c : {Component::vertical_profile, Component::gauge}) {
    const auto& h = t.series(c);
    const double bound = t.interpolation_error_bound(c);
    double worst = 0.0;
    for (int i = 0; i < 300; ++i) {
      const double s = 2000.0 * static_cast<double>(pick() >> 11) * 0x1.0p-53;
      const auto w = t.at(s);
      // vertical_profile = (z_L + z_R)/2, gauge = y_R − y_L (rail_combination.hpp)
      const double table = c == Component::vertical_profile ? 0.5 * (w.left.vertical + w.right.vertical)
                                                            : w.right.lateral - w.left.lateral;
      worst = std::max(worst, std::abs(table - h.value(s)));
    }
    EXPECT_LE(worst, bound) << ex::component_name(c);
    // The worst case (all short harmonics in phase) is small against the signal at ds = 0.25 m:
    // 1.8e-3 of the rms for the vertical profile, 2.1e-3 for the flatter gauge spectrum; the
    // observed errors are ~10× below it (printed).
    EXPECT_LT(bound, 2.5e-3 * rms(t.samples(c))) << ex::component_name(c);
    std::printf("  %s: max |table − series| = %.3e m = %.2e of rms (bound %.3e m)\n",
                ex::component_name(c), worst, worst / rms(t.samples(c)), bound);
  }
}

TEST(RandomTrack, TableSlopeIsTheSeriesSlopeAndItsOwnDerivative) {
  const ex::GermanSpectrum spec(ex::GermanSpectrumCoefficients::low_disturbance(), "german-low");
  const ex::RandomTrack t(spec, settings(5));
  const auto& h = t.series(Component::alignment);
  const double slope_rms = rms(t.slopes(Component::alignment));
  // Points off the nodes (s/ds never an integer): across a node the Hermite curvature jumps, and a
  // central difference straddling it has a first-order error h·Δf''/4.
  for (double s = 13.13; s < 1900.0; s += 97.3) {
    const auto w = t.at(s);
    const double a = 0.5 * (w.left.d_lateral_ds + w.right.d_lateral_ds);
    // Hermite slope error ≤ Σ a κ (κh)³·√3/216; for this spectrum ≲ 1e-3 of the slope rms.
    EXPECT_NEAR(a, h.slope(s), 2e-3 * slope_rms) << "s = " << s;
    // C¹ table: its slope is the derivative of its value (central difference, h = 1e-4 m: the
    // truncation h²·f'''/6 of the cubic is < 1e-12, rounding 1e-16·|z|/h ≈ 1e-15).
    const double fd = (t.at(s + 1e-4).left.vertical - t.at(s - 1e-4).left.vertical) / 2e-4;
    EXPECT_NEAR(w.left.d_vertical_ds, fd, 1e-6 * rms(t.slopes(Component::vertical_profile)));
  }
}

TEST(RandomTrack, SameSeedIsBitIdenticalDifferentSeedsDiffer) {
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack a(spec, settings(42)), b(spec, settings(42)), c(spec, settings(43));
  const auto& na = a.table().nodes();
  const auto& nb = b.table().nodes();
  ASSERT_EQ(na.size(), nb.size());
  EXPECT_EQ(std::memcmp(na.data(), nb.data(), na.size() * sizeof(na[0])), 0);
  // Independent phases: the correlation of the two vertical profiles is ~N(0, 1/dof) with ~40
  // effective degrees of freedom over 2 km of 50–200 m waves, so |r| < 0.6 is > 3.5σ.
  const auto& x = a.samples(Component::vertical_profile);
  const auto& y = c.samples(Component::vertical_profile);
  double xy = 0, xx = 0, yy = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    xy += x[j] * y[j];
    xx += x[j] * x[j];
    yy += y[j] * y[j];
  }
  EXPECT_LT(std::abs(xy / std::sqrt(xx * yy)), 0.6);
  EXPECT_NE(x[100], y[100]);
}

TEST(RandomTrack, RailsFollowTheStatedSignConvention) {
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack t(spec, settings(8));
  for (std::size_t j = 0; j < t.table_size(); j += 501) {
    const auto& n = t.table().nodes()[j];
    const double p = t.samples(Component::vertical_profile)[j], a = t.samples(Component::alignment)[j];
    const double c = t.samples(Component::cross_level)[j], g = t.samples(Component::gauge)[j];
    EXPECT_DOUBLE_EQ(n.z_left, p - 0.5 * c);
    EXPECT_DOUBLE_EQ(n.z_right, p + 0.5 * c);
    EXPECT_DOUBLE_EQ(n.y_left, a - 0.5 * g);
    EXPECT_DOUBLE_EQ(n.y_right, a + 0.5 * g);
  }
  // Physical meaning (z down, y right): a positive cross-level lifts the left rail (like a cant
  // φ_se > 0), a positive gauge irregularity widens the track.
  ex::RailIrregularity L, R;
  ex::rails_from_components({0.0, 0.0, 0.002, 0.001}, {}, L, R);
  EXPECT_LT(L.vertical, R.vertical);    // left rail higher (smaller z)
  EXPECT_DOUBLE_EQ(R.vertical - L.vertical, 0.002);
  EXPECT_LT(L.lateral, 0.0);            // left rail moves left,
  EXPECT_GT(R.lateral, 0.0);            // right rail moves right: wider
  const auto back = ex::components_from_rails(L.vertical, R.vertical, L.lateral, R.lateral);
  EXPECT_DOUBLE_EQ(back.cross_level, 0.002);
  EXPECT_DOUBLE_EQ(back.gauge, 0.001);
}

TEST(RandomTrack, PeriodicTableWrapsSmoothly) {
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack t(spec, settings(2, 500.0));
  const double P = t.period();
  for (double s : {0.0, 0.1, 37.77, P - 0.01}) {
    EXPECT_NEAR(t.at(s + P).left.vertical, t.at(s).left.vertical, 1e-15);
    EXPECT_NEAR(t.at(s - P).right.lateral, t.at(s).right.lateral, 1e-15);
  }
  // Across the wrap the table is the series (which is P-periodic): value just before P.
  const double s = P - 0.1;
  EXPECT_NEAR(t.at(s).left.vertical,
              t.series(Component::vertical_profile).value(s) - 0.5 * t.series(Component::cross_level).value(s),
              t.interpolation_error_bound(Component::vertical_profile) +
                  t.interpolation_error_bound(Component::cross_level));
}

TEST(RandomTrack, RefusesBadSettingsNamingTheKey) {
  const ex::ChineseHsrSpectrum spec;
  auto s = settings(1);
  s.ds = 0.6;  // > 2 m / 4
  try {
    ex::RandomTrack t(spec, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("irregularity.ds"), std::string::npos);
  }
  s = settings(1);
  s.min_wavelength = 300.0;
  EXPECT_THROW(ex::RandomTrack(spec, s), std::invalid_argument);
  s = settings(1, -5.0);
  EXPECT_THROW(ex::RandomTrack(spec, s), std::invalid_argument);
}
