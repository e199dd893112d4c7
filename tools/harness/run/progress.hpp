#pragma once
// Progress display of long runs (docs/model.md §12): on a terminal (stderr is a tty) one line, rewritten
// in place with '\r' at most ~4 times a second — simulated distance, steps/s, ETA; silent when
// stderr is not a terminal (CI, pipes, files), so logs and golden runs stay clean. update() is
// called every step: it reads the clock only every `check_every` steps and formats into a fixed
// buffer (no allocation per step).
#include <chrono>
#include <cstdio>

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
  void update(long step) {
    if (!active_ || step < next_check_) return;
    tick(step);
  }
  // Ends the line (the whole distance and the wall time, then a newline) if anything was shown.
  void finish() { end(total_); }

 private:
  void tick(long step);
  void end(long step);

  using Clock = std::chrono::steady_clock;
  char label_[49] = {};
  long total_ = 0;
  double metres_per_step_ = 0.0;
  bool active_ = false;
  bool shown_ = false;
  long next_check_ = 0;
  long check_every_ = 256;  // steps between clock reads (adapted to ~20 reads per second)
  long last_step_ = 0;
  Clock::time_point start_, last_print_, last_check_;
};

}  // namespace ttdyn::harness
