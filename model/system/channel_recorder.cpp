#include "model/system/channel_recorder.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace ttdyn::system {

ChannelRecorder::ChannelRecorder(long every) : every_(every < 1 ? 1 : every) {}

std::size_t ChannelRecorder::add(std::string name, std::string unit, Sampling sampling) {
  if (last_step_ >= 0) throw std::logic_error("ChannelRecorder::add after start");
  table_.channels.push_back(Channel{std::move(name), std::move(unit), {}});
  sampling_.push_back(sampling);
  return table_.channels.size() - 1;
}

void ChannelRecorder::start(const double* row0, long planned_steps) {
  filter_ = metrics::design_decimation_filter(every_);
  window_ = 2 * filter_.half_length + 1;
  const std::size_t nc = channels();
  // Every slot starts as step 0's row: the steps before 0 are the static state the run starts in.
  history_.resize(static_cast<std::size_t>(window_) * nc);
  for (long s = 0; s < window_; ++s)
    std::copy(row0, row0 + nc, history_.begin() + static_cast<std::ptrdiff_t>(s) *
                                                      static_cast<std::ptrdiff_t>(nc));
  acc_.assign(nc, 0.0);
  const auto rows = static_cast<std::size_t>(std::max(0L, planned_steps) / every_ + 2);
  for (auto& c : table_.channels) c.values.reserve(rows);
  last_step_ = 0;
  next_kept_ = 0;
  emit_ready();
}

void ChannelRecorder::store(const double* row) {
  ++last_step_;
  const std::size_t nc = channels();
  std::copy(row, row + nc, history_.begin() + (last_step_ % window_) * static_cast<long>(nc));
}

void ChannelRecorder::push(const double* row) {
  store(row);
  emit_ready();
}

void ChannelRecorder::emit_ready() {
  const std::size_t nc = channels();
  const long h = filter_.half_length;
  auto slot = [&](long step) {  // a step inside the ring's window; steps < 0 hold step 0's row
    return history_.data() + ((step % window_ + window_) % window_) * static_cast<long>(nc);
  };
  while (next_kept_ + h <= last_step_) {
    std::fill(acc_.begin(), acc_.end(), 0.0);
    for (long j = 0; j < window_; ++j) {
      const double w = filter_.taps[static_cast<std::size_t>(j)];
      const double* x = slot(next_kept_ - h + j);
      for (std::size_t c = 0; c < nc; ++c) acc_[c] += w * x[c];
    }
    const double* centre = slot(next_kept_);
    for (std::size_t c = 0; c < nc; ++c)
      table_.channels[c].values.push_back(sampling_[c] == Sampling::point ? centre[c] : acc_[c]);
    next_kept_ += every_;
  }
}

double ChannelRecorder::end_trim_s(double solver_dt) const {
  return static_cast<double>(filter_.half_length) * solver_dt;
}

std::string ChannelRecorder::describe(double solver_dt) const {
  char text[520];
  const double f_out = 1.0 / (static_cast<double>(every_) * solver_dt);
  if (every_ == 1) {
    std::snprintf(text, sizeof text, "every solver step (%.6g Hz), not decimated", f_out);
  } else {
    std::snprintf(text, sizeof text,
                  "anti-aliased: centred linear-phase Kaiser FIR (beta %.4g), %zu taps at the "
                  "solver step, one row every %ld steps (%.6g Hz); passband to %.6g Hz, "
                  "at least %.0f dB down from %.6g Hz; abscissa and counts point-sampled; the "
                  "series ends where the filter's window still lies in the run (up to %.6g s "
                  "before its end)",
                  filter_.kaiser_beta, filter_.taps.size(), every_, f_out,
                  filter_.pass_edge * f_out, filter_.stopband_db, filter_.stop_edge * f_out,
                  end_trim_s(solver_dt));
  }
  return text;
}

}  // namespace ttdyn::system
