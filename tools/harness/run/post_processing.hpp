#pragma once
// Post-processing shared by every case kind: the metrics a case asks for in its [metrics] table
// that are computed from its output channels (model/metrics/), appended to metrics.csv.
//
//   [[metrics.sperling]]            # Sperling ride index (docs/model.md §9), maximum over windows
//   channel = "body.az"             # an acceleration channel [m/s2] of series.csv, or a pattern
//                                   # ("car*.body.floor*.ay", '*' as in output.channels)
//   direction = "vertical"          # vertical | lateral
//   window_s = 5.0                  # optional (GB/T 5599-2019; 18 as in GB 5599-85)
//   from = 0.0                      # optional: evaluation starts at this time [s]
//
//   per_car = false                 # optional: the largest index of each car's matching channels
//
// Metric name: "<channel>.sperling_<direction>" per matching channel (unit "-"); with per_car,
// "carK.sperling_<direction>" per car (the maximum over both bogie ends and all windows).
//
//   [[metrics.safety]]              # derailment coefficient Q/P and wheel-load reduction ΔP/P̄
//   prefix = "car1"                 # channels <prefix>.ws<k>.<L|R>.P and .Q, k = 1..wheelsets;
//                                   # a pattern ("car*") stands for every car of the run
//   wheelsets = 4                   # optional
//   cutoff_hz = 20.0                # optional zero-phase low-pass (docs/model.md §9: 20 Hz); 0 = none
//   from = 0.0                      # optional: evaluation section starts at this time [s]
//
// Metrics: "<prefix>.Q_over_P_max", "<prefix>.dP_over_P_max" (filtered when cutoff_hz > 0) and
// "<prefix>.Q_over_P_max_unfiltered", "<prefix>.dP_over_P_max_unfiltered" (unit "-").
//
//   [[metrics.psd]]                 # spectral band levels (docs/model.md §9, V2)
//   channel = "car*.ws1.L.P"        # a channel of series.csv, or a pattern
//   band = [1.0, 100.0]             # Hz: the lines k·Δf in [lo, hi]
//   from = 0.0                      # optional: the record starts at this time [s] (the run-in)
//   segment_s = 4.0                 # optional: Welch segment (Δf = 1/segment_s), periodic Hann
//   overlap = 0.5                   # optional: fraction of a segment shared by the next
//
// Metrics, per matching channel (unit "dB"): "<channel>.psd_<lo>-<hi>Hz_mean" and "…_peak", the
// mean and the largest Welch PSD line in the band, 10·log10 of the value re 1 unit²/Hz
// (model/metrics/spectrum.hpp band_level).
//
// Where each comes from (docs/model.md §17): the Sperling index and the filtered maxima from the
// anti-aliased series (their filters pass nothing near its band edge); the unfiltered maxima from
// every solver step (FullRateMetrics), since the series' anti-aliasing lowers the peaks of impacts.
#include <string>
#include <vector>

#include "model/metrics/wheel_rail_safety.hpp"
#include "model/system/channel_table.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

// One [[metrics.psd]] request, read and checked (for the report's spectra, which use the same Welch
// settings as the metrics).
struct PsdRequest {
  std::string key, channel;  // key "metrics.psd.<i>"; channel: a name or a pattern (channel_glob.hpp)
  double f_lo = 0.0, f_hi = 0.0, from = 0.0, segment_s = 4.0, overlap = 0.5;
  std::string metric_stem() const;  // "psd_<lo>-<hi>Hz"
};
std::vector<PsdRequest> psd_requests(const ParamTree& tree);

// Reads and checks the post-processing keys (for `validate`), without channels.
void validate_post_processing(const ParamTree& tree);

// The part of the post-processing that runs in the time loop, on every solver step's row.
class FullRateMetrics {
 public:
  // Finds the channels of the [[metrics.safety]] requests in `layout` (the recorder's channels, in
  // row order, channels[0] the time [s]). Throws InputError naming the key when one is missing.
  FullRateMetrics(const ParamTree& tree, const system::ChannelTable& layout);
  void observe(long step, const double* row);
  // One per [[metrics.safety]] request, in file order.
  std::vector<metrics::SafetyMaxima> safety_maxima() const;

 private:
  struct Request {
    double from = 0.0;
    std::vector<std::size_t> columns;  // P_L, Q_L, P_R, Q_R of each wheelset in turn
    metrics::SafetyMaximaTracker tracker;
  };
  std::vector<Request> safety_;
};

// Computes the requested metrics from the run's series and the loop's full-rate maxima (one per
// [[metrics.safety]] request) and appends them to `metrics`. Throws InputError naming the key when
// a channel does not exist or the record is too short.
void post_process(const ParamTree& tree, const system::ChannelTable& series,
                  const std::vector<metrics::SafetyMaxima>& full_rate_safety,
                  system::ChannelTable& metrics);

}  // namespace ttdyn::harness
