#include "model/excitation/track_spectra.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::excitation {
namespace {

constexpr double kMm2ToM2 = 1e-6;  // mm²/(1/m) → m²/(1/m): the only unit factor of the Chinese form

double integrate_smooth(const TrackSpectrum& s, Component c, double a, double b) {
  // 5-point Gauss–Legendre nodes and weights on [-1, 1].
  static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                                  -0.9061798459386640, 0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};
  const int panels = std::max(1, static_cast<int>(std::ceil(std::log(b / a) / std::log(1.02))));
  const double r = std::pow(b / a, 1.0 / panels);
  double sum = 0.0, lo = a;
  for (int p = 0; p < panels; ++p) {
    const double hi = p + 1 == panels ? b : lo * r;
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int i = 0; i < 5; ++i) sum += w[i] * half * s.psd(c, mid + half * x[i]);
    lo = hi;
  }
  return sum;
}

}  // namespace

const char* component_name(Component c) {
  switch (c) {
    case Component::vertical_profile: return "vertical_profile";
    case Component::alignment: return "alignment";
    case Component::cross_level: return "cross_level";
    case Component::gauge: return "gauge";
  }
  return "?";
}

double band_variance(const TrackSpectrum& s, Component c, double n_lo, double n_hi) {
  if (!(n_lo > 0.0 && n_hi > n_lo)) throw std::invalid_argument("band_variance: need 0 < n_lo < n_hi");
  double sum = 0.0, lo = n_lo;
  for (double b : s.break_points(c)) {
    if (b <= lo || b >= n_hi) continue;
    sum += integrate_smooth(s, c, lo, b);
    lo = b;
  }
  return sum + integrate_smooth(s, c, lo, n_hi);
}

double PiecewisePowerLaw::psd_mm2(double n) const {
  const std::size_t i = static_cast<std::size_t>(
      std::upper_bound(breaks.begin(), breaks.end(), n) - breaks.begin());
  return A[i] / std::pow(n, k[i]);
}

ChineseHsrSpectrum::ChineseHsrSpectrum() {
  // docs/model.md §8 (TB/T 3352-2014), S = A/n^k [mm²/(1/m)], n [1/m].
  laws_[0] = {{0.0187, 0.0474, 0.1533},
              {1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4},
              {3.3891, 1.9271, 1.3643, 3.4516}};  // vertical profile
  laws_[1] = {{0.0450, 0.1234}, {3.9513e-3, 1.1047e-2, 7.5633e-4}, {1.8670, 1.5354, 2.8171}};
  laws_[2] = {{0.0258, 0.1163}, {3.6148e-3, 4.3685e-2, 4.5867e-3}, {1.7278, 1.0461, 2.0939}};
  laws_[3] = {{0.1090, 0.2938}, {5.4978e-2, 5.0701e-3, 1.8778e-4}, {0.8282, 1.9037, 4.5948}};
}

double ChineseHsrSpectrum::psd(Component c, double n) const {
  // The standard's cross-level is already the height difference of the two rails (mm).
  return kMm2ToM2 * laws_[static_cast<std::size_t>(c)].psd_mm2(n);
}

std::vector<double> ChineseHsrSpectrum::break_points(Component c) const {
  return laws_[static_cast<std::size_t>(c)].breaks;
}

GermanSpectrum::GermanSpectrum(const GermanSpectrumCoefficients& c, std::string name)
    : k_(c), name_(std::move(name)) {}

double GermanSpectrum::S_v(double w) const {
  const double w2 = w * w, c2 = k_.omega_c * k_.omega_c, r2 = k_.omega_r * k_.omega_r;
  return k_.A_v * c2 / ((w2 + r2) * (w2 + c2));
}
double GermanSpectrum::S_a(double w) const {
  const double w2 = w * w, c2 = k_.omega_c * k_.omega_c, r2 = k_.omega_r * k_.omega_r;
  return k_.A_a * c2 / ((w2 + r2) * (w2 + c2));
}
double GermanSpectrum::S_c_angle(double w) const {
  const double w2 = w * w, c2 = k_.omega_c * k_.omega_c, r2 = k_.omega_r * k_.omega_r,
               s2 = k_.omega_s * k_.omega_s;
  return (k_.A_v / (k_.b * k_.b)) * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
}
double GermanSpectrum::S_g(double w) const {
  const double w2 = w * w, c2 = k_.omega_c * k_.omega_c, r2 = k_.omega_r * k_.omega_r,
               s2 = k_.omega_s * k_.omega_s;
  return k_.A_g * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
}

double GermanSpectrum::psd(Component c, double n) const {
  const double w = 2.0 * M_PI * n;
  const double to_n = 2.0 * M_PI;  // S_n(n) = 2π·S_Ω(2πn)
  switch (c) {
    case Component::vertical_profile: return to_n * S_v(w);
    case Component::alignment: return to_n * S_a(w);
    case Component::cross_level: {
      const double two_b = 2.0 * k_.b;  // angle → rail-height difference c = 2b·θ_c
      return to_n * two_b * two_b * S_c_angle(w);
    }
    case Component::gauge: return to_n * S_g(w);
  }
  return 0.0;
}

std::unique_ptr<TrackSpectrum> make_track_spectrum(std::string_view name) {
  if (name == "chinese-hsr") return std::make_unique<ChineseHsrSpectrum>();
  if (name == "german-low")
    return std::make_unique<GermanSpectrum>(GermanSpectrumCoefficients::low_disturbance(),
                                            "german-low");
  if (name == "german-high")
    return std::make_unique<GermanSpectrum>(GermanSpectrumCoefficients::high_disturbance(),
                                            "german-high");
  throw std::invalid_argument("irregularity.spectrum: unknown spectrum '" + std::string(name) +
                              "' (chinese-hsr | german-low | german-high)");
}

}  // namespace ttdyn::excitation
