#pragma once
// Rails from the four track-geometry components and back (docs/model.md §8) — the one place the sign
// convention lives:
//   z_L = p − c/2,  z_R = p + c/2     (p vertical profile, c = z_R − z_L cross-level, z down:
//                                      c > 0 means the left rail is high, like the cant φ_se > 0)
//   y_L = a − g/2,  y_R = a + g/2     (a alignment, g = y_R − y_L gauge, y right: g > 0 = wider)
// For the German spectra the cross-level angle θ_c gives c = 2b·θ_c, i.e. z_L/R = p ∓ b·θ_c
// (track_spectra.hpp); θ_c > 0 is a positive roll about x (right rail down, left up).
#include "model/excitation/irregularity.hpp"

namespace ttdyn::excitation {

struct ComponentValues {
  double vertical_profile = 0.0, alignment = 0.0, cross_level = 0.0, gauge = 0.0;
};

inline void rails_from_components(const ComponentValues& v, const ComponentValues& slope,
                                  RailIrregularity& left, RailIrregularity& right) {
  left.vertical = v.vertical_profile - 0.5 * v.cross_level;
  right.vertical = v.vertical_profile + 0.5 * v.cross_level;
  left.lateral = v.alignment - 0.5 * v.gauge;
  right.lateral = v.alignment + 0.5 * v.gauge;
  left.d_vertical_ds = slope.vertical_profile - 0.5 * slope.cross_level;
  right.d_vertical_ds = slope.vertical_profile + 0.5 * slope.cross_level;
  left.d_lateral_ds = slope.alignment - 0.5 * slope.gauge;
  right.d_lateral_ds = slope.alignment + 0.5 * slope.gauge;
}

// The inverse (exact): p = (z_L + z_R)/2, c = z_R − z_L, a = (y_L + y_R)/2, g = y_R − y_L.
inline ComponentValues components_from_rails(double z_left, double z_right, double y_left,
                                             double y_right) {
  return {0.5 * (z_left + z_right), 0.5 * (y_left + y_right), z_right - z_left, y_right - y_left};
}

}  // namespace ttdyn::excitation
