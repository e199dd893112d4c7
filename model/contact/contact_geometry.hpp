#pragma once
// Wheel–rail contact geometry of one wheel on its rail (docs/model.md §7.1): the trace-line / minimum
// vertical distance method (Wang 1984, as used by the paper §2.4) for a wheelset that is displaced,
// rolled and yawed, on a rail that is itself displaced laterally and vertically and rolled.
//
// Frames and signs
//  * Track frame (docs/model.md §3): x forward, y to the right, z down; roll φ about x (positive turns +y
//    toward +z, i.e. lowers the right side), yaw ψ about z (positive turns the nose to the right).
//  * Each side is computed in its SIDE-LOCAL frame: the right side is the track frame; the left side is
//    its mirror image y → −y (so φ → −φ, ψ → −ψ, lateral displacements change sign). In that frame
//    +y points to the field side of the rail on either side, and both sides share one algorithm.
//  * Wheelset pose: y (lateral displacement of the axle centre), z (its vertical displacement, down;
//    z = 0 puts the axle centre `nominal_radius` above the z = 0 plane of the undisplaced rail
//    profiles, which is the rail crown), roll, yaw.
//  * Rail pose at the wheel: lateral y and vertical z displacement of the rail cross-section and its
//    roll about the rail's torsion centre (Mounting::torsion_centre_depth below the rail top); the
//    track irregularity at the wheel is added to these by the caller (WheelRailPair does this).
//
// Method. Each wheel profile point, swept round the axle, gives the one point of its circle whose
// surface normal is perpendicular to the rail axis x (the trace line; solved in closed form from the
// rotated normal). The trace line is carried into the rail's own cross-section frame and the vertical
// distance (along the rail's own z) to the rail profile is evaluated. A coarse pass over the uniformly
// sampled wheel finds the local minima (candidates); each one within 1 mm of the deepest is refined
// on the cubic splines (two parabolic steps, then Newton on the central-difference slope, to
// ~1e−11 m in arc length). Every candidate is reported with its full contact geometry: each
// penetrating one is a contact patch of its own (multi-point contact: tread and flange carry load
// together during flanging; WheelRailPair gives each its Hertz and creep forces). Separation
// Δz > 0 is a gap (no force); Δz < 0 a penetration.
// The coarse pass runs on per-sample constants prepared at construction (trace line in closed form
// with one square root, the pose folded into one affine map to the rail frame, rail segment slopes);
// it only brackets the minima, which the refinement then finds on the splines with the exact trace
// and cached spline segments, so the result does not depend on the coarse arithmetic beyond round-off.
// It visits only the samples that can lie over the rail in the pose (bisection on the axle
// coordinate where that rises along the arc); the refinement evaluates points and tangents only
// (Profile::tangent_at), describe() the curvatures too, at the rail point the refinement's last
// evaluation of the minimum solved for (not solved again).
// Nothing allocates; the cost of one wheel's contact is measured by suites/bench/contact_wheel.cpp.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "model/contact/mounting.hpp"
#include "model/contact/profile.hpp"

namespace ttdyn::contact {

struct WheelsetPose {
  double y = 0.0, z = 0.0;        // [m] track frame
  double roll = 0.0, yaw = 0.0;   // [rad]
};

struct RailPose {
  double y = 0.0, z = 0.0;  // [m] track frame
  double roll = 0.0;        // [rad] about the torsion centre, track-frame sign
};

// One refined local minimum of the vertical distance: a contact point and its geometry.
struct ContactPoint {
  double separation = 0.0;        // Δz [m] (rail-frame vertical), negative = penetration
  // Contact angle δ [rad], the angle of the common normal from the vertical, positive when the normal
  // on the wheel leans toward the track centre (tread ≈ +0.02…0.05, flange ≈ +1.2, both sides).
  double contact_angle = 0.0;     // relative to the track frame's vertical
  double contact_angle_rail = 0.0;   // relative to the rail cross-section's own vertical
  double wheel_angle = 0.0;       // profile slope angle in the wheel's own frame (for cos δ / r)
  double rolling_radius = 0.0;    // wheel radius at the contact point [m]
  double wheel_profile_y = 0.0, rail_profile_y = 0.0;  // [m] profile-frame lateral coordinates
  double wheel_s = 0.0, rail_s = 0.0;                  // [m] arc lengths
  // Contact point (on the wheel) in the side-local track frame [m].
  double x = 0.0, y = 0.0, z = 0.0;
  // Principal curvatures [1/m], positive for a surface that is convex toward the other body.
  double wheel_curvature_rolling = 0.0;     // cos(wheel_angle) / rolling_radius
  double wheel_curvature_transverse = 0.0;  // profile curvature of the wheel
  double rail_curvature_transverse = 0.0;   // profile curvature of the rail (rail straight along x)
  // Shared penetration [m, ≥ 0]: when this minimum and a neighbouring one lie in ONE connected
  // interpenetration region (the highest point of Δz between them also penetrates), the part of the
  // penetration both share (see contact_geometry.cpp, "Merged minima"); 0 for a separate patch.
  double shared_penetration = 0.0;
};

// One strip of an interpenetration region (WheelRailGeometry::sample_region): what a non-Hertzian
// normal contact needs of its point, the angles as their cosines and sines taken from the profiles'
// unit tangents (cos δ_rail = t_y, sin δ_rail = −t_z of the rail; cos of the wheel's slope = t_y of
// the wheel), so a strip costs no inverse trigonometry.
struct RegionStrip {
  double wheel_s = 0.0;                      // [m] arc length of the strip centre
  double separation = 0.0;                   // Δz [m], as ContactPoint::separation
  double cos_angle_rail = 1.0;               // cos of ContactPoint::contact_angle_rail
  double cos_angle = 1.0, sin_angle = 0.0;   // of ContactPoint::contact_angle (track frame)
  double rolling_curvature = 0.0;            // ContactPoint::wheel_curvature_rolling [1/m]
};

// The contact of the deepest minimum (the base), and every refined local minimum within 1 mm of
// it, deepest first (candidates[0] is the base). Each penetrating one is a contact patch.
struct ContactGeometry : ContactPoint {
  bool found = false;             // false when no wheel point lies over the rail profile
  static constexpr std::size_t max_candidates = 4;
  std::array<ContactPoint, max_candidates> candidates{};
  std::size_t candidate_count = 0;
};

struct GeometrySearchOptions {
  // [m] coarse pass along the wheel arc; the minima it brackets are refined on the splines, so this
  // sets only how close two separate minima may lie (validated against a 2 µm scan in the tests).
  double wheel_sample_spacing = 5.0e-4;
  double rail_sample_spacing = 2.0e-4;   // [m] rail lookup table (coarse pass only)
};

// Pose expressed in the side-local frame (mirrored for the left side).
struct LocalPose {
  WheelsetPose wheelset;
  RailPose rail;
};

class WheelRailGeometry {
 public:
  // Copies the profiles. The rail profile is turned by `rail_inclination` about its origin.
  WheelRailGeometry(const Profile& wheel, const Profile& rail, const Mounting& mounting, Side side,
                    const GeometrySearchOptions& options = {});

  Side side() const { return side_; }
  const Mounting& mounting() const { return mounting_; }
  // Lateral position of the rail profile's origin (y = 0, the crown) in the side-local frame [m].
  double rail_origin_y() const { return rail_origin_y_; }
  // Axle coordinate of the wheel profile's y = 0 (the taping line) [m], side-local.
  double wheel_origin_y() const { return wheel_origin_y_; }
  // Depth of the torsion centre below the rail profile origin [m] (rail frame).
  double torsion_centre_z() const { return torsion_centre_z_; }

  // Mirrors a real track-frame pose into this side's local frame.
  LocalPose to_local(const WheelsetPose& ws, const RailPose& rail) const;

  // Direct search. No allocation.
  void evaluate_local(const LocalPose& pose, ContactGeometry& out) const;
  void evaluate(const WheelsetPose& ws, const RailPose& rail, ContactGeometry& out) const {
    evaluate_local(to_local(ws, rail), out);
  }

  // Vertical distance from the wheel's trace-line point at wheel arc length s to the rail, for the
  // given local pose (the function the search minimises; exposed for tests). Returns +inf when the
  // point is not over the rail profile.
  double separation_at(const LocalPose& pose, double wheel_s) const;

  // The connected interpenetration region (Δz < 0) around wheel arc length s0, in strips of equal
  // width for a non-Hertzian normal contact (kik_piotrowski.hpp). The edges are bracketed by
  // walking out from s0 over the coarse pass's samples (each bracket confirmed on the splines) and
  // solved for Δz = 0 on the splines to ~1e-11 m, so they (and the strips, which divide [lo, hi]
  // evenly) move continuously with the pose and do not depend on where the samples fell. Fills
  // every element of `strips` (centres lo + (i + ½)·h, each with its RegionStrip); `region` gets
  // lo, hi [m]. The walk stays within `bounds` (e.g. the cols that separate this region from its
  // neighbours). Returns false when Δz(s0) ≥ 0. No allocation.
  bool sample_region(const LocalPose& pose, double s0, std::span<RegionStrip> strips,
                     std::array<double, 2>& region,
                     std::array<double, 2> bounds = {0.0, 1e300}) const;
  // The highest point of the wheel–rail distance between two minima at arc lengths s_a < s_b (golden
  // section, to ~1e-9 m): {its arc length, Δz there}.
  std::array<double, 2> col_between(const LocalPose& pose, double s_a, double s_b) const;
  // The full geometry of the trace-line point at wheel arc length s (separation included).
  ContactPoint point_at(const LocalPose& pose, double wheel_s) const;

  const Profile& wheel_profile() const { return wheel_; }
  const Profile& rail_profile() const { return rail_; }

 private:
  struct PoseCache;
  struct Eval {
    bool ok = false;
    double separation = 0.0;
    double px = 0, py = 0, pz = 0;     // wheel point, side-local track frame
    double rail_y = 0, rail_z = 0;     // wheel point in the rail frame
  };
  // Segment hints of the refinement (wheel knots, rail samples, rail knots).
  struct Hints {
    std::size_t wheel = 0, rail_sample = 0, rail_knot = 0;
  };
  // Pose-independent data of one wheel sample for the coarse pass.
  struct CoarseSample {
    double axle_y;    // axle coordinate of the point (wheel_origin_y + y) [m]
    double radius;    // nominal radius + z [m]
    double abs_ty;    // |t_y| of the unit tangent
    double slope;     // t_z / t_y (0 where t_y = 0; such a point is rejected by abs_ty)
  };
  PoseCache make_cache(const LocalPose& pose) const;
  Eval trace(const PoseCache& c, double y_p, double z_p, double ty, double tz) const;
  double rail_z_linear(double y, std::size_t& hint) const;
  // How much of the profiles' geometry a point carries: the search minimises Δz on points and
  // tangents alone; describe() needs the curvatures too (Profile::tangent_at, Profile::at).
  enum class Detail { tangent, curvature };
  ProfileSample rail_at_y(double y, Hints& hints, Detail detail) const;
  // The wheel's trace-line point at arc length s, its trace and the rail point under it; separation
  // is +inf when the point is not over the rail profile (then `rail` is not set).
  struct TracedPoint {
    ProfileSample wheel, rail;
    Eval trace;
    double separation = 0.0;
  };
  TracedPoint traced_point(const PoseCache& c, double s, Hints& hints, Detail detail) const;
  double refined_separation(const PoseCache& c, double s, double& rail_s, Hints& hints) const;
  double coarse_separation(const PoseCache& c, std::size_t i, std::size_t& hint) const;
  ContactPoint describe(const PoseCache& c, double wheel_s, double separation, Hints& hints) const;
  // describe() from the wheel point, its trace and the rail point already evaluated.
  ContactPoint describe(const PoseCache& c, double wheel_s, double separation,
                        const ProfileSample& w, const Eval& t, const ProfileSample& r) const;
  // The edge of the region between s_in (Δz < 0) and s_out (Δz ≥ 0 or off the rail).
  double region_edge(const PoseCache& c, double s_in, double f_in, double s_out, double f_out,
                     Hints& hints) const;
  void share_merged_penetration(const PoseCache& c, ContactGeometry& out) const;
  // The steps of evaluate_local: the coarse pass's deepest local minima (value, sample index),
  // then per candidate a bracketing and a Newton polish on the splines.
  struct CoarseMinimum {
    double value;
    std::size_t index;
  };
  using CoarseMinima = std::array<CoarseMinimum, ContactGeometry::max_candidates>;
  std::size_t coarse_minima(const PoseCache& c, CoarseMinima& best) const;
  // The wheel samples [first, end) that can lie over the rail in this pose (all of them unless the
  // wheel's axle coordinate rises along the arc); coarse_separation is +inf outside.
  std::array<std::size_t, 2> coarse_range(const PoseCache& c) const;
  double separation_at(const PoseCache& c, double s, Hints& hints) const;
  // A minimum being refined: its wheel arc length, Δz there and the rail arc length under it.
  struct Minimum {
    double wheel_s, separation, rail_s;
  };
  void bracket_minimum(const PoseCache& c, Minimum& m, double& h, Hints& hints) const;
  void polish_minimum(const PoseCache& c, Minimum& m, double h, Hints& hints) const;

  Profile wheel_, rail_;
  Mounting mounting_;
  Side side_;
  SampledProfile wheel_samples_, rail_samples_;
  std::vector<CoarseSample> coarse_wheel_;
  bool coarse_axle_y_rises_ = false;  // coarse_wheel_[i].axle_y non-decreasing in i
  double coarse_max_radius_ = 0.0;    // largest coarse_wheel_[i].radius [m]
  std::vector<double> rail_slope_;  // dz/dy of rail sample segment i (0 where dy = 0)
  double rail_origin_y_ = 0.0, wheel_origin_y_ = 0.0, torsion_centre_z_ = 0.0;
};

// Turns profile points by `angle` [rad] about the origin, positive turning +y toward +z (the roll
// sign of docs/model.md §3 in the side-local frame).
Profile rotated_profile(const Profile& p, double angle);

}  // namespace ttdyn::contact
