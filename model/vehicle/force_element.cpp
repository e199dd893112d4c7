#include "model/vehicle/force_element.hpp"

namespace ttdyn::vehicle {

namespace {

// Motion of a body point from where it sits in the nominal straight-track state, in its own
// frame: chord reference + u + θ × ρ, and its rate.
Vec3 point_motion(const BodyKinematics& k, const Vec3& rho) {
  return k.reference + point_displacement(k, rho);
}
Vec3 point_motion_rate(const BodyKinematics& k, const Vec3& rho) {
  return k.dreference + point_velocity(k, rho);
}
Vec3 nominal_point(const BodyKinematics& k, const Vec3& rho) {
  return Vec3(0.0, 0.0, -k.cg_height) + rho;
}

}  // namespace

Deflection deflection(const Attachment& at, const FramePair& fp, const BodyKinematics& a,
                      const BodyKinematics& b) {
  const TrackFramePose& p = fp.pose;
  Deflection d;
  d.R = p.R;
  const Vec3 wa = point_motion(a, at.rho_a), wb = point_motion(b, at.rho_b);
  // O_AB + R·(n_B + ρ_B + w_B) − (n_A + ρ_A + w_A) minus the straight-track separation; written
  // as (frame offset of B's nominal point) + R·w_B − w_A so that a tangent gives 0 + w_B − w_A.
  const Vec3 nb = nominal_point(b, at.rho_b);
  const Vec3 d0 = p.offset + (p.R - Eigen::Matrix3d::Identity()) * nb;
  d.delta = d0 + p.R * wb - wa;
  const Vec3 frame_rate = fp.speed * (p.doffset_ds + p.dR_ds * (nb + wb));
  d.rate = frame_rate + p.R * point_motion_rate(b, at.rho_b) - point_motion_rate(a, at.rho_a);
  // Relative rotation (small): the frames' rotation plus B's own turned into A's axes minus A's.
  d.rotation = p.rotation() + p.R * b.theta - a.theta;
  d.rotation_rate = fp.speed * p.drotation_ds() + p.R * b.dtheta - a.dtheta;
  return d;
}

Deflection deflection(const Attachment& at, const BodyKinematics& a, const BodyKinematics& b) {
  return deflection(at, FramePair{}, a, b);
}

void apply_force(const Attachment& at, const Deflection& d, const Vec3& f_a,
                 const BodyKinematics& a, const BodyKinematics& b, BodyLoad& load_a,
                 BodyLoad& load_b, bool a_spins, bool b_spins) {
  const Vec3 arm_a = at.rho_a + a.theta.cross(at.rho_a);
  load_a.force += f_a;
  Vec3 ma = arm_a.cross(f_a);
  if (a_spins) ma[1] = 0.0;
  load_a.moment += ma;
  // −f_A expressed in B's frame.
  const Vec3 f_b = -(d.R.transpose() * f_a);
  const Vec3 arm_b = at.rho_b + b.theta.cross(at.rho_b);
  load_b.force += f_b;
  Vec3 mb = arm_b.cross(f_b);
  if (b_spins) mb[1] = 0.0;
  load_b.moment += mb;
}

double BilinearDamper::force(const Deflection& d, double e, double de, double* dde) const {
  if (!maxwell()) {
    if (dde) *dde = 0.0;
    return bilinear_damper_force(law, d.rate[axis]);
  }
  const double ks = law.series_stiffness;
  const double f = ks * (d.delta[axis] - e);
  const double target = bilinear_damper_velocity(law, f);  // ė from the damper law
  const double ct = bilinear_damper_slope(law, target);
  if (dde) *dde = (ks / ct) * ((d.rate[axis] - de) + (target - de));
  return f;
}

}  // namespace ttdyn::vehicle
