#pragma once
// Rigid body with 6 DOF and small rotations (paper Eqs. (1)–(3), docs/model.md §4). The coordinates of a
// body are relative to the track frame at its own track position s: translation u = (X, Y, Z) of
// the CG and rotation θ = (φ, β, ψ) (roll, pitch, yaw), measured from the static state. A point at
// offset ρ from the CG moves by u_P = u + θ × ρ (small rotations).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <string>

#include "model/vehicle/vehicle_parameters.hpp"

namespace ttdyn::vehicle {

using Vec3 = Eigen::Vector3d;

enum Dof : int { kX = 0, kY = 1, kZ = 2, kRoll = 3, kPitch = 4, kYaw = 5 };
inline constexpr int kDofPerBody = 6;

struct RigidBody {
  std::string name;       // "body", "bogie1", "ws3", ...
  BodyInertia inertia;
  double s_offset = 0.0;  // longitudinal position of the CG ahead of the car centre, m
  double cg_height = 0.0; // above rail top, m: the height over the frame's roll axis (docs/model.md §4)
  bool spins = false;     // wheelset: the pitch DOF is the spin perturbation; attachments (axle
                          // boxes) do not turn with it and suspension moments about the axle
                          // are not transmitted by the bearings
  double mass_of(int dof) const {
    switch (dof) {
      case kRoll: return inertia.Ix;
      case kPitch: return inertia.Iy;
      case kYaw: return inertia.Iz;
      default: return inertia.mass;
    }
  }
};

// Motion of one body in its own track frame at one instant.
struct BodyKinematics {
  Vec3 u = Vec3::Zero(), theta = Vec3::Zero();    // θ without the spin for wheelsets
  Vec3 du = Vec3::Zero(), dtheta = Vec3::Zero();
  // Where the coordinates are measured from in the body's track frame: the CG's nominal height
  // above rail (z = −cg_height) shifted by the body's chord offset (track_frame_pose.hpp), and
  // the offset's time rate (v times its derivative along the line).
  double cg_height = 0.0;
  Vec3 reference = Vec3::Zero(), dreference = Vec3::Zero();
};

// Generalised load on a body about its CG, in its own track frame.
struct BodyLoad {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  void clear() {
    force.setZero();
    moment.setZero();
  }
};

inline Vec3 point_displacement(const BodyKinematics& k, const Vec3& rho) {
  return k.u + k.theta.cross(rho);
}
inline Vec3 point_velocity(const BodyKinematics& k, const Vec3& rho) {
  return k.du + k.dtheta.cross(rho);
}
// Acceleration of a point of a body from the body's accelerations (small rotations; the
// centripetal term ω×(ω×ρ) is second order and dropped).
inline Vec3 point_acceleration(const Vec3& a, const Vec3& alpha, const Vec3& rho) {
  return a + alpha.cross(rho);
}

}  // namespace ttdyn::vehicle
