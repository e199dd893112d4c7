#pragma once
// The anti-aliasing filter through which a run's channels are recorded at the case's output rate
// (docs/model.md §17). The solver steps at ~70 kHz; the series is kept at ~1 kHz. Point sampling
// would fold everything above half the output rate into the band the metrics use (sleeper passing
// at 139 Hz has its 7th harmonic at 972 Hz, which folds to 28 Hz at 1 kHz). This filter removes it
// first.
//
// A linear-phase FIR low-pass (ideal low-pass windowed by a Kaiser window; Oppenheim & Schafer,
// Discrete-Time Signal Processing, 3rd ed., §7.6), with its centre tap on the recorded instant, so
// a recorded row has no delay. With the output rate f_out = f_in / factor:
//   passband   0 … 0.4 f_out, gain 1 within the ripple δ = 10^(−A/20);
//   stopband   from 0.6 f_out, gain ≤ δ (A = 80 dB by default).
// Anything above 0.6 f_out is suppressed by A before it folds; a tone between 0.5 and 0.6 f_out can
// only fold into 0.4 … 0.5 f_out, which lies outside the band the series is valid for (0.4 f_out).
#include <vector>

namespace ttdyn::metrics {

struct DecimationFilter {
  long factor = 1;           // input samples per output sample
  long half_length = 0;      // taps on each side of the centre tap
  std::vector<double> taps;  // 2·half_length + 1, symmetric, summing to 1 (unit gain at DC)
  double pass_edge = 0.4;    // passband edge as a fraction of the output rate
  double stop_edge = 0.6;    // stopband edge as a fraction of the output rate
  double stopband_db = 80.0;
  double kaiser_beta = 0.0;
};

// Designs the filter for decimation by `factor` (≥ 1; factor 1 gives the single tap 1: the series
// is the solver's own). Kaiser's formulas (O&S Eqs. 7.62–7.63): β = 0.1102 (A − 8.7) for A > 50,
// length − 1 = (A − 8) / (2.285 Δω) with Δω = 2π (stop_edge − pass_edge) / factor; the ideal
// low-pass cuts at the middle of the transition band. Throws std::invalid_argument naming the
// argument unless factor ≥ 1, 0 < pass_edge < stop_edge ≤ 1 and 40 ≤ stopband_db ≤ 200.
DecimationFilter design_decimation_filter(long factor, double pass_edge = 0.4,
                                          double stop_edge = 0.6, double stopband_db = 80.0);

// |H| at frequency f given as a fraction of the input (solver) rate, 0 ≤ f ≤ 0.5.
double decimation_filter_gain(const DecimationFilter& filter, double f_over_input_rate);

}  // namespace ttdyn::metrics
