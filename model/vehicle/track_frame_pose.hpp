#pragma once
// The exact pose of one body's track frame in another's, and the chord offset of a body carried
// between two track points.
//
// Track frame at position s: origin on the track centre line at rail-top level (the roll axis of
// the frame loads), x along the tangent at heading ψ_t(s), then rolled by the cant φ_se(s) about
// that tangent; axes x forward, y right, z down. Its orientation in a level, fixed frame is
// F(s) = Rz(ψ_t)·Rx(φ_se), so B's frame seen from A's is, exactly,
//   R_AB = Rx(φ_A)ᵀ·Rz(ψ_B − ψ_A)·Rx(φ_B),
//   O_AB = Rx(φ_A)ᵀ·∫_{s_A}^{s_B} (cos(ψ_t − ψ_A), sin(ψ_t − ψ_A), 0) dσ     (flat alignment).
// Both ends advance together along the line (s_A = s_0 + v·t + x_A): with the frame's rotation
// per unit length ω(s) = (dφ_se/ds, κ·sin φ_se, κ·cos φ_se) in its own axes (from dF/ds = F·[ω]×),
//   dR_AB/ds = R_AB·[ω_B]× − [ω_A]×·R_AB,   dO_AB/ds = R_AB·e_x − e_x − ω_A × O_AB,
// and the element rates get v times these (first order in κ, dκ/ds, dφ_se/ds: the frame rates).
//
// Chord offset: a body carried by two supports at s ± l (a car body on its bogies, a bogie frame
// on its wheelsets) rests on the chord between them, not on its own track point — by the sagitta
// ≈ l²κ/2 (64 mm for a car body on R = 600 m). That offset is a choice of coordinates, so each
// body's coordinates are measured from the midpoint of its supports' references (their frame
// origins plus their own chord offsets) expressed in its frame; everything else the geometry
// does (relative yaw ±l·κ, cant difference, the chord's yaw in a transition) is a deflection.
#include <Eigen/Core>

#include "model/line/alignment.hpp"

namespace ttdyn::vehicle {

struct TrackFramePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   // B-frame vector → A-frame vector
  // O_AB − (s_B − s_A)·e_x: B's origin relative to where it sits on straight, level track (zero
  // there, exactly, so tangent track gives the same bits as a plain translation).
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Matrix3d dR_ds = Eigen::Matrix3d::Zero();    // along the common advance, 1/m
  Eigen::Vector3d doffset_ds = Eigen::Vector3d::Zero();
  // Small rotation vector of R (axis·sin angle) and its derivative along the advance.
  Eigen::Vector3d rotation() const;
  Eigen::Vector3d drotation_ds() const;
};

// Pose of the frame at s_b (state b) in the frame at s_a (state a). The origin integral uses
// Simpson's rule with panels of at most 0.5 m (the heading is C² along the line; the error is
// below 1e−8 m for the lengths of a car). Allocation-free.
TrackFramePose track_frame_pose(const line::Alignment& line, double s_a,
                                const line::AlignmentState& a, double s_b,
                                const line::AlignmentState& b);

// Reference offset of a body in its own track frame (zero for a body without supports, such as a
// wheelset) with its derivatives along the advance.
struct ChordOffset {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d d_ds = Eigen::Vector3d::Zero();    // m/m
  Eigen::Vector3d d2_ds2 = Eigen::Vector3d::Zero();  // 1/m (for the frame's inertial load)
};

// Chord offset of a body P at state p, supported at ±l along the line (its front support at
// pose `front` with its own chord offset cf and curvature kf, the rear one likewise). The offset
// and its first derivative are exact; the second derivative is the small-angle form
// ½·[κ(s + l) + κ(s − l) − 2κ(s)] (d²/ds² of ∫(l − σ)κ dσ for both supports), turned by P's
// cant, plus the mean of the supports' own — it enters only the frame's inertial load M·v²·c''.
ChordOffset chord_offset(const line::AlignmentState& p, const TrackFramePose& front,
                         const ChordOffset& cf, double kf, const TrackFramePose& rear,
                         const ChordOffset& cr, double kr);

}  // namespace ttdyn::vehicle
