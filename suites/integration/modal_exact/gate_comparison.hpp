#pragma once
// The accuracy gate of the modal-exact scheme (docs/model.md §8): one case run with the scheme at its
// Δt and with Zhai's explicit method at the paper's Δt = 1.4e-5 s, compared with the issue's
// quantities and tolerances:
//   wheelset displacement peaks within 0.5 %; 30 Hz low-passed wheel–rail force peaks within 1 %
//   (both relative to the largest peak of the quantity over the wheels); force and car-body
//   acceleration PSD band levels (one-third octaves, 1–500 Hz) within 0.5 dB; Sperling within 0.02;
//   Q/P and ΔP/P̄ maxima within 0.01.
// Both runs record at 2 kHz, so the 500 Hz band lies inside the recorder's anti-aliased passband.
// Shared by the quick and full tiers' tests and by the Δt sweep (full/modal_exact_dt_sweep.cpp).
#include <string>

#include "tools/harness/run/run_output.hpp"

namespace modal_exact_gate {

// The tolerances.
inline constexpr double kDisplacementPeak = 5e-3;  // relative
inline constexpr double kForcePeak = 1e-2;         // relative, 30 Hz low-passed
inline constexpr double kBandLevelDb = 0.5;
inline constexpr double kSperling = 0.02;
inline constexpr double kSafety = 0.01;  // Q/P and ΔP/P̄, absolute
inline constexpr double kPaperDt = 1.4e-5;

// The largest error of one gate quantity and the channel it occurs on. A NaN error sticks (and is
// never within a tolerance).
struct Worst {
  double value = 0.0;
  std::string where;
  void take(double error, const std::string& channel);
};

struct GateErrors {
  Worst displacement, force, band_db, sperling, safety;
  bool holds() const;            // every quantity within its tolerance
  std::string summary() const;   // one line, errors in the units of the tolerances above
};

// The case file of a gate case id: suites/integration/modal_exact/cases/<id>.toml for the "gate-"
// cases (they have no golden, so they are not in suites/cases/), suites/cases/<id>.toml otherwise.
std::string gate_case_path(const std::string& case_id);

// The case run with `scheme` at `dt`, recorded at 2 kHz. dt_guard "warn" lets the Δt sweep step past
// the time-step guard's limit (the default "refuse" throws the guard's InputError).
ttdyn::harness::RunOutput run_scheme(const std::string& case_id, const std::string& scheme, double dt,
                                     const std::string& dt_guard = "refuse");

// The time-step guard's verdict on the case with `scheme` at `dt` (harness::validate_case): empty
// when it accepts Δt, else its message, which names the bounding element and the largest Δt.
std::string guard_refusal(const std::string& case_id, const std::string& scheme, double dt);

// The gate's errors of `now` against the reference `ref` (car 1, four wheelsets).
GateErrors compare_runs(const ttdyn::harness::RunOutput& ref, const ttdyn::harness::RunOutput& now);

}  // namespace modal_exact_gate
