#pragma once
// Progress display of long runs (docs/model.md §12): on a terminal (stderr is a tty) one line, rewritten
// in place with '\r' at most ~4 times a second — simulated distance, steps/s, ETA; silent when
// stderr is not a terminal (CI, pipes, files), so logs and golden runs stay clean. update() is
// called every step: it reads the clock only every `check_every` steps and formats into a fixed
// buffer (no allocation per step).
//
// It is also where the time loops notice SIGINT/SIGTERM (io/interruption.hpp): update() and
// stop_requested() load the stop flag every step (one relaxed atomic load), so a run stops within a
// step of the signal.
#include <chrono>
#include <cstdio>

#include "tools/harness/io/interruption.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {

class Progress {
 public:
  // label: printed before the numbers (e.g. the case id; copied, truncated to 48 characters).
  // total_steps, metres_per_step: for the distance and the ETA. enabled: false forces silence
  // (tests); the display is on only when also isatty(stderr).
  Progress(const char* label, long total_steps, double metres_per_step, bool enabled = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  bool active() const { return active_; }
  // Called after every step. Once SIGINT/SIGTERM arrived it throws Interrupted (with the step):
  // the rows recorded so far are lost with the loop's locals. A loop that keeps them calls
  // stop_requested() instead.
  void update(long step) {
    if (interruption_signal() != 0) interrupt(step);
    if (!active_ || step < next_check_) return;
    tick(step);
  }
  // update() for a loop that keeps its rows on a signal:
  //   if (progress.stop_requested(n)) { done = n; break; }
  // and after the loop, with partial.info.simulated_s set to the time reached:
  //   progress.throw_if_stopped(out);
  bool stop_requested(long step) {
    if (const int sig = interruption_signal(); sig != 0) {
      stop_signal_ = sig;
      acknowledge_interruption();  // the rows kept so far are being completed and written
      return true;
    }
    update(step);
    return false;
  }
  // If stop_requested() returned true: marks `partial` complete = false, stopped = "SIGINT at t =
  // <partial.info.simulated_s> s", and throws RunInterrupted with it.
  void throw_if_stopped(RunOutput& partial) const;
  // Ends the line (the whole distance and the wall time, then a newline) if anything was shown.
  void finish() { end(total_); }

 private:
  void tick(long step);
  void end(long step);
  [[noreturn]] void interrupt(long step) const;

  using Clock = std::chrono::steady_clock;
  char label_[49] = {};
  long total_ = 0;
  double metres_per_step_ = 0.0;
  bool active_ = false;
  bool shown_ = false;
  long next_check_ = 0;
  long check_every_ = 256;  // steps between clock reads (adapted to ~20 reads per second)
  long last_step_ = 0;
  int stop_signal_ = 0;  // the signal stop_requested() reported
  Clock::time_point start_, last_print_, last_check_;
};

}  // namespace ttdyn::harness
