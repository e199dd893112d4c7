#pragma once
// Track-irregularity spectra (docs/model.md §8), all returned in ONE unit system: one-sided PSD in
// m²/(cycles/m) as a function of the spatial frequency n [cycles/m]. The conversions from the
// published units happen in track_spectra.cpp and nowhere else:
//   - Chinese TB/T 3352-2014: S(n) = A/n^k in mm²/(1/m)       →  × 1e-6
//   - German high-speed:      S(Ω) in m²/(rad/m), Ω in rad/m  →  S_n(n) = 2π·S_Ω(2πn)
//     (the same variance: ∫S_n dn = ∫S_Ω dΩ with Ω = 2πn)
//
// Components and the cross-level convention (docs/model.md §3, §8):
//   vertical_profile p (m, + = dip), alignment a (m, + = right), gauge g (m, + = wider),
//   cross_level c = z_R − z_L (m, rail-height difference; + = left rail high, like the cant φ_se).
// The rails follow as  z_L/R = p ∓ c/2,  y_L/R = a ∓ g/2  (rail_combination.hpp).
// The German cross-level spectrum S_c is an ANGLE spectrum (rad² per rad/m): the rails move by
// ∓b·θ_c (b = 0.75 m, half the rail distance), so c = 2b·θ_c and S_c,height = (2b)²·S_c. That
// factor is applied here too, so every caller sees the cross-level as a height difference in m.
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ttdyn::excitation {

enum class Component : std::size_t { vertical_profile = 0, alignment = 1, cross_level = 2, gauge = 3 };
inline constexpr std::array<Component, 4> all_components = {
    Component::vertical_profile, Component::alignment, Component::cross_level, Component::gauge};
// "vertical_profile", "alignment", "cross_level", "gauge" (the CSV column names).
const char* component_name(Component c);

class TrackSpectrum {
 public:
  virtual ~TrackSpectrum() = default;
  // One-sided PSD [m²/(cycles/m)] of component c at n [cycles/m] (n > 0).
  virtual double psd(Component c, double n) const = 0;
  // Frequencies [cycles/m] where psd(c, ·) has a kink (integration splits there).
  virtual std::vector<double> break_points(Component) const { return {}; }
  virtual std::string name() const = 0;
};

// ∫ psd(c, n) dn over [n_lo, n_hi] [m²]: the variance of c in that band. Gauss–Legendre (5 points)
// on log-spaced panels of ratio ≤ 1.02, split at the break points: relative error < 1e-12 for
// these spectra.
double band_variance(const TrackSpectrum& s, Component c, double n_lo, double n_hi);

// S(n) = A_i / n^k_i on band i, n in cycles/m, A in mm²/(1/m) as published.
struct PiecewisePowerLaw {
  std::vector<double> breaks;  // ascending, size = A.size() − 1
  std::vector<double> A;       // mm²/(1/m)
  std::vector<double> k;
  double psd_mm2(double n) const;
};

// TB/T 3352-2014 Chinese high-speed (ballastless and ballasted HSR) track spectrum, coefficients
// as given in docs/model.md §8 (the standard's Table of fitted piecewise power laws, 2–200 m).
class ChineseHsrSpectrum final : public TrackSpectrum {
 public:
  ChineseHsrSpectrum();
  double psd(Component c, double n) const override;
  std::vector<double> break_points(Component c) const override;
  std::string name() const override { return "chinese-hsr"; }
  const PiecewisePowerLaw& law(Component c) const { return laws_[static_cast<std::size_t>(c)]; }

 private:
  std::array<PiecewisePowerLaw, 4> laws_;
};

// German high-speed spectra (low / high disturbance), docs/model.md §8; Ω in rad/m:
//   S_v = A_v·Ωc² / ((Ω²+Ωr²)(Ω²+Ωc²)),  S_a likewise with A_a,
//   S_c = (A_v/b²)·Ωc²·Ω² / ((Ω²+Ωr²)(Ω²+Ωc²)(Ω²+Ωs²))   (angle, rad²/(rad/m)),
//   S_g = A_g·Ωc²·Ω² / ((Ω²+Ωr²)(Ω²+Ωc²)(Ω²+Ωs²)).
struct GermanSpectrumCoefficients {
  double A_v, A_a, A_g;       // m·rad
  double omega_c = 0.8246;    // rad/m
  double omega_r = 0.0206;    // rad/m
  double omega_s = 0.438;     // rad/m
  double b = 0.75;            // m, half the rail (rolling-circle) distance
  static GermanSpectrumCoefficients low_disturbance() { return {4.032e-7, 2.119e-7, 5.32e-8}; }
  static GermanSpectrumCoefficients high_disturbance() { return {1.08e-6, 6.125e-7, 1.032e-7}; }
};

class GermanSpectrum final : public TrackSpectrum {
 public:
  GermanSpectrum(const GermanSpectrumCoefficients& c, std::string name);
  double psd(Component c, double n) const override;
  std::string name() const override { return name_; }
  // The published forms in their own units (one-sided in Ω): m²/(rad/m), and rad²/(rad/m) for
  // the cross-level angle.
  double S_v(double omega) const;
  double S_a(double omega) const;
  double S_c_angle(double omega) const;
  double S_g(double omega) const;
  const GermanSpectrumCoefficients& coefficients() const { return k_; }

 private:
  GermanSpectrumCoefficients k_;
  std::string name_;
};

// "chinese-hsr" | "german-low" | "german-high"; anything else throws std::invalid_argument naming
// irregularity.spectrum.
std::unique_ptr<TrackSpectrum> make_track_spectrum(std::string_view name);
inline constexpr std::array<const char*, 3> track_spectrum_names = {"chinese-hsr", "german-low",
                                                                    "german-high"};

}  // namespace ttdyn::excitation
