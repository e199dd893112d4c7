#include "tools/harness/run/progress.hpp"

#include <algorithm>
#include <cstring>
#include <unistd.h>

#include <fmt/format.h>

namespace ttdyn::harness {

Progress::Progress(const char* label, long total_steps, double metres_per_step, bool enabled)
    : total_(total_steps), metres_per_step_(metres_per_step),
      active_(enabled && total_steps > 0 && isatty(STDERR_FILENO) == 1) {
  std::strncpy(label_, label ? label : "", sizeof label_ - 1);
  start_ = last_print_ = last_check_ = Clock::now();
  next_check_ = check_every_;
}

Progress::~Progress() { end(last_step_); }  // interrupted: the last step shown

void Progress::tick(long step) {
  const auto now = Clock::now();
  // Adapt the clock-read interval so that reads happen ≈ 20 times a second.
  const double since_check = std::chrono::duration<double>(now - last_check_).count();
  const long done_since = step - (next_check_ - check_every_);
  if (since_check > 0.0 && done_since > 0)
    check_every_ = std::clamp(static_cast<long>(done_since * 0.05 / since_check), 1L, 1L << 20);
  last_check_ = now;
  next_check_ = step + check_every_;
  last_step_ = step;
  if (std::chrono::duration<double>(now - last_print_).count() < 0.25) return;  // ≤ 4 per second
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(step) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - step) / rate : 0.0;
  std::fprintf(stderr, "\r%s: %.1f / %.1f m, %.0f steps/s, ETA %.0f s   ", label_,
               static_cast<double>(step) * metres_per_step_,
               static_cast<double>(total_) * metres_per_step_, rate, eta);
  std::fflush(stderr);
  shown_ = true;
}

void Progress::interrupt(long step) const {
  const int sig = interruption_signal();
  throw Interrupted(sig, fmt::format("{} at step {} of {}", signal_name(sig), step, total_), step,
                    total_);
}

void Progress::throw_if_stopped(RunOutput& partial) const {
  if (stop_signal_ == 0) return;
  partial.info.complete = false;
  partial.info.stopped = interruption_reason(stop_signal_, partial.info.simulated_s);
  const Interrupted stop(stop_signal_, partial.info.stopped, partial.info.steps, total_);
  throw RunInterrupted(stop, std::move(partial));
}

void Progress::end(long step) {
  if (!shown_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::fprintf(stderr, "\r%s: %.1f m in %.1f s%30s\n", label_,
               static_cast<double>(step) * metres_per_step_, elapsed, "");
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace ttdyn::harness
