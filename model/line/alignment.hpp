#pragma once
// The line's design geometry (docs/model.md §1, §3, §4), used by vehicles and track alike: a line
// of segments — tangent, transition, circular curve, left or right hand — giving the curvature κ(s)
// and cant angle φ_se(s) with their derivatives, the heading ψ_t(s) = ∫κ ds, and the relative pose of the track frames at two positions (used to carry force
// elements between bodies that sit at different s on a curve).
//
// Signs (docs/model.md §3): κ > 0 for a curve turning right; φ_se > 0 when the left rail is high, so a
// right-hand curve has κ > 0 and φ_se > 0. Cant h is measured over 1.5 m: φ_se = asin(h / 1.5 m).
//
// Transitions ramp curvature and cant between the neighbouring segments. The default ramp is a
// half-cosine, r(u) = (1 − cos πu)/2 with u ∈ [0, 1] along the transition, whose slope is zero at
// both ends, so φ̈_se stays bounded (docs/model.md §4). The linear ramp r(u) = u is an option: then
// dφ_se/ds jumps at the ramp ends, which the vehicle applies as a velocity change of the frame
// (cant_rate_jumps()), never as a sampled impulse.
#include <vector>

namespace ttdyn::line {

enum class SegmentKind { tangent, transition, circle };
enum class CurveHand { left, right };
enum class RampShape { half_cosine, linear };

struct AlignmentSegment {
  SegmentKind kind = SegmentKind::tangent;
  double length = 0.0;  // m
  // circle only:
  double radius = 0.0;  // m, > 0
  double cant = 0.0;    // m, cant height h over 1.5 m (≥ 0; the hand sets the sign)
  CurveHand hand = CurveHand::right;
};

// The track frame at one position s.
struct AlignmentState {
  double curvature = 0.0;       // κ, 1/m
  double dcurvature_ds = 0.0;   // dκ/ds, 1/m²
  double cant_angle = 0.0;      // φ_se, rad
  double dcant_ds = 0.0;        // dφ_se/ds, rad/m
  double d2cant_ds2 = 0.0;      // d²φ_se/ds², rad/m² (smooth part; see cant_rate_jumps)
  double heading = 0.0;         // ψ_t = ∫κ ds from the line's start, rad
};

// Pose of the frame at s_to seen from the frame at s_from (small angles; docs/model.md §4).
struct RelativeFrame {
  double yaw = 0.0;      // ψ_t(s_to) − ψ_t(s_from), rad
  double roll = 0.0;     // φ_se(s_to) − φ_se(s_from), rad
  double dx = 0.0;       // origin of s_to in the s_from frame, m (longitudinal)
  double dy = 0.0;       // lateral, m (> 0 to the right)
};

class Alignment {
 public:
  static constexpr double kCantBase = 1.5;  // m, the base over which cant h is measured

  // An endless tangent.
  Alignment() = default;
  // Segments start at s = start_s; before the first and after the last segment the line continues
  // with the end values (straight tangent if the line starts/ends on tangent). A transition takes
  // its end values from its neighbours (tangent: κ = 0, h = 0). Throws std::invalid_argument
  // naming the segment and the field.
  explicit Alignment(std::vector<AlignmentSegment> segments,
                     RampShape ramp = RampShape::half_cosine, double start_s = 0.0);

  AlignmentState at(double s) const;
  double heading(double s) const { return at(s).heading; }
  RelativeFrame relative(double s_from, double s_to) const;
  RampShape ramp() const { return ramp_; }
  double start() const { return start_s_; }
  double end() const;

  // Linear ramp only: sum of the jumps of dφ_se/ds (rad/m) at the ramp ends in (s0, s1]. Zero for
  // the half-cosine ramp, whose slope is continuous.
  double cant_rate_jumps(double s0, double s1) const;

 private:
  struct Piece {
    double s0, length;
    double k0, k1;  // curvature at start / end
    double h0, h1;  // signed cant height at start / end (m; > 0 left rail high)
    bool ramp;      // transition (ramped) or constant
    double heading0;
  };
  std::vector<Piece> pieces_;
  RampShape ramp_ = RampShape::half_cosine;
  double start_s_ = 0.0;
  double linear_cant_slope(const Piece& p) const;  // dh/ds of a linear ramp (m/m), else 0
};

}  // namespace ttdyn::line
