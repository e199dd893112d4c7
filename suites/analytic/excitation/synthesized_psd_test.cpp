// The synthesized random track's PSD matches its target spectrum (issue 8 must-show, docs/model.md §8):
// third-octave band averages of a Welch estimate within 20 % of the target's band mean, and the
// RMS over the 2–200 m band within 10 % of sqrt(∫_band S dn), for all three spectra and every
// component. Also: the estimator itself obeys Parseval on a pure harmonic.
//
// Sample and estimator: 262 144 m at ds = 0.5 m (2^19 samples; ds = λ_min/4 is allowed and halves
// the memory), Welch with Hann segments of 4096 m and 50 % overlap → K = 127 segments. For Gaussian
// data the normalized variance of one bin is ≈ 1.06/K (σ = 9.1 %); the lowest third-octave band
// (0.00625–0.0079 1/m) holds 7 bins, the others more, so σ of a band mean is ≤ 9.1 %/√7·1.2
// (adjacent Hann bins correlate) ≈ 4.1 %: the 20 % tolerance is ≈ 5σ for the worst band, so a pass
// is not luck (observed: ≤ 2.5 % — lower than the Gaussian estimate because the harmonics' amplitudes
// are deterministic, only their phases are random) and a factor-of-2 error in the PSD (a two-sided/one-sided mix-up) or 2π (rad/m vs
// cycles/m) cannot pass. The synthesized phases are the only randomness; the seed is fixed.
#include <gtest/gtest.h>

#include <cmath>

#include "model/excitation/random_track.hpp"
#include "model/excitation/track_spectra.hpp"
#include "tools/harness/excitation/irregularity_report.hpp"
#include "tools/harness/excitation/welch_psd.hpp"
#include "suites/support/rel_near.hpp"

namespace ex = ttdyn::excitation;
namespace hn = ttdyn::harness;

namespace synthesized_psd_test {

// The 10 % for the RMS over the 2–200 m band against sqrt(∫_band S dn).
constexpr double kBandRms = 0.10;
// A 20 km sample holds ~200 independent 100 m-scale waves: its RMS scatters by a few per cent.
constexpr double kShortSampleRms = 0.10;

void check_spectrum(const char* name, std::uint64_t seed) {
  const auto spectrum = ex::make_track_spectrum(name);
  ex::RandomTrackSettings st;
  st.ds = 0.5;
  st.length = 262144.0;
  st.seed = seed;
  const ex::RandomTrack track(*spectrum, st);
  ASSERT_EQ(track.table_size(), 524288u);
  hn::ComponentSamples smp;
  smp.ds = st.ds;
  for (ex::Component c : ex::all_components) smp.x[static_cast<std::size_t>(c)] = track.samples(c);
  const auto r = hn::analyse_irregularity(smp, spectrum.get(), 2.0, 200.0, 8192);
  EXPECT_EQ(r.segments, 127u);
  ASSERT_EQ(r.bands.size(), 18u);  // 0.00625 … 0.4 1/m in third octaves
  double worst = 0.0;
  for (ex::Component c : ex::all_components) {
    const auto i = static_cast<std::size_t>(c);
    for (const auto& b : r.bands) {
      ASSERT_GE(b.bins, 7u);
      const double rel = b.estimate[i] / b.target[i] - 1.0;
      worst = std::max(worst, std::abs(rel));
      EXPECT_LE(std::abs(rel), 0.20) << name << " " << ex::component_name(c) << " band " << b.n_lo
                                     << "–" << b.n_hi << " 1/m";
    }
    EXPECT_REL_NEAR(r.rms[i], r.target_rms[i], kBandRms) << name << " " << ex::component_name(c);
    // The series carries exactly the band's variance over one period (random_track.hpp).
    EXPECT_NEAR(track.target_variance(c), r.target_rms[i] * r.target_rms[i], 1e-12 * track.target_variance(c));
  }
  std::printf("  %s: worst band deviation %.1f %%; rms/target vertical %.4f, cross-level %.4f\n", name,
              100.0 * worst, r.rms[0] / r.target_rms[0], r.rms[2] / r.target_rms[2]);
}

TEST(SynthesizedTrack, ChinesePsdMatchesTarget) { check_spectrum("chinese-hsr", 2014); }
TEST(SynthesizedTrack, GermanLowPsdMatchesTarget) { check_spectrum("german-low", 7); }
TEST(SynthesizedTrack, GermanHighPsdMatchesTarget) { check_spectrum("german-high", 8); }

TEST(SynthesizedTrack, ShortSampleRmsIsNearTheSpectrumIntegral) {
  // A 20 km sample (shorter than its 32 km period) of the Chinese spectrum: the RMS over 2–200 m
  // within 10 % of sqrt(∫S) for five seeds. Over 20 km the vertical profile has ~200 independent
  // 100 m-scale waves, so the sample RMS scatters by a few per cent.
  const ex::ChineseHsrSpectrum spec;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ex::RandomTrackSettings st;
    st.length = 20000.0;
    st.seed = seed;
    const ex::RandomTrack track(spec, st);
    for (ex::Component c : ex::all_components) {
      const auto& x = track.samples(c);
      const std::size_t n = static_cast<std::size_t>(20000.0 / st.ds);
      double ms = 0.0;
      for (std::size_t j = 0; j < n; ++j) ms += x[j] * x[j];
      EXPECT_REL_NEAR(std::sqrt(ms / static_cast<double>(n)), std::sqrt(track.target_variance(c)),
                      kShortSampleRms)
          << "seed " << seed << " " << ex::component_name(c);
    }
  }
}

TEST(WelchPsd, ParsevalOnAPureHarmonic) {
  // A cosine of amplitude a at a bin frequency: Σ P·Δn = a²/2 (one-sided, Hann, DC removed).
  // Exact up to rounding because the Hann window's leakage stays within ±1 bin of the line.
  const double ds = 0.25, a = 3e-3;
  const std::size_t L = 1024;
  std::vector<double> x(16 * L);
  const double n0 = 37.0 / (static_cast<double>(L) * ds);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = a * std::cos(2 * M_PI * n0 * static_cast<double>(i) * ds + 0.3);
  const auto p = hn::welch_psd(x, ds, L);
  double var = 0.0;
  for (double v : p.psd) var += v * p.dn;
  EXPECT_NEAR(var, 0.5 * a * a, 1e-12 * a * a);
  EXPECT_EQ(p.segments, 31u);
  // The line sits in bin 37 (index 36; bin j is at index j − 1). Hann window: the DFT of w·cos at
  // a bin frequency is ½ on the line and −¼ on each neighbour, so P(37) = 4·P(36) = 4·P(38).
  EXPECT_NEAR(p.n[36], n0, 1e-15);
  EXPECT_NEAR(p.psd[36] / p.psd[35], 4.0, 1e-9);
  EXPECT_NEAR(p.psd[36] / p.psd[37], 4.0, 1e-9);
}

}  // namespace synthesized_psd_test
