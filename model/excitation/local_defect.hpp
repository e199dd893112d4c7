#pragma once
// Single local defects on both rails (docs/model.md §8, the paper's case V1: a 20 m / 10 mm sine).
//
//   sine:    z(s) = A·sin(2π(s − s0)/L)            for s0 ≤ s ≤ s0 + L, 0 elsewhere
//   versine: z(s) = A·(1 − cos(2π(s − s0)/L))/2    for s0 ≤ s ≤ s0 + L, 0 elsewhere
//
// The same z is applied to the left and the right rail, either vertically (z down: A > 0 starts
// with a dip) or laterally (y right: A > 0 first moves both rails to the right).
//
// Slope at the ends: the single-period sine is continuous but its slope jumps from 0 to 2πA/L at
// s0 and from 2πA/L back to 0 at s0 + L (3.1 mrad for 10 mm / 20 m: a 0.26 m/s vertical velocity
// step at 300 km/h). That kink is part of the shape, not a numerical artefact; a peer code shows
// brief wheel unloading at entry and a force spike at exit from it (docs/model.md §8). dz_ds() returns the
// one-sided slope of the defect inside [s0, s0 + L] (the slope jump is at the boundaries; at exactly
// s = s0 or s0 + L the inside value is returned). The versine has zero slope at both ends
// (its curvature still jumps by 2π²A/L²), which is why V1 runs it as the smooth-ends audit variant.
#include "model/excitation/irregularity.hpp"

namespace ttdyn::excitation {

enum class DefectShape { sine, versine };
enum class DefectDirection { vertical, lateral };

struct LocalDefectParameters {
  DefectShape shape = DefectShape::sine;
  DefectDirection direction = DefectDirection::vertical;
  double wavelength = 20.0;  // L [m], > 0
  double amplitude = 0.01;   // A [m], any sign
  double start = 0.0;        // s0 [m]
  // Throws std::invalid_argument naming the field ("irregularity.wavelength", ...).
  void validate() const;
};

class LocalDefect final : public Irregularity {
 public:
  explicit LocalDefect(const LocalDefectParameters& p);
  WheelsetIrregularity at(double s) const noexcept override;

  // The shape alone: z(s) and dz/ds(s) (see the header comment for the ends).
  double z(double s) const noexcept;
  double dz_ds(double s) const noexcept;
  const LocalDefectParameters& parameters() const { return p_; }

 private:
  LocalDefectParameters p_;
  double k_;  // 2π/L [rad/m]
};

}  // namespace ttdyn::excitation
