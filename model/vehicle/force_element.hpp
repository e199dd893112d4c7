#pragma once
// Force elements joining point ρ_A on body A to point ρ_B on body B (paper §2.1, Eqs. (1)–(7)).
// Each body's coordinates are relative to its own track frame (measured from its chord
// reference, track_frame_pose.hpp), so the two ends of an element live in different frames. B's
// point is carried into A's frame with the exact pose of B's frame in A's (rotation R_AB and
// origin), and the deflection is measured from the element's free geometry on straight, level
// track, where the two frames differ by the translation (s_B − s_A)·e_x only:
//   Δ = [O_AB + R_AB·q_B] − q_A − [(s_B − s_A)·e_x + n_B + ρ_B − n_A − ρ_A],
// q = n + c + ρ + u + θ × ρ (n = (0, 0, −h_cg), c the chord offset). So the frames' relative yaw
// (±l·κ), their cant difference (track twist) and the chord's yaw in a transition load the
// elements; only the symmetric chord offset is a choice of coordinates and stays out. The rate
// Δ̇ includes the frame rates v·(dO_AB/ds + dR_AB/ds·q_B) (first order: the damper strokes of
// transitions). The force f_A (A's frame) acts on A at its rotated attachment point ρ_A + θ_A × ρ_A
// and −R_ABᵀ·f_A on B at ρ_B + θ_B × ρ_B: with a static preload this keeps the geometric-stiffness
// moments.
#include "model/vehicle/force_laws.hpp"
#include "model/vehicle/rigid_body.hpp"
#include "model/vehicle/track_frame_pose.hpp"

namespace ttdyn::vehicle {

struct Attachment {
  int body_a = 0, body_b = 0;
  Vec3 rho_a = Vec3::Zero(), rho_b = Vec3::Zero();
};

// The pose of B's track frame in A's at one instant, with the common speed along the line.
struct FramePair {
  TrackFramePose pose;
  double speed = 0.0;  // m/s
};

// Relative deflection of B's point with respect to A's point, in A's frame, and its rate; the
// relative rotation of B with respect to A (small angles, A's frame) and its rate.
struct Deflection {
  Vec3 delta = Vec3::Zero(), rate = Vec3::Zero();
  Vec3 rotation = Vec3::Zero(), rotation_rate = Vec3::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // B-frame vector → A-frame vector
};

// Both bodies in frames at different track positions.
Deflection deflection(const Attachment& at, const FramePair& frames, const BodyKinematics& a,
                      const BodyKinematics& b);
// Both bodies in one frame (same track position, or tangent track).
Deflection deflection(const Attachment& at, const BodyKinematics& a, const BodyKinematics& b);

// Applies f_A (A's frame) to A and the reaction to B at the rotated attachment points.
// `b_spins`: B is a wheelset, whose bearings carry no moment about the axle (pitch dropped).
void apply_force(const Attachment& at, const Deflection& d, const Vec3& f_a,
                 const BodyKinematics& a, const BodyKinematics& b, BodyLoad& load_a,
                 BodyLoad& load_b, bool a_spins, bool b_spins);

// Linear spring–damper per axis of A's frame with a static preload: f_A = F0 + K·Δ + C·Δ̇.
struct SpringDamper {
  std::string name;
  Attachment at;
  Vec3 k = Vec3::Zero(), c = Vec3::Zero();
  Vec3 preload = Vec3::Zero();  // static force on A in A's frame (e.g. (0, 0, −W) carrying W)
  Vec3 force(const Deflection& d) const {
    return preload + k.cwiseProduct(d.delta) + c.cwiseProduct(d.rate);
  }
};

// Bilinear damper along one axis of A's frame, with optional series stiffness (Maxwell element,
// one internal state: the damper's own elongation e). Without it F = c(Δ̇); with it
// F = K_s·(Δ − e) and ė = c⁻¹(F).
//
// The Zhai integrator advances second-order systems, so e is carried as a "position" with its rate
// e' in the velocity slot, and the system returns ë = (K_s/c_t)·[(Δ̇ − e') + (c⁻¹(F) − e')], c_t the
// damper slope at e'. For a linear damper the first-order law ė = c⁻¹(K_s(Δ − e)) solves this
// exactly (differentiate it), and any drift e' − c⁻¹(F) decays at the element's own rate K_s/c_t
// (a critically damped double pole): the element's relaxation time c/K_s is kept, and the pole
// enters the Δt stability estimate like any other.
struct BilinearDamper {
  std::string name;
  Attachment at;
  int axis = kX;
  BilinearDamperParameters law;
  int state = -1;  // index of e in the state vector when a Maxwell element, else −1
  bool maxwell() const { return state >= 0; }
  // Force on A along the axis; for a Maxwell element also the internal acceleration.
  double force(const Deflection& d, double e, double de, double* dde) const;
  // Relaxation rate K_s/C2 (the faster branch), 0 without series stiffness.
  double fastest_rate() const { return maxwell() ? law.series_stiffness / law.c2 : 0.0; }
};

struct BumpStop {
  std::string name;
  Attachment at;
  int axis = kY;
  BumpStopParameters law;
  double force(const Deflection& d) const { return bump_stop_force(law, d.delta[axis]); }
};

// Torsional spring on the relative roll of B with respect to A (anti-roll bar): moment on A about
// x is k·Δφ, and its reaction on B. Δφ includes the frames' cant difference (track twist).
struct AntiRollBar {
  std::string name;
  Attachment at;  // the bodies; the attachment points are unused
  double stiffness = 0.0;  // N·m/rad
  double moment(const Deflection& d) const { return stiffness * d.rotation[0]; }
};

}  // namespace ttdyn::vehicle
