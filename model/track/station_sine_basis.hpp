#pragma once
// The rail's sine basis at the wheels' load points, and the two products the time loop needs with
// it (docs/model.md §6, §13): the rail motion under every wheel and the modal loads of all wheel
// loads, for all points in one pass over the modes.
//
// Every rail family (lateral and vertical bending, torsion) has the mode shapes amp·sin(kπξ/l_r)
// [Ling Eq. 13] [Ling Eq. 14] [Ling Eq. 15]: one basis b_k(ξ) = sin(kπξ/l_r) serves the three
// families (their amplitudes are applied per point) and both rails, so the basis is kept once per
// station, a distinct window position (the two wheels of a wheelset share theirs).
//   read     out[s][c] = Σ_k b_k(ξ_s)·panel[k][c]   (c < kReadColumns: family × rail × x, v)
//   scatter  out[k][c] = Σ_s b_k(ξ_s)·loads[s][c]   (c < kLoadColumns: family × rail)
// Each output is one sum in a fixed order (over k, resp. over s, ascending), whatever the
// vectorisation or the thread count: the threads split the outputs, never a sum, so results are
// bit-identical for any `run.threads`. Nothing allocates after reset().
#include <vector>

namespace ttdyn::track {

class StationSineBasis {
 public:
  static constexpr int kReadColumns = 12;  // 3 families × 2 rails × (displacement, rate)
  static constexpr int kLoadColumns = 6;   // 3 families × 2 rails

  // Room for `capacity` stations of `modes` modes each (allocates; no station active).
  void reset(int modes, int capacity);
  // Station s (< capacity) at window position xi of a window of length `length`: std::sin per mode.
  // Stations up to s become active.
  void set_station(int s, double xi, double length);
  int modes() const { return m_; }
  int stations() const { return active_; }
  int capacity() const { return capacity_; }
  // b_k(ξ_s) for k = 0 … modes−1 (mode k + 1), contiguous.
  const double* station(int s) const { return basis_.data() + std::size_t(s) * m_; }

  // panel: modes × kReadColumns, row-major; out: stations × kReadColumns, row-major (overwritten).
  void read(const double* panel, double* out) const;
  // loads: stations × kLoadColumns, row-major; out: modes × kLoadColumns, row-major (overwritten).
  void scatter(const double* loads, double* out) const;

 private:
  int m_ = 0, capacity_ = 0, active_ = 0;
  std::vector<double> basis_;  // station-major: station s's modes contiguous
};

}  // namespace ttdyn::track
