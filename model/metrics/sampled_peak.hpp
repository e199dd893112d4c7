#pragma once
// The extreme of a smooth (low-passed) signal from its samples (docs/model.md §17). The largest
// sample of a signal at frequency f sampled at rate fs falls short of the true peak by up to
// 1 − cos(π f / fs): 0.44 % for 30 Hz at 1 kHz, the size of the effects the claims judge. The
// vertex of the parabola through the largest sample and its two neighbours removes that error to
// O((π f / fs)^4) (for a 30 Hz tone at 1 kHz, 3.9e-5 at worst; sampled_peak_test.cpp).
// Only for signals well below the sampling rate: an unfiltered impact is not a parabola.
#include <cstddef>
#include <vector>

namespace ttdyn::metrics {

// Vertex value of the parabola through (i−1, x[i−1]), (i, x[i]), (i+1, x[i+1]); x[i] itself at
// either end of the record or where the three samples are not a local extreme. Pass i = the
// index of the largest (or smallest) sample.
inline double interpolated_extreme(const double* x, std::size_t size, std::size_t i) {
  if (i == 0 || i + 1 >= size) return x[i];
  const double a = x[i - 1], b = x[i], c = x[i + 1];
  const double curvature = a - 2.0 * b + c;
  const bool extreme = (b >= a && b >= c) || (b <= a && b <= c);
  if (!extreme || curvature == 0.0) return b;
  // Vertex offset d = (a − c) / (2 curvature) ∈ [−½, ½]; value b − (a − c) d / 4.
  const double d = 0.5 * (a - c) / curvature;
  return b - 0.25 * (a - c) * d;
}

inline double interpolated_extreme(const std::vector<double>& x, std::size_t i) {
  return interpolated_extreme(x.data(), x.size(), i);
}

}  // namespace ttdyn::metrics
