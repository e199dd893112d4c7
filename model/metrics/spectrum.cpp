#include "model/metrics/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

namespace ttdyn::metrics {
namespace {

void require_spacing(double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("spacing: sample spacing must be positive and finite, got " +
                                std::to_string(spacing));
}

// Full complex spectrum of a real sequence. Eigen's FFT (kissfft back end) handles any length; the
// full (not half) spectrum keeps the indexing obvious.
std::vector<std::complex<double>> fft_real(const std::vector<double>& x) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  return X;
}

}  // namespace

Spectrum amplitude_spectrum(const std::vector<double>& x, double spacing) {
  require_spacing(spacing);
  const std::size_t n = x.size();
  if (n < 2) throw std::invalid_argument("x: amplitude spectrum needs at least 2 samples");
  const auto X = fft_real(x);
  const std::size_t lines = n / 2 + 1;
  Spectrum s;
  s.f.resize(lines);
  s.value.resize(lines);
  const double df = 1.0 / (static_cast<double>(n) * spacing);
  for (std::size_t k = 0; k < lines; ++k) {
    // Lines other than DC and (for even N) Nyquist have a mirror image at N−k: fold it in (×2).
    const bool unpaired = (k == 0) || (n % 2 == 0 && k == n / 2);
    s.f[k] = static_cast<double>(k) * df;
    s.value[k] = (unpaired ? 1.0 : 2.0) * std::abs(X[k]) / static_cast<double>(n);
  }
  return s;
}

Spectrum welch_psd(const std::vector<double>& x, double spacing, const WelchParameters& p) {
  require_spacing(spacing);
  const std::size_t L = p.segment_samples;
  if (L < 8) throw std::invalid_argument("segment_samples: must be at least 8, got " + std::to_string(L));
  if (L > x.size())
    throw std::invalid_argument("segment_samples: " + std::to_string(L) +
                                " exceeds the signal length " + std::to_string(x.size()));
  if (!(p.overlap >= 0.0 && p.overlap < 1.0))
    throw std::invalid_argument("overlap: must be in [0, 1), got " + std::to_string(p.overlap));

  // Periodic Hann window w_n = sin²(πn/L): the DFT-even form, whose overlap-added copies at 50 %
  // sum to a constant (no amplitude ripple across segments).
  std::vector<double> w(L);
  double w2 = 0.0;
  for (std::size_t i = 0; i < L; ++i) {
    const double s = std::sin(std::numbers::pi * static_cast<double>(i) / static_cast<double>(L));
    w[i] = s * s;
    w2 += w[i] * w[i];
  }
  const auto step_d = std::llround(static_cast<double>(L) * (1.0 - p.overlap));
  const std::size_t step = step_d < 1 ? 1 : static_cast<std::size_t>(step_d);

  const std::size_t lines = L / 2 + 1;
  Spectrum s;
  s.f.resize(lines);
  s.value.assign(lines, 0.0);
  const double df = 1.0 / (static_cast<double>(L) * spacing);
  for (std::size_t k = 0; k < lines; ++k) s.f[k] = static_cast<double>(k) * df;

  Eigen::FFT<double> fft;
  std::vector<double> seg(L);
  std::vector<std::complex<double>> X;
  std::size_t count = 0;
  for (std::size_t start = 0; start + L <= x.size(); start += step) {
    double mean = 0.0;
    for (std::size_t i = 0; i < L; ++i) mean += x[start + i];
    mean /= static_cast<double>(L);
    for (std::size_t i = 0; i < L; ++i) seg[i] = (x[start + i] - mean) * w[i];
    fft.fwd(X, seg);
    for (std::size_t k = 0; k < lines; ++k) s.value[k] += std::norm(X[k]);
    ++count;
  }
  const double scale = spacing / (w2 * static_cast<double>(count));
  for (std::size_t k = 0; k < lines; ++k) {
    const bool unpaired = (k == 0) || (L % 2 == 0 && k == L / 2);
    s.value[k] *= (unpaired ? 1.0 : 2.0) * scale;
  }
  return s;
}

std::size_t segment_samples_for(double segment_length, double spacing, std::size_t signal_samples) {
  require_spacing(spacing);
  if (!(segment_length > 0.0) || !std::isfinite(segment_length))
    throw std::invalid_argument("segment_length: must be positive, got " + std::to_string(segment_length));
  const double n = std::round(segment_length / spacing);
  const std::size_t L = n < 1.0 ? 1 : static_cast<std::size_t>(n);
  return L > signal_samples ? signal_samples : L;
}

double band_power(const Spectrum& psd, double f_lo, double f_hi) {
  if (psd.f.size() < 2) return 0.0;
  const double df = psd.f[1] - psd.f[0];
  double sum = 0.0;
  for (std::size_t k = 0; k < psd.f.size(); ++k)
    if (psd.f[k] >= f_lo && psd.f[k] <= f_hi) sum += psd.value[k];
  return sum * df;
}

BandLevel band_level(const Spectrum& psd, double f_lo, double f_hi) {
  BandLevel b;
  if (psd.f.size() >= 2) {
    const double df = psd.f[1] - psd.f[0];
    const double slack = 1e-6 * df;
    double sum = 0.0;
    for (std::size_t k = 0; k < psd.f.size(); ++k)
      if (psd.f[k] >= f_lo - slack && psd.f[k] <= f_hi + slack) {
        sum += psd.value[k];
        b.peak = b.lines == 0 ? psd.value[k] : std::max(b.peak, psd.value[k]);
        ++b.lines;
      }
    if (b.lines > 0) b.mean = sum / static_cast<double>(b.lines);
  }
  if (b.lines == 0)
    throw std::invalid_argument("band [" + std::to_string(f_lo) + ", " + std::to_string(f_hi) +
                                "]: holds no line of the spectrum");
  return b;
}

}  // namespace ttdyn::metrics
