#pragma once
// Geometry of the moving-support window (paper §2.5, Fig. 8; docs/model.md §6). The window [0, l_r]
// travels with the train; the N = l_r/d sleepers move backward through it at the train speed v.
// The sleeper chain is a ring: at time t the sleeper stored in slot s is at window position
//   ξ_s(t) = ε0 − v·t + s·d  (mod l_r),
// so all sleepers share one offset ε(t) ∈ [0, d) and window index n holds slot (n + head) mod N.
// A sleeper leaving the rear re-enters at the front (index N−1); the track re-initializes it to
// its static (zero) state there.
#include <cmath>

namespace ttdyn::track {

class MovingWindow {
 public:
  MovingWindow() = default;
  MovingWindow(int sleepers, double spacing, double initial_offset, double speed)
      : n_(sleepers), d_(spacing), eps0_(initial_offset), v_(speed) {}

  int sleepers() const { return n_; }
  double spacing() const { return d_; }
  double length() const { return n_ * d_; }
  double speed() const { return v_; }
  double initial_offset() const { return eps0_; }

  struct Geometry {
    double offset;  // ε ∈ [0, d): position of window index 0
    long wraps;     // floor((ε0 − v·t)/d): decreases by one each time a sleeper re-enters
    int head;       // slot at window index 0
  };
  Geometry at(double t) const {
    const double D = eps0_ - v_ * t;
    const double w = std::floor(D / d_);
    double eps = D - w * d_;
    if (eps >= d_) eps -= d_;  // guard the rounding of D − w·d at the top of the range
    if (eps < 0.0) eps = 0.0;
    const long wl = static_cast<long>(w);
    long head = (-wl) % n_;
    if (head < 0) head += n_;
    return {eps, wl, static_cast<int>(head)};
  }
  int slot(const Geometry& g, int index) const {
    const int s = g.head + index;
    return s >= n_ ? s - n_ : s;
  }

 private:
  int n_ = 1;
  double d_ = 1.0, eps0_ = 0.0, v_ = 0.0;
};

}  // namespace ttdyn::track
