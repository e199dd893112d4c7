#pragma once
// What a run produces and writes to its output folder:
//   series.csv   time histories, first column t[s], at the case's output rate through the
//                anti-aliasing filter (model/system/channel_recorder.hpp)
//   metrics.csv  scalar results: one header row of name[unit] fields, one row of values
//   run.toml     provenance: case hash, resolved-parameter hash, git revision, compiler, build type,
//                dt, scheme, steps, wall time, whether the run completed (complete = false with the
//                reason when it was stopped by the run-away guard or by SIGINT/SIGTERM:
//                stopped = "SIGINT at t = 1.23 s"), and a [diagnostics] table of
//                what the model had to do that a reader should know (e.g. how often the
//                conformal-contact clamp acted)
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/metrics/wheel_rail_safety.hpp"
#include "model/system/channel_table.hpp"
#include "tools/harness/io/interruption.hpp"

namespace ttdyn::harness {

struct RunInfo {
  std::string case_id, case_path, case_hash, params_hash;
  std::string git_revision, compiler, build_type;
  double dt = 0.0;
  std::string scheme = "zhai";  // run.scheme (docs/model.md §8)
  long steps = 0;
  long planned_steps = 0;  // the steps the case asks for (steps is fewer when stopped early)
  double simulated_s = 0.0;
  double wall_s = 0.0;   // the whole run_case call
  double setup_s = 0.0;  // model building, static equilibrium, tables (filled by the runner)
  double loop_s = 0.0;   // the time loop alone (filled by the runner)
  long dofs = 0;         // degrees of freedom of the integrated system (filled by the runner)
  // run.toml [diagnostics]: key and its value as TOML text (a number, or a quoted string).
  std::vector<std::pair<std::string, std::string>> diagnostics;
  bool complete = true;  // false: stopped early (run-away, signal); series holds the rows up to then
  std::string stopped;   // why it stopped (the run-away report), empty when complete
  std::string decimation;  // how series.csv was decimated (ChannelRecorder::describe)
};

struct RunOutput {
  RunInfo info;
  system::ChannelTable series;   // channels[0] = t[s]
  system::ChannelTable metrics;  // one row; no abscissa
  // The unfiltered Q/P and ΔP/P̄ maxima of every solver step, one per [[metrics.safety]] request
  // (post_processing.hpp: FullRateMetrics).
  std::vector<metrics::SafetyMaxima> full_rate_safety;
};

// A run stopped by the run-away guard (issue 15 item 7): the message names the time, the car, the
// body or wheelset and the degree of freedom; `partial` holds what was recorded up to then, with
// info.complete = false. `ttdyn run` writes it and exits with code 3.
class RunAwayError : public std::runtime_error {
 public:
  RunAwayError(const std::string& message, RunOutput partial_run)
      : std::runtime_error(message), partial(std::move(partial_run)) {}
  RunOutput partial;
};

// A run stopped by SIGINT/SIGTERM: `partial` holds what was recorded up to then, with
// info.complete = false and info.stopped = "SIGINT at t = … s" (series and metrics empty when the
// runner's loop does not keep its rows). `ttdyn run` writes it and exits with 128 + signal. Like
// Interrupted, not a std::exception (see io/interruption.hpp).
class RunInterrupted : public Interrupted {
 public:
  RunInterrupted(const Interrupted& stop, RunOutput partial_run)
      : Interrupted(stop), partial(std::move(partial_run)) {}
  RunOutput partial;
};

// Adds one scalar metric (a one-row channel) to a metrics table.
inline void add_metric(system::ChannelTable& metrics, std::string name, std::string unit,
                       double value) {
  metrics.channels.push_back(system::Channel{std::move(name), std::move(unit), {value}});
}

}  // namespace ttdyn::harness
