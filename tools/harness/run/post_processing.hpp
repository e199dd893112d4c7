#pragma once
// Post-processing shared by every case kind: the metrics a case asks for in its [metrics] table
// that are computed from its output channels (model/metrics/), appended to metrics.csv.
//
//   [[metrics.sperling]]            # Sperling ride index (docs/model.md §9), maximum over windows
//   channel = "body.az"             # an acceleration channel [m/s2] of series.csv
//   direction = "vertical"          # vertical | lateral
//   window_s = 5.0                  # optional (GB/T 5599-2019; 18 as in GB 5599-85)
//   from = 0.0                      # optional: evaluation starts at this time [s]
//
// Metric name: "<channel>.sperling_<direction>" (unit "-").
//
//   [[metrics.safety]]              # derailment coefficient Q/P and wheel-load reduction ΔP/P̄
//   prefix = "car1"                 # channels <prefix>.ws<k>.<L|R>.P and .Q, k = 1..wheelsets
//   wheelsets = 4                   # optional
//   cutoff_hz = 20.0                # optional zero-phase low-pass (docs/model.md §9: 20 Hz); 0 = none
//   from = 0.0                      # optional: evaluation section starts at this time [s]
//
// Metrics: "<prefix>.Q_over_P_max", "<prefix>.dP_over_P_max" (filtered when cutoff_hz > 0) and
// "<prefix>.Q_over_P_max_unfiltered", "<prefix>.dP_over_P_max_unfiltered" (unit "-").
#include "model/system/channel_table.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

// Reads and checks the post-processing keys (for `validate`), without channels.
void validate_post_processing(const ParamTree& tree);

// Computes the requested metrics from the run's series and appends them to `metrics`.
// Throws InputError naming the key when a channel does not exist or the record is too short.
void post_process(const ParamTree& tree, const system::ChannelTable& series,
                  system::ChannelTable& metrics);

}  // namespace ttdyn::harness
