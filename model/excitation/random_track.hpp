#pragma once
// A random track synthesized from a one-sided PSD by a trigonometric series with seeded uniform
// random phases (docs/model.md §8):
//
//   x_c(s) = Σ_m a_m·cos(2π·n_m·s + θ_m),   a_m = sqrt(2·∫_cell_m S_c(n) dn) ≈ sqrt(2·S_c(n_m)·Δn)
//
// for each component c (vertical profile, alignment, cross-level, gauge — track_spectra.hpp),
// with n_m = m·Δn, Δn = 1/P, over the band [1/max_wavelength, 1/min_wavelength]. Each harmonic
// stands for the cell [n_m − Δn/2, n_m + Δn/2] clipped to the band; using the cell integral instead
// of S(n_m)·Δn makes Σ a_m²/2 equal ∫_band S dn exactly (the midpoint form is the same to O(Δn²)
// inside the band but misses up to half a cell at each edge — 6 % of the vertical-profile variance
// at the 200 m edge for a 4 km period).
//
// Period and table: P = N·ds with N the smallest power of two such that P ≥ max(length,
// max_wavelength); the series is P-periodic, so the track is defined for every s and repeats only
// after P ≥ the requested length. The series is evaluated on the grid s_j = j·ds exactly (an inverse
// FFT of the harmonics, one for values and one for slopes) and interpolated between nodes by cubic
// Hermite (sampled_irregularity.hpp); interpolation_error_bound() gives the worst-case difference
// from the direct series.
//
// Determinism: phases come from std::mt19937_64(seed) mapped by hand (seeded_phases.hpp), drawn in
// the order vertical_profile, alignment, cross_level, gauge, each by ascending n_m. The same seed,
// band, length and ds give bit-identical tracks on a machine; across machines the phases are
// identical and the samples agree to the rounding of the platform's cos/sin inside the FFT.
// Changing the band, length or ds changes the harmonics and therefore the whole track.
#include <array>
#include <cstdint>
#include <vector>

#include "model/excitation/sampled_irregularity.hpp"
#include "model/excitation/track_spectra.hpp"

namespace ttdyn::excitation {

struct RandomTrackSettings {
  double min_wavelength = 2.0;    // m, shortest wave of the band
  double max_wavelength = 200.0;  // m, longest wave of the band
  double length = 1000.0;         // m, the track does not repeat within this length
  double ds = 0.25;               // m, table spacing; ≤ min_wavelength/4
  std::uint64_t seed = 1;
  // Throws std::invalid_argument naming irregularity.band / .length / .ds.
  void validate() const;
};

struct HarmonicSeries {
  std::vector<double> n;          // cycles/m
  std::vector<double> amplitude;  // m
  std::vector<double> phase;      // rad
  // The direct sums (slow: O(harmonics) per call; for tests and audits).
  double value(double s) const;
  double slope(double s) const;
};

class RandomTrack final : public Irregularity {
 public:
  RandomTrack(const TrackSpectrum& spectrum, const RandomTrackSettings& settings);

  WheelsetIrregularity at(double s) const noexcept override { return table_.at(s); }

  const SampledIrregularity& table() const { return table_; }
  const HarmonicSeries& series(Component c) const { return series_[idx(c)]; }
  // Component c and its slope at s_j = j·ds, j = 0..table_size()−1 (exact series values).
  const std::vector<double>& samples(Component c) const { return samples_[idx(c)]; }
  const std::vector<double>& slopes(Component c) const { return slopes_[idx(c)]; }
  std::size_t table_size() const { return samples_[0].size(); }
  double period() const { return period_; }
  double ds() const { return settings_.ds; }
  const RandomTrackSettings& settings() const { return settings_; }
  // ∫_band S_c dn of the target spectrum [m²] (= Σ a_m²/2 of the series).
  double target_variance(Component c) const { return target_variance_[idx(c)]; }
  // Worst-case |Hermite table − direct series| of component c: Σ a_m·(2π n_m ds)⁴/384 [m].
  double interpolation_error_bound(Component c) const;

 private:
  static std::size_t idx(Component c) { return static_cast<std::size_t>(c); }

  RandomTrackSettings settings_;
  double period_ = 0.0;
  std::array<HarmonicSeries, 4> series_;
  std::array<std::vector<double>, 4> samples_, slopes_;
  std::array<double, 4> target_variance_{};
  SampledIrregularity table_;
};

}  // namespace ttdyn::excitation
