#pragma once
// Sensitivity of a train case's ride quantities to its parameters (issue 16; docs/model.md §5):
// each declared parameter scaled by each factor, one at a time, every run otherwise as the case
// (plus the study's own overrides, e.g. a rigid track or a longer distance). Per car, from the
// car-body floor accelerations above both bogies (car<N>.body.floor{1,2}.{ay,az}) after `from_s`:
//   band power     Σ Welch PSD·Δf over 0.5–4 Hz (Hann, 4 s segments, half overlap; spectrum.hpp),
//                  the mean of the two floor points [(m/s²)²];
//   Sperling W     GB 5599 spectral form over 5 s windows (sperling.hpp), the larger of the two
//                  points (the "max of both ends").
// Both come from the recorded series at the case's output rate (point-sampled, see the channel
// recorder): the car bodies are rigid, so their floor accelerations carry little energy above a
// 1 kHz record's 500 Hz Nyquist frequency.
#include <ostream>
#include <string>
#include <vector>

#include "model/system/channel_table.hpp"
#include "tools/harness/audit/gate_parameters.hpp"
#include "tools/harness/case/case_file.hpp"

namespace ttdyn::harness::study {

struct RideOptions {
  double from_s = 1.5;               // skip the start transient (docs/model.md §6 run-in)
  double band_lo_hz = 0.5, band_hi_hz = 4.0;
  double segment_s = 4.0;            // Welch segment: 0.25 Hz lines
  double sperling_window_s = 5.0;    // GB/T 5599-2019
};

struct RideQuantities {  // one car
  int car = 0;
  double lateral_band_power = 0.0, vertical_band_power = 0.0;  // [(m/s²)²]
  double lateral_sperling = 0.0, vertical_sperling = 0.0;      // [-]
};

// Every car whose four floor channels are in the series, in car order. Throws InputError when
// none is, or when fewer samples than one Welch segment or Sperling window remain after from_s.
std::vector<RideQuantities> ride_quantities(const system::ChannelTable& series,
                                            const RideOptions& options = {});

struct SensitivityOptions {
  std::string case_spec;
  std::vector<Override> overrides;           // applied to every run of the study
  std::vector<audit::GateParameter> parameters;  // key (+ `also`, scaled with it), why
  std::vector<double> factors{0.5, 2.0};
  bool with_vtm = false;                     // one more run: formation.cars = 1 (the lone car)
  RideOptions ride;
  int jobs = 1;                              // runs at once (each run single-threaded)
  std::ostream* progress = nullptr;          // a line per finished run
};

struct SensitivityRun {
  std::string label;  // "baseline", "VTM", or "<key> ×<factor>"
  std::string key;    // empty for the baseline and VTM
  double factor = 1.0;
  std::vector<RideQuantities> cars;
  std::string refused;  // the InputError or run-away message when the run did not complete
};

struct SensitivityStudy {
  std::string case_id, revision;
  std::vector<std::string> overrides;  // as given, "key=value" / "key*factor"
  RideOptions ride;
  std::vector<SensitivityRun> runs;    // runs[0] = baseline; then VTM (if asked), then per key/factor
};

// Runs the study. Throws InputError for a bad case, key or factor before any run starts.
SensitivityStudy run_sensitivity(const SensitivityOptions& options);

// <dir>/ride_sensitivity.csv (one row per run and car: absolute values and the ratio to the
// baseline's same car), <dir>/ride_sensitivity.md (the table as the report shows it) and the
// figure <dir>/ride_sensitivity_lateral.{gp,dat,png,svg}; each file written atomically.
void write_sensitivity(const SensitivityStudy& study, const std::string& dir);

}  // namespace ttdyn::harness::study
