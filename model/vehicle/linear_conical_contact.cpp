#include "model/vehicle/linear_conical_contact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ttdyn::vehicle {

void LinearConicalContactParameters::validate() const {
  auto pos = [](double v, const char* n) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("linear conical contact: ") + n + " must be > 0");
  };
  auto nonneg = [](double v, const char* n) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("linear conical contact: ") + n + " must be >= 0");
  };
  nonneg(conicity, "conicity");
  pos(wheel_radius, "wheel_radius");
  pos(half_distance, "half_distance");
  pos(static_load, "static_load");
  pos(hertz_G, "hertz_G");
  nonneg(f11, "f11");
  nonneg(f22, "f22");
  nonneg(f33, "f33");
  if (!std::isfinite(f23)) throw std::invalid_argument("linear conical contact: f23 not finite");
}

double LinearConicalContactParameters::hertz_stiffness() const {
  return 1.5 * std::cbrt(static_load) / hertz_G;
}

LinearConicalContact::LinearConicalContact(const LinearConicalContactParameters& p,
                                           const RailIrregularity* rails)
    : p_(p), rails_(rails) {
  p_.validate();
  k_h_ = p_.hertz_stiffness();
}

void LinearConicalContact::evaluate(double, const WheelsetMotion& m, const WheelsetRails&,
                                    WheelsetContactForces& out) {
  if (!(m.speed > 0.0))
    throw std::invalid_argument("linear conical contact: speed must be > 0 (creepages are /v)");
  RailIrregularity::Rails rails;
  if (rails_ != nullptr) rails_->at(m.s, rails);
  const double v = m.speed, r0 = p_.wheel_radius, b0 = p_.half_distance, lam = p_.conicity;
  out.force = {0.0, 0.0, 0.0};
  out.moment = {0.0, 0.0, 0.0};
  for (int j = 0; j < 2; ++j) {
    const double side = j == kRight ? 1.0 : -1.0;  // lateral position sign of the wheel
    const double y_rel = m.pose.y - rails.y[j];
    const double dy_rel = m.rate.y - v * rails.dy_ds[j];
    // Radius change: the cone is larger toward the flange (inside), so a shift toward this
    // wheel's side (side·y_rel > 0) increases its radius.
    const double dr = lam * side * y_rel;
    const double compression = m.pose.z + side * b0 * m.pose.roll + dr - rails.z[j];
    const double n_lin = p_.static_load + k_h_ * compression;
    const double N = n_lin > 0.0 ? n_lin : 0.0;
    // Up-pointing surface normal: lateral component = surface slope dz/dy (z down) of the cone
    // (−λ right, +λ left: the normal pushes toward the track centre) plus the wheelset roll.
    const double slope = -side * lam + m.pose.roll;
    // Creepages.
    const double yaw_rate = m.rate.yaw / v + m.curvature;
    const double xi_x =
        m.rate.x / v - dr / r0 + r0 * m.spin_rate_perturbation / v - side * b0 * yaw_rate;
    const double xi_y = (dy_rel - r0 * m.rate.roll) / v - m.pose.yaw;
    const double xi_sp = yaw_rate - side * lam / r0;
    const double scale = N > 0.0 ? std::pow(N / p_.static_load, 2.0 / 3.0) : 0.0;
    const double fx = -scale * p_.f11 * xi_x;
    const double fy = -scale * (p_.f22 * xi_y + p_.f23 * xi_sp);
    const double mz = scale * (p_.f23 * xi_y - p_.f33 * xi_sp);
    // Wheel frame (yawed by ψ) to track frame.
    const double fx_t = fx - m.pose.yaw * fy;
    const double fy_t = fy + m.pose.yaw * fx;
    const double Fx = fx_t, Fy = N * slope + fy_t, Fz = -N;
    // Contact point relative to the CG: on the knife-edge rail, below the axle by r.
    const double rho_y = side * b0 - y_rel, rho_z = r0 + dr;
    out.force[0] += Fx;
    out.force[1] += Fy;
    out.force[2] += Fz;
    out.moment[0] += rho_y * Fz - rho_z * Fy;
    out.moment[1] += rho_z * Fx;
    out.moment[2] += -rho_y * Fx + mz;
    WheelContact& w = out.wheel[j];
    w.P = N;
    w.Q = -side * Fy;  // force on the rail is −F; positive toward the field side (side·y)
    w.creep_x = fx_t;
    w.creep_y = fy_t;
    w.spin_moment = mz;
    w.contact_y = -y_rel;  // the contact moves across the tread opposite to the wheelset shift
    // Gap of the linear spring: the force vanishes at compression −P0/k_H (negative while the
    // wheel is pressed on, positive once it has lifted).
    w.separation = -(p_.static_load / k_h_ + compression);
  }
}

}  // namespace ttdyn::vehicle
