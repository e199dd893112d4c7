#pragma once
// The spectral audit of an irregularity sample (synthesized or measured): RMS of each component,
// Welch PSD (welch_psd.hpp) averaged in third-octave bands, and — given a target spectrum — the
// ratio estimate/target per band and the RMS against sqrt(∫_band S dn). Used by
// `ttdyn irregularity` and by the excitation tests (docs/model.md §8: "the synthesized sample's PSD must
// match the target within a stated tolerance").
#include <array>
#include <string>
#include <vector>

#include "model/excitation/irregularity.hpp"
#include "model/excitation/track_spectra.hpp"
#include "tools/harness/excitation/welch_psd.hpp"

namespace ttdyn::harness {

// Uniformly sampled components, indexed by excitation::Component (cross-level as z_R − z_L in m).
struct ComponentSamples {
  double ds = 0.0;
  std::array<std::vector<double>, 4> x;
};

// Samples rails at s0, s0 + ds, ... ≤ s1 and converts them to components (rail_combination.hpp).
ComponentSamples sample_components(const excitation::Irregularity& irr, double s0, double s1, double ds);

struct BandRow {
  double n_lo = 0.0, n_hi = 0.0;  // cycles/m
  std::size_t bins = 0;           // Welch bins inside the band
  std::array<double, 4> estimate{};  // mean PSD of the bins, m²/(cycles/m)
  std::array<double, 4> target{};    // mean of the target over the band (NaN without a target)
};

struct IrregularityReport {
  double ds = 0.0, length = 0.0;
  double n_lo = 0.0, n_hi = 0.0;      // the analysis band (1/longest, 1/shortest wavelength)
  std::size_t segment_samples = 0, segments = 0;
  std::array<double, 4> rms{};         // of the samples (mean removed), m
  std::array<double, 4> band_rms{};    // sqrt(Σ PSD·Δn over the band's bins), m
  std::array<double, 4> target_rms{};  // sqrt(∫_band S dn), NaN without a target
  std::vector<BandRow> bands;          // third-octave bands inside [1.25·n_lo, 0.8·n_hi]
  std::array<PsdEstimate, 4> psd;
  bool has_target = false;

  // With a target: every band with ≥ min_bins bins within band_tolerance (relative) and every
  // rms within rms_tolerance of target_rms. `why` lists the failures.
  bool matches_target(double band_tolerance, double rms_tolerance, std::size_t min_bins,
                      std::string* why = nullptr) const;
};

// segment_samples = 0: the largest power of two ≤ samples/4 (≥ 7 half-overlapped segments),
// lengthened up to 4·max_wavelength/ds while ≥ 3 segments remain (so the segment holds the
// longest wave 4 times and the lowest third-octave band gets bins at all).
IrregularityReport analyse_irregularity(const ComponentSamples& samples,
                                        const excitation::TrackSpectrum* target,
                                        double min_wavelength, double max_wavelength,
                                        std::size_t segment_samples = 0);

}  // namespace ttdyn::harness
