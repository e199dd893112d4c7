// Longitudinal creep of a rolling wheelset (issue 15 item 3): the creepage includes the wheelset's
// own longitudinal velocity ẋ, so creep resists x and the spin adds I_y/r² to the longitudinal
// mass. Checked on the profile contact (S1002/UIC60, vehicle mounting) and on the linearised
// conical contact against the closed form of reference/analytic/creep_longitudinal_wheelset.hpp:
// a wheelset on its primary longitudinal stiffness (bogie held) released with an offset on rigid
// tangent track oscillates at the roots of m·J·s³ + c(m+J)s² + kJ·s + kc = 0, J = I_y/r²,
// c = Σf11/v. Plus: both contact models give the same longitudinal creep force for the same ẋ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "model/contact/creep.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/system/profile_wheelset_contact.hpp"
#include "model/line/alignment.hpp"
#include "model/vehicle/linear_conical_contact.hpp"
#include "model/vehicle/rigid_body.hpp"
#include "reference/analytic/creep_longitudinal_wheelset.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

// The vehicle case's parameter sets and contact pair (S1002/UIC60 mounted at 1353 mm).
std::unique_ptr<harness::VehicleSetup> vehicle_setup() {
  const auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) +
                                    "/suites/cases/VTM-rigid-tangent-quick.toml");
  return harness::build_vehicle_model(c);
}

// One wheelset on its two axle boxes' longitudinal springs (2·k_x to a fixed bogie), carrying
// its axle load (2·P0 − m·g at the CG): Newton–Euler in the track frame, spin ω_y = −v/r + β̇.
struct HeldWheelset {
  WheelsetContact& contact;
  BodyInertia I;
  double speed, k_long, axle_load, g = 9.81;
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
    a[kX] = (out.force[0] - k_long * x[kX]) / I.mass;
    a[kY] = out.force[1] / I.mass;
    a[kZ] = (out.force[2] + I.mass * g + axle_load) / I.mass;
    a[kRoll] = out.moment[0] / I.Ix;
    a[kPitch] = out.moment[1] / I.Iy;
    a[kYaw] = out.moment[2] / I.Iz;
  }
};

struct Measured {
  double decay_rate = NAN, damped_omega = NAN;
};

// Releases the wheelset from x0 (spin at free rolling, so no initial slip) and fits the peaks of
// x(t): log-amplitude slope (decay) and mean peak spacing (damped period). The fast slip pole
// (≈ −c(m+J)/(mJ), a few thousand 1/s) has died out after `skip` s.
Measured free_oscillation(HeldWheelset& ws, double dt, double duration, double skip) {
  integrator::ZhaiExplicit z(6, dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), v0 = x;
  x[kX] = 1e-4;  // m: linear range (slip creepage ~1e-7)
  z.initialize(ws, 0.0, x, v0);
  std::vector<double> tp, ap;
  double x2 = NAN, x1 = NAN;
  const long n = std::lround(duration / dt);
  for (long i = 0; i < n; ++i) {
    z.step(ws);
    const double x0 = z.x()[kX];
    if (z.time() > skip && x1 > x2 && x1 >= x0 && x1 > 0.0) {
      // Parabola through the three samples around the maximum.
      const double d = x2 - 2.0 * x1 + x0, off = 0.5 * (x2 - x0) / d;
      tp.push_back(z.time() - dt + off * dt);
      ap.push_back(x1 - 0.25 * (x2 - x0) * off);
    }
    x2 = x1;
    x1 = x0;
  }
  Measured m;
  if (tp.size() < 4) return m;
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double N = static_cast<double>(tp.size());
  for (std::size_t i = 0; i < tp.size(); ++i) {
    const double l = std::log(ap[i]);
    st += tp[i], sl += l, stt += tp[i] * tp[i], stl += tp[i] * l;
  }
  m.decay_rate = -(N * stl - st * sl) / (N * stt - st * st);
  m.damped_omega = 2.0 * M_PI * (N - 1.0) / (tp.back() - tp.front());
  return m;
}

// The profile contact's Σf11 at the static state: Kalker's f11 of each wheel's Hertz ellipse.
double profile_f11_sum(system::ProfileWheelsetContact& pc, double speed,
                       const contact::ContactMaterial& mat) {
  WheelsetMotion m;
  m.speed = speed;
  WheelsetContactForces out;
  pc.evaluate(0.0, m, WheelsetRails{}, out);
  double f = 0.0;
  for (int side = 0; side < 2; ++side) {
    const auto& r = pc.result(0, side);
    // Every loaded patch of the wheel contributes its own ellipse's f11 (multi-point contact).
    for (std::size_t k = 0; k < r.patch_count; ++k)
      f += contact::kalker_linear(r.patches[k].hertz.a, r.patches[k].hertz.b, mat.shear_modulus,
                                  mat.poisson_ratio).f11;
    EXPECT_TRUE(r.in_contact);
  }
  return f;
}

// The f11-weighted mean of the patches' Shen–Hedrick–Elkins factors: the factor by which the
// saturated longitudinal creep force of the wheelset falls short of the linear one.
double mean_saturation(system::ProfileWheelsetContact& pc, const contact::ContactMaterial& mat) {
  double weighted = 0.0, total = 0.0;
  for (int side = 0; side < 2; ++side) {
    const auto& r = pc.result(0, side);
    for (std::size_t k = 0; k < r.patch_count; ++k) {
      const auto& h = r.patches[k].hertz;
      const double f11 =
          contact::kalker_linear(h.a, h.b, mat.shear_modulus, mat.poisson_ratio).f11;
      weighted += f11 * r.patches[k].creep.saturation;
      total += f11;
    }
  }
  return weighted / total;
}

// Tolerance of the issue (2 %) on the decay rate; the damped frequency is resolved far better
// (peak times over ~40 periods), 0.2 % covers Zhai's period error (ω·Δt)²/12 ≈ 1e−5 and the fit.
constexpr double kDecayTolerance = 0.02;
constexpr double kOmegaTolerance = 0.002;

TEST(LongitudinalCreep, ProfileContactWheelsetDecaysAsTheClosedForm) {
  auto s = vehicle_setup();
  const auto& p = s->config.vehicle;
  const line::Alignment straight;
  const excitation::NoIrregularity none;
  system::ProfileWheelsetContact pc(*s->left, *s->right, straight, none, 1, p.static_wheel_load());
  const double v = 30.0;  // m/s
  const double k = 2.0 * p.primary_kx;
  const double r = pc.static_rolling_radius();
  const double c = profile_f11_sum(pc, v, s->config.contact.material) / v;
  HeldWheelset ws{pc, p.wheelset, v, k, 2.0 * p.static_wheel_load() - p.wheelset.mass * 9.81,
                  9.81, {}};
  // Δt: the slip pole c(m+J)/(mJ) ≈ 1.5e3 1/s and the Hertz mode ≈ 1.1e3 rad/s, ×5e−5 s ≪ 2.
  const Measured meas = free_oscillation(ws, 5e-5, 3.0, 0.05);
  const auto ref = reference::creep_longitudinal_roots(p.wheelset.mass, p.wheelset.Iy, r, k, c);
  const double w_alone = std::sqrt(k / p.wheelset.mass);
  std::printf("profile contact, v = %.0f m/s, c = Σf11/v = %.4g N·s/m: decay %.4f 1/s (closed "
              "form %.4f, %+.2f %%; rolling limit %.4f), omega %.3f rad/s (closed form %.3f, "
              "%+.3f %%; wheelset alone sqrt(k/m) = %.3f)\n",
              v, c, meas.decay_rate, ref.decay_rate, 100.0 * (meas.decay_rate / ref.decay_rate - 1),
              reference::rolling_longitudinal_decay(p.wheelset.mass, p.wheelset.Iy, r, k, c),
              meas.damped_omega, ref.damped_omega,
              100.0 * (meas.damped_omega / ref.damped_omega - 1), w_alone);
  EXPECT_NEAR(meas.decay_rate, ref.decay_rate, kDecayTolerance * ref.decay_rate);
  EXPECT_NEAR(meas.damped_omega, ref.damped_omega, kOmegaTolerance * ref.damped_omega);
}

TEST(LongitudinalCreep, ConicalContactWheelsetDecaysAsTheClosedForm) {
  auto s = vehicle_setup();
  const auto& p = s->config.vehicle;
  LinearConicalContactParameters cp;
  cp.conicity = 0.05;
  cp.wheel_radius = p.wheel_radius;
  cp.half_distance = p.contact_half_distance();
  cp.static_load = p.static_wheel_load();
  cp.f11 = 1.08e7;  // N: G·ab·C11 for a 6.0 × 4.8 mm ellipse (suites/unit/vehicle fixture)
  LinearConicalContact lc(cp);
  const double v = 30.0, k = 2.0 * p.primary_kx, c = 2.0 * cp.f11 / v;
  HeldWheelset ws{lc, p.wheelset, v, k, 2.0 * p.static_wheel_load() - p.wheelset.mass * 9.81,
                  9.81, {}};
  const Measured meas = free_oscillation(ws, 5e-5, 3.0, 0.05);
  const auto ref =
      reference::creep_longitudinal_roots(p.wheelset.mass, p.wheelset.Iy, p.wheel_radius, k, c);
  std::printf("conical contact: decay %.4f 1/s (closed form %.4f, %+.2f %%), omega %.3f rad/s "
              "(closed form %.3f)\n", meas.decay_rate, ref.decay_rate,
              100.0 * (meas.decay_rate / ref.decay_rate - 1), meas.damped_omega, ref.damped_omega);
  EXPECT_NEAR(meas.decay_rate, ref.decay_rate, kDecayTolerance * ref.decay_rate);
  EXPECT_NEAR(meas.damped_omega, ref.damped_omega, kOmegaTolerance * ref.damped_omega);
}

TEST(LongitudinalCreep, ProfileAndConicalContactsAgreeOnTheCreepForceOfXdot) {
  auto s = vehicle_setup();
  const auto& p = s->config.vehicle;
  const line::Alignment straight;
  const excitation::NoIrregularity none;
  system::ProfileWheelsetContact pc(*s->left, *s->right, straight, none, 1, p.static_wheel_load());
  const double v = 30.0;
  // The conical contact with the profile contact's own static f11 (each wheel at P0) and rolling
  // radius: the two then differ only in how they form the creepage.
  LinearConicalContactParameters cp;
  cp.wheel_radius = pc.static_rolling_radius();
  cp.half_distance = p.contact_half_distance();
  cp.static_load = p.static_wheel_load();
  cp.f11 = 0.5 * profile_f11_sum(pc, v, s->config.contact.material);
  LinearConicalContact lc(cp);
  // ẋ = 1 mm/s: ξx = 3.3e−5, Fx ≈ 370 N per wheel. The profile contact saturates its creep forces
  // by Shen–Hedrick–Elkins, F'/F = 1 − u/3 + u²/27 with u = |F|/(μN), and on the tread each wheel
  // already carries the lateral creep force of its spin (contact angle 0.024 rad: spin creepage
  // sin δ/r ≈ 0.056 1/m, f23·φ ≈ 1.3 kN), so F'/F ≈ 0.99 (seen 0.9889); the conical one is linear.
  // Tolerance 3 %: that saturation (the profile's own factor is printed and checked below) plus
  // the 3e−5 of the profile contact dividing by v + ẋ.
  constexpr double kAgreement = 0.03;
  for (double xdot : {1e-3, -1e-3}) {
    WheelsetMotion m;
    m.speed = v;
    m.rate.x = xdot;
    WheelsetContactForces fp, fl;
    pc.evaluate(0.0, m, WheelsetRails{}, fp);
    lc.evaluate(0.0, m, WheelsetRails{}, fl);
    const double ref = -2.0 * cp.f11 * xdot / v;  // Kalker: Fx = −f11·ξx per wheel
    std::printf("xdot %+.0e m/s: Fx profile %.2f N, conical %.2f N, −Σf11·ẋ/v %.2f N\n", xdot,
                fp.force[0], fl.force[0], ref);
    EXPECT_NEAR(fl.force[0], ref, 1e-9 * std::abs(ref));
    EXPECT_NEAR(fp.force[0], fl.force[0], kAgreement * std::abs(fl.force[0]));
    // The difference is the saturation: with each wheel's SHE factor the two agree to 0.1 %.
    const double eps = mean_saturation(pc, s->config.contact.material);
    std::printf("  SHE factor of the profile contact %.5f, Fx profile / (factor·conical) − 1 = %.2e\n",
                eps, fp.force[0] / (eps * fl.force[0]) - 1.0);
    EXPECT_LT(eps, 1.0);
    EXPECT_NEAR(fp.force[0], eps * fl.force[0], 1e-3 * std::abs(fl.force[0]));
    // Its pitch moment is the spin's share r·Fx (contact below the axle).
    EXPECT_NEAR(fp.moment[1], cp.wheel_radius * fp.force[0], 0.01 * std::abs(fp.moment[1]));
  }
}

}  // namespace
