// FlexibleTrack's static equilibrium (docs/model.md §6): preconditioned conjugate gradients on the
// track's own force evaluation, and the block preconditioner it uses. The dynamics are in
// flexible_track.cpp; this file only reads them through generalized_forces().
#include <Eigen/Dense>
#include <stdexcept>

#include "model/track/flexible_track.hpp"

namespace ttdyn::track {

void FlexibleTrack::build_preconditioner() {
  const double d = p_.sleeper.spacing;
  const double rhoA = p_.rail.rho * p_.rail.A, rhoI0 = p_.rail.rho * p_.rail.I_polar;
  const double s = opt_.supported ? 1.0 : 0.0;
  const auto& fp = p_.fastener;
  pre_lat_a_ = lat_.a_all().array() + s * fp.K_lateral / (rhoA * d);
  pre_ver_a_ = ver_.a_all().array() + s * fp.K_vertical / (rhoA * d);
  pre_tor_ = tor_.stiffness_all().array() +
             s * (fp.K_vertical * fp.pad_half_spacing * fp.pad_half_spacing +
                  fp.K_lateral * fp.lateral_lever * fp.lateral_lever) /
                 (rhoI0 * d);
  // One sleeper slot with the rails held fixed: the same for every slot.
  const auto& bp = p_.ballast;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(slot_size_, slot_size_);
  K.topLeftCorner(ns_, ns_) = kb_ss_;
  K.topLeftCorner(ns_, ns_).diagonal() += sm_.stiffness();
  for (int h = 0; h < 2; ++h) {
    K.topLeftCorner(ns_, ns_) += fp.K_vertical * seat_shape_[h] * seat_shape_[h].transpose();
    K.block(0, ns_ + 1 + h, ns_, 1) = -kb_int_[h];
    K.block(ns_ + 1 + h, 0, 1, ns_) = -kb_int_[h].transpose();
    K(ns_ + 1 + h, ns_ + 1 + h) = bp.K_sleeper + bp.K_subgrade + 3.0 * k_shear_;
  }
  K(ns_ + 1, ns_ + 2) = K(ns_ + 2, ns_ + 1) = -k_shear_;
  K(ns_, ns_) = 2.0 * fp.K_lateral + p_.sleeper.K_lateral_ballast;
  slot_inverse_ = K.inverse();
}

void FlexibleTrack::apply_stiffness(double t, const Vec& p, Vec& out) {
  // K·p = −(internal forces at velocity 0, speed 0, no loads).
  generalized_forces(t, p, Vec::Zero(p.size()), 0.0, false, out);
  out = -out;
}

void FlexibleTrack::apply_preconditioner(const Vec& r, Vec& z) const {
  for (Rail rl : {Rail::left, Rail::right}) {
    auto solve2 = [&](Eigen::Index iq, Eigen::Index iw, const TimoshenkoModalFamily& fam,
                      const Vec& aa, int m) {
      for (int k = 0; k < m; ++k) {
        const double a = aa[k], b = fam.b_all()[k], c = fam.c_all()[k];
        const double det = a * b - c * c;
        const double rq = r[iq + k], rw = r[iw + k];
        z[iq + k] = (b * rq + c * rw) / det;
        z[iw + k] = (c * rq + a * rw) / det;
      }
    };
    solve2(lateral_q(rl), lateral_w(rl), lat_, pre_lat_a_, my_);
    solve2(vertical_q(rl), vertical_w(rl), ver_, pre_ver_a_, mz_);
    for (int k = 0; k < mt_; ++k) z[torsion_q(rl) + k] = r[torsion_q(rl) + k] / pre_tor_[k];
  }
  if (opt_.supported) {
    for (int s = 0; s < n_; ++s)
      z.segment(slot_base(s), slot_size_).noalias() = slot_inverse_ * r.segment(slot_base(s), slot_size_);
  } else {
    z.segment(sleeper_base_, dofs_ - sleeper_base_).setZero();
  }
}

StaticSolveReport FlexibleTrack::static_equilibrium(double t, VecRef x) {
  // Preconditioned conjugate gradients on K·x = F: K is symmetric positive definite in these
  // coordinates (forces derive from a potential; hinged rail ends and the subgrade fix it), and
  // each product costs one O(N log N) force evaluation, so no dense matrix is formed.
  const Eigen::Index n = dofs_;
  Vec F(n), r(n), z(n), p(n), Ap(n), xs = Vec::Zero(n);
  generalized_forces(t, Vec::Zero(n), Vec::Zero(n), 0.0, true, F);
  if (!opt_.supported) F.segment(sleeper_base_, n - sleeper_base_).setZero();
  const double fnorm = F.norm();
  StaticSolveReport rep;
  if (fnorm == 0.0) {
    x.setZero();
    return rep;
  }
  r = F;
  apply_preconditioner(r, z);
  p = z;
  double rz = r.dot(z);
  const int max_iter = 20000;
  for (int it = 1; it <= max_iter; ++it) {
    apply_stiffness(t, p, Ap);
    const double alpha = rz / p.dot(Ap);
    xs += alpha * p;
    r -= alpha * Ap;
    rep.iterations = it;
    rep.relative_residual = r.norm() / fnorm;
    if (rep.relative_residual < 1e-12) break;
    apply_preconditioner(r, z);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  if (rep.relative_residual >= 1e-9)
    throw std::runtime_error("track static equilibrium: conjugate gradients did not converge");
  x = xs;
  return rep;
}

}  // namespace ttdyn::track
