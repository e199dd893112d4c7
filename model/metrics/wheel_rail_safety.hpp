#pragma once
// Running-safety indices from wheel–rail force histories (docs/model.md §9, V4/V5; sign convention docs/model.md §3):
//   derailment coefficient   Q/P per wheel, Q the lateral force of the wheel on the rail (> 0 toward
//                            that rail's field side, so a flanging wheel has Q > 0), P the vertical load;
//   wheel-load reduction     ΔP/P̄ = |P_L − P_R| / (P_L + P_R) per wheelset: ΔP = P̄ − P_low with
//                            P̄ = (P_L + P_R)/2, i.e. (P_high − P_low)/(P_high + P_low); → 1 when a
//                            wheel lifts. The paper's safety limit is 0.8 for both.
// The Q/P maximum is of the signed ratio: a wheel pushed toward its field side (Q > 0, flanging) is
// the derailment risk; a negative Q/P (lateral force toward the track centre) is not one.
// Both are reported as maxima over the wheelsets of a car and over the evaluation section (samples
// with abscissa ≥ lead-in), on forces low-pass filtered zero-phase (low_pass.hpp; 20 Hz in docs/model.md §9,
// none by default) and unfiltered, side by side. A filtered maximum lies between samples: it is the
// vertex of the parabola through the largest sample and its neighbours (sampled_peak.hpp). The
// filter runs over the whole record, lead-in included, so its edge transient lies outside the
// evaluation section.
#include <cstddef>
#include <limits>
#include <vector>

namespace ttdyn::metrics {

struct WheelForceHistory {
  std::vector<double> Q;  // lateral wheel–rail force [N], sign of docs/model.md §3
  std::vector<double> P;  // vertical wheel–rail force [N], ≥ 0 in contact
};

struct WheelsetForceHistory {
  WheelForceHistory left, right;
};

struct SafetyOptions {
  double evaluation_start = 0.0;  // abscissa (s or m) where the evaluation section begins
  double evaluation_end = std::numeric_limits<double>::infinity();
  double cutoff_hz = 0.0;         // zero-phase low-pass cut-off; 0 = no filtered evaluation
  int filter_order = 4;           // Butterworth order of one pass
  // Q/P is not defined for a wheel in (or close to) flight: samples with P below this are left out
  // of the Q/P maximum (the lift shows up as ΔP/P̄ → 1 instead). 1 kN ≈ 1.5 % of a 70 kN static load.
  double min_load_for_qp_N = 1.0e3;
};

enum class Side { left, right };

struct QPMaximum {
  double value = 0.0;
  std::size_t wheelset = 0;  // 0-based index into the input vector
  Side side = Side::left;
  std::size_t sample = 0;    // index into the record
  std::size_t excluded_samples = 0;  // samples in the section left out because P < min_load
  bool found = false;                 // false when every sample was left out
};

struct DPMaximum {
  double value = 0.0;
  std::size_t wheelset = 0;
  std::size_t sample = 0;
};

struct SafetyMaxima {
  QPMaximum q_over_p;
  DPMaximum dp_over_p;
};

struct SafetyResult {
  SafetyMaxima unfiltered;
  SafetyMaxima filtered;  // equal to unfiltered when cutoff_hz == 0
  bool filter_applied = false;
  std::size_t section_samples = 0;  // samples inside the evaluation section
};

// Running maxima over samples offered one at a time. evaluate_wheel_rail_safety uses it over a
// record; a runner offers it every solver step, so the unfiltered maxima see the peaks that fall
// between the recorded rows (docs/model.md §17).
class SafetyMaximaTracker {
 public:
  explicit SafetyMaximaTracker(double min_load_for_qp_N = SafetyOptions{}.min_load_for_qp_N)
      : min_load_(min_load_for_qp_N) {}
  // The four forces of wheelset `wheelset` at sample `sample`.
  void offer(std::size_t wheelset, std::size_t sample, double P_left, double Q_left,
             double P_right, double Q_right);
  const SafetyMaxima& maxima() const { return m_; }

 private:
  void offer_wheel(std::size_t wheelset, Side side, std::size_t sample, double P, double Q);
  SafetyMaxima m_;
  double min_load_;
};

// Per-sample histories (for channels and plots). Q/P is NaN where P < min_load.
std::vector<double> derailment_coefficient(const WheelForceHistory& wheel, double min_load_N);
// P below 0 (possible after filtering, never physically) counts as 0; 0/0 (both wheels unloaded)
// counts as 1.
std::vector<double> wheel_load_reduction(const WheelsetForceHistory& ws);

// Maxima over wheelsets and the evaluation section. `abscissa` is the record's time (s) — or distance
// with a filter cut-off then in cycles per metre —, uniformly spaced when a filter is requested.
// Throws std::invalid_argument naming the field on mismatched lengths, an empty evaluation section,
// or non-uniform spacing with a filter.
SafetyResult evaluate_wheel_rail_safety(const std::vector<double>& abscissa,
                                        const std::vector<WheelsetForceHistory>& wheelsets,
                                        const SafetyOptions& options = {});

}  // namespace ttdyn::metrics
