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
  finished_ = false;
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

void ChannelRecorder::finish() {
  if (finished_ || last_step_ < 0) return;
  const long last = last_step_;
  const std::size_t nc = channels();
  auto slot = [&](long step) {  // steps < 0 are step 0's row, as in emit_ready
    return history_.begin() + ((step % window_ + window_) % window_) * static_cast<long>(nc);
  };
  // The steps after the last one are its odd reflection, x(last + k) = 2 x(last) − x(last − k):
  // value and slope continue, so a smooth signal's rows near the end stay unbiased (the centred
  // filter then returns the last row itself). last − k is still in the ring (k ≤ half_length),
  // and where it is < 0 (a record shorter than half the filter) its slot still holds step 0's row.
  while (next_kept_ <= last) {
    const long k = last_step_ + 1 - last;
    const auto x_last = slot(last), mirrored = slot(last - k), next = slot(last_step_ + 1);
    for (std::size_t c = 0; c < nc; ++c) next[c] = 2.0 * x_last[c] - mirrored[c];
    ++last_step_;
    emit_ready();
  }
  last_step_ = last;
  finished_ = true;
}

std::string ChannelRecorder::describe(double solver_dt) const {
  char text[400];
  const double f_out = 1.0 / (static_cast<double>(every_) * solver_dt);
  if (every_ == 1) {
    std::snprintf(text, sizeof text, "every solver step (%.6g Hz), not decimated", f_out);
  } else {
    std::snprintf(text, sizeof text,
                  "anti-aliased: centred linear-phase Kaiser FIR (beta %.4g), %zu taps at the "
                  "solver step, one row every %ld steps (%.6g Hz); passband to %.6g Hz, "
                  "at least %.0f dB down from %.6g Hz; abscissa and counts point-sampled",
                  filter_.kaiser_beta, filter_.taps.size(), every_, f_out,
                  filter_.pass_edge * f_out, filter_.stopband_db, filter_.stop_edge * f_out);
  }
  return text;
}

}  // namespace ttdyn::system
