#pragma once
// The track-irregularity interface the coupled system queries per wheel per step (docs/model.md §8).
//
// Conventions (docs/model.md §3): z is downward, so a positive vertical irregularity is a dip; y is to the
// right looking forward, so a positive lateral irregularity moves that rail to the right. Left/right
// as seen looking forward. Values are in m, slopes d/ds are dimensionless (m/m); the coupled system
// multiplies a slope by the speed to get the rate used in the creepages.
//
// Implementations are immutable after construction, do not allocate in evaluate(), and are safe to
// query from several threads.
#include <cstddef>

namespace ttdyn::excitation {

enum class Rail : std::size_t { left = 0, right = 1 };

// Irregularity of one rail at one track position.
struct RailIrregularity {
  double vertical = 0.0;       // m, + = dip (z down)
  double lateral = 0.0;        // m, + = to the right
  double d_vertical_ds = 0.0;  // dimensionless
  double d_lateral_ds = 0.0;   // dimensionless
};

// Both rails at one track position (one wheelset).
struct WheelsetIrregularity {
  RailIrregularity left, right;
  const RailIrregularity& operator[](Rail r) const { return r == Rail::left ? left : right; }
};

class Irregularity {
 public:
  virtual ~Irregularity() = default;
  // Both rails at track position s [m]. Never allocates; defined for every finite s.
  virtual WheelsetIrregularity at(double s) const noexcept = 0;
  // One rail only (same cost: both rails are interpolated together).
  RailIrregularity rail_at(Rail rail, double s) const noexcept { return at(s)[rail]; }
};

// A perfect track.
class NoIrregularity final : public Irregularity {
 public:
  WheelsetIrregularity at(double) const noexcept override { return {}; }
};

}  // namespace ttdyn::excitation
