#pragma once
// A wheel or rail cross-section profile as a smooth curve parametrised by arc length (docs/model.md §7.1).
//
// Frame of every profile (the "side-local profile frame"), SI units [m]:
//   y  lateral, positive toward the FIELD side (away from the track centre line),
//   z  vertical, positive DOWN (docs/model.md §3).
// A wheel profile has its material above the curve (smaller z), a rail profile below it (larger z).
// The curve is oriented so that y increases from the first to the last point; a wheel therefore runs
// from the flange back over the flange to the field side, a rail from the gauge face over the crown
// to the field side. Near-vertical runs (a gauge face whose y changes by 1e-9 m per point) are
// fine because the parameter is the arc length, not y.
//
// Interpolation: natural cubic splines y(s), z(s) through the points, s the cumulative chord length.
// Curvature is the signed curvature dγ/ds of the curve, γ = atan2(dz/ds, dy/ds).
#include <cstddef>
#include <string>
#include <vector>

namespace ttdyn::contact {

struct ProfilePoint {
  double y = 0.0;  // [m], toward the field side
  double z = 0.0;  // [m], down
};

// One point of the interpolated curve.
struct ProfileSample {
  double s = 0.0;          // arc length [m]
  double y = 0.0, z = 0.0; // position [m]
  double ty = 1.0, tz = 0.0;  // unit tangent (direction of increasing s)
  double curvature = 0.0;     // dγ/ds [1/m]; positive when the tangent turns from +y toward +z
};

class Profile {
 public:
  // Validates (throws std::invalid_argument naming `name` and the point index): at least 10 points,
  // finite values, no zero-length step, and no reversal along the arc (consecutive chords must not
  // turn by 90° or more). Reorders the points if y decreases from first to last.
  Profile(std::vector<ProfilePoint> points, std::string name);

  const std::string& name() const { return name_; }
  double length() const { return s_.back(); }
  std::size_t point_count() const { return s_.size(); }
  const std::vector<ProfilePoint>& points() const { return points_; }

  // Interpolated point at arc length s (clamped to [0, length()]); binary search for the segment.
  ProfileSample at(double s) const;
  // The same point, trying the knot segment `hint` (and its neighbours) before the binary search,
  // and leaving the segment used in `hint`: identical results, O(1) for a search that moves in
  // small steps (the contact refinement).
  ProfileSample at(double s, std::size_t& hint) const;
  // The same point without its curvature (left 0): identical s, y, z, ty, tz, without the second
  // derivatives and their division, for the contact search's inner loops.
  ProfileSample tangent_at(double s, std::size_t& hint) const;
  // Index i of the knot segment [s_i, s_{i+1}] containing s.
  std::size_t segment_of(double s) const;
  std::size_t segment_of(double s, std::size_t hint) const;

  double y_min() const { return y_min_; }
  double y_max() const { return y_max_; }
  double z_min() const { return z_min_; }  // the highest point (z down)

 private:
  ProfileSample evaluate(double s, std::size_t segment, bool with_curvature) const;

  std::string name_;
  std::vector<ProfilePoint> points_;
  std::vector<double> s_;        // knot arc lengths
  std::vector<double> y2_, z2_;  // spline second derivatives at the knots
  std::vector<ProfilePoint> chord_slope_;  // (Δy, Δz)/Δs of each knot segment
  double y_min_ = 0, y_max_ = 0, z_min_ = 0;
};

// The profile resampled at (nearly) uniform arc-length spacing, for the coarse contact search.
// Built once; the vectors are never resized afterwards.
struct SampledProfile {
  std::vector<ProfileSample> samples;
  static SampledProfile from(const Profile& p, double spacing);
};

}  // namespace ttdyn::contact
