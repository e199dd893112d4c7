#include "model/system/contact_on_rail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/linearization.hpp"

namespace ttdyn::system {

namespace {

Eigen::Vector3d load_on_rail(const vehicle::RailLoad& L) {
  return Eigen::Vector3d(L.force[1], L.force[2], L.torsion_moment);
}

// The q or q̇ entry i of a rail's motion (0: y, 1: z, 2: roll).
double& entry(kinematics::Motion& r, int i, bool rate) {
  if (rate) return i == 0 ? r.rate.y : i == 1 ? r.rate.z : r.rate.roll;
  return i == 0 ? r.pose.y : i == 1 ? r.pose.z : r.pose.roll;
}

}  // namespace

ContactOnRail linearise_contact_on_rail(ProfileWheelsetContact& contact, double t,
                                        const vehicle::WheelsetMotion& m,
                                        const vehicle::WheelsetRails& rails, int side) {
  vehicle::WheelsetContactForces out;
  ContactOnRail c;
  for (bool rate : {false, true}) {
    const double h = rate ? 1e-6 * std::max(m.speed, 1.0) : 1e-8;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d f[2];
      for (int k = 0; k < 2; ++k) {
        vehicle::WheelsetRails r = rails;
        entry(r[side], i, rate) += k == 0 ? h : -h;
        contact.evaluate(t, m, r, out);
        f[k] = load_on_rail(out.wheel[side].on_rail);
      }
      (rate ? c.damping : c.stiffness).col(i) = -(f[0] - f[1]) / (2.0 * h);
    }
  }
  return c;
}

namespace {

// The smaller of the two one-term limits of one wheel on its own point W (3×3), and its text.
// Lateral: the creep force acts at the rail head, a lever h = C_φy/C_yy above the torsion centre,
// so it drives y + h·φ, whose inverse mass is eᵀ·W·e with e = (1, 0, h); a damper alone is stable
// up to r·Δt = 2/(1+2φ). Vertical: the Hertz spring on the vertical point mass, ω·Δt = 2.
double one_term_limit(const ContactOnRail& c, const Eigen::Matrix3d& W, std::string& text) {
  const integrator::ZhaiParameters zp;
  const double inf = std::numeric_limits<double>::infinity();
  const double cyy = c.damping(0, 0), kzz = c.stiffness(1, 1);
  const double h = cyy > 0.0 ? c.damping(2, 0) / cyy : 0.0;
  const Eigen::Vector3d e(1.0, 0.0, h);
  const double w_head = e.dot(W * e), w_z = W(1, 1);
  const double by_creep = cyy > 0.0 && w_head > 0.0 ? 2.0 / ((1.0 + 2.0 * zp.phi) * cyy * w_head) : inf;
  const double by_hertz = kzz > 0.0 && w_z > 0.0 ? 2.0 / std::sqrt(kzz * w_z) : inf;
  char b[200];
  if (by_creep <= by_hertz)
    std::snprintf(b, sizeof b,
                  "lateral creep damping %.3g N·s/m at the rail head (%.3g m above the torsion "
                  "centre) on a %.3g kg rail-head point",
                  cyy, h, 1.0 / w_head);
  else
    std::snprintf(b, sizeof b, "Hertz stiffness %.3g N/m on a %.3g kg vertical rail point", kzz,
                  1.0 / w_z);
  text = b;
  return std::min(by_creep, by_hertz);
}

}  // namespace

ContactOnRailLimit contact_on_rail_limit(const std::vector<ContactOnRail>& wheels,
                                         const Eigen::MatrixXd& inverse_mass) {
  const Eigen::Index n = static_cast<Eigen::Index>(wheels.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * n, 3 * n), C = K;
  ContactOnRailLimit r;
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    K.block<3, 3>(3 * i, 3 * i) = wheels[i].stiffness;
    C.block<3, 3>(3 * i, 3 * i) = wheels[i].damping;
    std::string text;
    const double l = one_term_limit(wheels[i], inverse_mass.block<3, 3>(3 * i, 3 * i), text);
    if (l < best || r.dominant.empty()) {
      best = l;
      r.dominant = text;
      r.dominant_wheel = static_cast<int>(i);
    }
  }
  // ẍ = −W·K·x − W·C·ẋ, i.e. the linearisation Jx = −W·K, Jv = −W·C of the car's own guard.
  r.model_limit = vehicle::time_step_estimate(-(inverse_mass * K), -(inverse_mass * C)).dt_limit;
  r.dt_limit = kContactGuardMargin * r.model_limit;
  return r;
}

}  // namespace ttdyn::system
