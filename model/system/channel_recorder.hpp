#pragma once
// Records a solver's steps as a ChannelTable at the case's output rate (docs/model.md §17).
//
// The runner offers every step's row (one value per channel). A row is kept every `every` steps;
// the kept value of a signal channel is the decimation filter's output centred on that step
// (model/metrics/decimation_filter.hpp), so the series holds no aliases and no delay. The filter
// needs `half_length` steps on each side of a kept row: before step 0 the row of step 0 stands
// (the run starts from its static state). After the last step nothing is assumed: a row is kept only
// once the filter's whole window has been pushed, so the record ends up to half_length steps before
// the run (end_trim_s), every kept row anti-aliased. (Extending the signal past the end instead, by a
// held value or a reflection, passes part of the raw, aliased end samples into the last rows.)
// Channels that are not signals (the abscissa, counts of contact patches) are point-sampled: the
// value at the kept step itself.
//
// The table holds every row whose window has been pushed, so it is whole after any step (an
// interrupted run's record simply ends earlier). All memory is taken in start(); push() never
// allocates.
#include <cstddef>
#include <string>
#include <vector>

#include "model/metrics/decimation_filter.hpp"
#include "model/system/channel_table.hpp"

namespace ttdyn::system {

enum class Sampling {
  filtered,  // a signal: through the anti-aliasing filter
  point,     // the abscissa, a count, a state flag: the value at the kept step
};

class ChannelRecorder {
 public:
  // `every` = solver steps per kept row (values < 1 count as 1).
  explicit ChannelRecorder(long every = 1);

  std::size_t add(std::string name, std::string unit, Sampling sampling = Sampling::filtered);
  std::size_t channels() const { return table_.channels.size(); }

  // Begins the record with the row of step 0; `planned_steps` sizes the table. After add().
  void start(const double* row0, long planned_steps);
  // The row of the next step (1, 2, …).
  void push(const double* row);
  // The longest the record may end before the last step: the filter's half-length [s].
  double end_trim_s(double solver_dt) const;

  long every() const { return every_; }
  const metrics::DecimationFilter& filter() const { return filter_; }
  // One line for run.toml and the golden manifest: how the series was decimated.
  std::string describe(double solver_dt) const;
  const ChannelTable& table() const { return table_; }
  ChannelTable& table() { return table_; }

 private:
  void store(const double* row);  // into the history ring as step last_step_ + 1
  void emit_ready();              // keeps every row whose window the history now covers

  long every_;
  metrics::DecimationFilter filter_;
  std::vector<Sampling> sampling_;
  ChannelTable table_;
  std::vector<double> history_;  // ring of window rows × channels, step-major
  std::vector<double> acc_;      // one kept row being summed
  long window_ = 1;              // 2·half_length + 1
  long last_step_ = -1;          // the newest step in the ring
  long next_kept_ = 0;           // the step of the next row to keep
};

}  // namespace ttdyn::system
