#pragma once
// A rigid wheelset resting on both rails (docs/model.md §7.1): for a given lateral displacement and yaw,
// the vertical displacement z and roll φ at which both wheels just touch (Δz = 0 on each side).
// Used by `ttdyn contact`, the equivalent conicity and the static start of the coupled system.
#include "model/contact/contact_geometry.hpp"

namespace ttdyn::contact {

struct RigidWheelsetState {
  WheelsetPose pose;                // y, yaw as asked; z, roll solved
  ContactGeometry left, right;      // contact geometry in that pose (side-local frames)
  int iterations = 0;
  // Rolling-radius difference r_R − r_L [m].
  double rolling_radius_difference() const { return right.rolling_radius - left.rolling_radius; }
};

class RigidWheelset {
 public:
  // Keeps references: both geometries must outlive this object.
  RigidWheelset(const WheelRailGeometry& left, const WheelRailGeometry& right);

  // Throws std::runtime_error if a wheel is not over its rail or the roll leaves ±0.1 rad.
  RigidWheelsetState equilibrium(double y, double yaw, const RailPose& rail_left = {},
                                 const RailPose& rail_right = {}) const;

  // Equivalent conicity by the harmonic method: the wheelset oscillates y = A·sin t (yaw 0,
  // equilibrium height and roll at each y); λ_e = b1 / (2A) with b1 = (1/π)∫₀^{2π} Δr(A sin t) sin t dt
  // the first Fourier coefficient of the rolling-radius difference (a conical wheelset, Δr = 2λy,
  // gives λ_e = λ exactly). Midpoint rule with `points` nodes.
  double equivalent_conicity(double amplitude, int points = 128) const;

  const WheelRailGeometry& left() const { return left_; }
  const WheelRailGeometry& right() const { return right_; }

 private:
  const WheelRailGeometry& left_;
  const WheelRailGeometry& right_;
};

}  // namespace ttdyn::contact
