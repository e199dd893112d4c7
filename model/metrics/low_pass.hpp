#pragma once
// Zero-phase low-pass filtering of force histories before Q/P and ΔP/P̄ are evaluated (docs/model.md §9:
// 20 Hz, zero-phase, cut-off stated per case): a digital Butterworth low-pass run forward and then
// backward over the record, so its phase cancels and peaks stay where they were.
//
// Convention: `cutoff_hz` is the −3 dB frequency of ONE pass (the usual Butterworth cut-off, as in
// scipy.signal.filtfilt). The forward–backward response is the single pass's magnitude squared:
// |H(fc)|² = 1/2 (−6 dB) at the cut-off and 1/(1 + (f/fc)^{4n}) in the analog limit.
#include <vector>

namespace ttdyn::metrics {

// One second-order section, transposed direct form II: y = b0 x + z1; z1 = b1 x − a1 y + z2;
// z2 = b2 x − a2 y (a0 = 1). A first-order section has b2 = a2 = 0.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

struct ButterworthLowPass {
  std::vector<Biquad> sections;  // cascade; each section has unit gain at DC
  double cutoff_hz = 0.0, sample_rate_hz = 0.0;
  int order = 0;
};

// Bilinear transform of the analog Butterworth prototype with the cut-off pre-warped
// (K = tan(π fc / fs)), so the digital −3 dB point is exactly fc.
// Throws std::invalid_argument naming the parameter unless 1 ≤ order ≤ 16 and 0 < fc < fs/2.
ButterworthLowPass design_butterworth_low_pass(int order, double cutoff_hz, double sample_rate_hz);

// |H(e^{iωT})| of one pass at f (for tests and for stating the response in reports).
double magnitude_response(const ButterworthLowPass& filter, double f_hz);

// Zero-phase filtering of a uniformly sampled record (step dt). The record is extended at both ends
// by an odd reflection (value and slope continuous) of 3 cut-off periods (capped at the record
// length − 1), and each pass starts from the steady state for its first sample, so a record that
// starts or ends away from zero does not ring at the edges. Output has the length of x.
// Throws std::invalid_argument for dt ≤ 0, fewer than 2 samples, or a bad design parameter.
std::vector<double> zero_phase_low_pass(const std::vector<double>& x, double dt, double cutoff_hz,
                                        int order = 4);

}  // namespace ttdyn::metrics
