// Klingel's kinematic oscillation (docs/model.md §10.7): a free wheelset with conical wheels (conicity λ)
// on rigid track, released with a lateral offset at low speed, oscillates along the track with
// wavelength 2π·sqrt(r0·b0/λ) (issue 4: within 3 %). The wheelset carries its axle load through the
// linearised conical contact and has the gyroscopic terms of the car's wheelsets.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/linear_conical_contact.hpp"
#include "model/vehicle/rigid_body.hpp"
#include "reference/analytic/klingel_wavelength.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

// One wheelset without suspension: Newton–Euler in the track frame with the gyroscopic terms of
// the spin ω_y = −v/r0 + β̇ (as in Car), the contact force, gravity and the axle load 2·P0 − M·g
// applied at the CG (the share of the car it would carry).
struct FreeWheelset {
  LinearConicalContact& contact;
  BodyInertia I;
  double speed, r0, axle_load, g = 9.81;
  WheelsetContactForces out;
  void accelerations(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                     Eigen::VectorXd& a) {
    WheelsetMotion m;
    m.s = speed * t;
    m.speed = speed;
    m.pose = {x[kX], x[kY], x[kZ], x[kRoll], x[kYaw]};
    m.rate = {v[kX], v[kY], v[kZ], v[kRoll], v[kYaw]};
    m.spin_rate_perturbation = v[kPitch];
    contact.evaluate(t, m, WheelsetRails{}, out);
    const double wy = -speed / r0 + v[kPitch];
    a[kX] = out.force[0] / I.mass;
    a[kY] = out.force[1] / I.mass;
    a[kZ] = (out.force[2] + I.mass * g + axle_load) / I.mass;
    a[kRoll] = (out.moment[0] + I.Iy * wy * v[kYaw]) / I.Ix;
    a[kPitch] = out.moment[1] / I.Iy;
    a[kYaw] = (out.moment[2] - I.Iy * wy * v[kRoll]) / I.Iz;
  }
};

double measured_wavelength(double conicity) {
  const auto p = vtest::crh380a();
  auto cp = vtest::conical_contact(p, conicity);
  LinearConicalContact contact(cp);
  const double v = 10.0;  // low speed: creep forces dominate inertia (kinematic regime)
  FreeWheelset ws{contact, p.wheelset, v, p.wheel_radius,
                  2.0 * cp.static_load - p.wheelset.mass * 9.81, 9.81, {}};
  const double L = reference::klingel_wavelength(p.wheel_radius, p.contact_half_distance(), conicity);
  // Creep damping of the spin (2·f11·r0²/(v·I_y) ≈ 3e3 1/s) and the Hertz contact (≈ 1.1e3
  // rad/s) bound the step: 5e-5 s keeps both far inside the Zhai limit.
  const double dt = 5e-5;
  integrator::ZhaiExplicit z(6, dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), v0 = x;
  const double y0 = 3e-3;
  x[kY] = y0;
  x[kRoll] = -conicity * y0 / cp.half_distance;  // the roll that keeps both wheels on the rails
  z.initialize(ws, 0.0, x, v0);
  std::vector<double> crossings;
  double prev = x[kY];
  const long n = std::lround(5.5 * L / v / dt);
  for (long i = 0; i < n; ++i) {
    z.step(ws);
    const double y = z.x()[kY];
    if ((prev < 0) != (y < 0)) {
      const double frac = prev / (prev - y);
      crossings.push_back(v * (z.time() - dt + frac * dt));
    }
    prev = y;
  }
  if (crossings.size() < 5) return NAN;
  // Mean over the available full wavelengths (crossing k to k+2).
  const std::size_t m = (crossings.size() - 1) / 2 * 2;
  return (crossings[m] - crossings[0]) / (m / 2.0);
}

TEST(Klingel, WavelengthOfAFreeConicalWheelset) {
  const auto p = vtest::crh380a();
  for (double lambda : {0.05, 0.15}) {
    const double L = reference::klingel_wavelength(p.wheel_radius, p.contact_half_distance(), lambda);
    const double Lr =
        reference::klingel_wavelength_with_roll(p.wheel_radius, p.contact_half_distance(), lambda);
    const double Lm = measured_wavelength(lambda);
    std::printf("conicity %.2f: wavelength %.3f m, Klingel %.3f m (%+.2f %%), with roll %.3f m "
                "(%+.2f %%)\n", lambda, Lm, L, 100.0 * (Lm / L - 1.0), Lr, 100.0 * (Lm / Lr - 1.0));
    // The kinematics with the roll term kept: inertia, finite creep coefficients, spin creep and
    // the gravitational stiffness shift the wavelength by < 0.5 % at 10 m/s (they mostly add
    // damping or growth, not frequency). Seen: 0.00 % and 0.01 %.
    EXPECT_NEAR(Lm, Lr, 0.005 * Lr) << "conicity " << lambda;
    // The classical formula (issue 4: within 3 %) holds at the vehicle-like conicity 0.05; at
    // 0.15 the roll term alone is +4 %.
    if (lambda <= 0.05) {
      EXPECT_NEAR(Lm, L, 0.03 * L) << "conicity " << lambda;
    }
  }
  EXPECT_NEAR(reference::rolling_radius_difference(0.05, 0.004), 4e-4, 1e-18);
}

}  // namespace
