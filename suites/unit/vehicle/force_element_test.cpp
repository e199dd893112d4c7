// Force elements between two free bodies (docs/model.md §4): equal and opposite forces, moments ρ′ × f at
// the rotated attachment points, conservation of momentum, geometric stiffness of a preload, and
// the frame rotation between bodies at different track positions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/vehicle/force_element.hpp"

namespace {

using namespace ttdyn::vehicle;

BodyKinematics random_motion(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BodyKinematics k;
  k.u = Vec3(u(g), u(g), u(g)) * 0.01;
  k.theta = Vec3(u(g), u(g), u(g)) * 0.005;
  k.du = Vec3(u(g), u(g), u(g)) * 0.1;
  k.dtheta = Vec3(u(g), u(g), u(g)) * 0.05;
  return k;
}

// Body A's CG at the origin, B's CG at c_b; both attachment points at the same spatial point.
struct TwoBodies {
  Vec3 c_b = Vec3(2.0, 0.3, -0.4);
  Vec3 point = Vec3(1.1, -0.2, 0.5);
  Attachment at{0, 1, point, point - c_b};
};

TEST(ForceElement, EqualAndOppositeForcesWithMomentsAtTheRotatedPoints) {
  std::mt19937_64 g(7);
  TwoBodies tb;
  SpringDamper s;
  s.at = tb.at;
  s.k = Vec3(1e6, 2e5, 3e6);  // anisotropic
  s.c = Vec3(1e3, 5e3, 2e4);
  s.preload = Vec3(0.0, 0.0, -5e4);
  for (int trial = 0; trial < 20; ++trial) {
    const BodyKinematics a = random_motion(g), b = random_motion(g);
    const Deflection d = deflection(s.at, a, b);
    const Vec3 f = s.force(d);
    BodyLoad la, lb;
    apply_force(s.at, d, f, a, b, la, lb, false, false);
    // Same frame: reactions are exactly opposite.
    EXPECT_LT((la.force + lb.force).norm(), 1e-9 * f.norm());
    const Vec3 arm_a = tb.at.rho_a + a.theta.cross(tb.at.rho_a);
    const Vec3 arm_b = tb.at.rho_b + b.theta.cross(tb.at.rho_b);
    EXPECT_LT((la.moment - arm_a.cross(f)).norm(), 1e-9 * f.norm());
    EXPECT_LT((lb.moment + arm_b.cross(f)).norm(), 1e-9 * f.norm());
    // Deflection is the relative motion of the two points.
    const Vec3 expected = (b.u + b.theta.cross(tb.at.rho_b)) - (a.u + a.theta.cross(tb.at.rho_a));
    EXPECT_LT((d.delta - expected).norm(), 1e-15);
  }
}

TEST(ForceElement, IsotropicElementConservesAngularMomentumExactly) {
  // With K = k·I the force is along the line between the two (displaced) points, so the net
  // moment about any fixed point vanishes; checked about the origin with the displaced CGs.
  std::mt19937_64 g(11);
  TwoBodies tb;
  SpringDamper s;
  s.at = tb.at;
  s.k = Vec3::Constant(2e6);
  for (int trial = 0; trial < 20; ++trial) {
    BodyKinematics a = random_motion(g), b = random_motion(g);
    const Deflection d = deflection(s.at, a, b);
    const Vec3 f = s.force(d);
    BodyLoad la, lb;
    apply_force(s.at, d, f, a, b, la, lb, false, false);
    const Vec3 ra = a.u, rb = tb.c_b + b.u;  // displaced CGs in the common frame
    const Vec3 net = la.moment + lb.moment + ra.cross(la.force) + rb.cross(lb.force);
    // Scale: |f|·(lever ~ 2 m); round-off only.
    EXPECT_LT(net.norm(), 1e-12 * f.norm() * 2.0);
  }
}

TEST(ForceElement, FreeBodiesKeepTheirLinearMomentum) {
  // Two free bodies joined by a spring–damper, integrated with symplectic Euler for 2000 steps:
  // the sum of the momenta stays at its initial value to round-off (the internal forces cancel).
  std::mt19937_64 g(3);
  TwoBodies tb;
  SpringDamper s;
  s.at = tb.at;
  s.k = Vec3(1e6, 2e5, 3e6);
  s.c = Vec3(1e3, 5e3, 2e4);
  const double ma = 100.0, mb = 250.0;
  const Vec3 Ia(20.0, 30.0, 40.0), Ib(50.0, 35.0, 45.0);
  BodyKinematics a = random_motion(g), b = random_motion(g);
  const Vec3 p0 = ma * a.du + mb * b.du;
  const double dt = 1e-4;
  for (int i = 0; i < 2000; ++i) {
    const Deflection d = deflection(s.at, a, b);
    BodyLoad la, lb;
    apply_force(s.at, d, s.force(d), a, b, la, lb, false, false);
    a.du += dt * la.force / ma;
    b.du += dt * lb.force / mb;
    a.dtheta += dt * la.moment.cwiseQuotient(Ia);
    b.dtheta += dt * lb.moment.cwiseQuotient(Ib);
    a.u += dt * a.du;
    b.u += dt * b.du;
    a.theta += dt * a.dtheta;
    b.theta += dt * b.dtheta;
  }
  const Vec3 p1 = ma * a.du + mb * b.du;
  EXPECT_LT((p1 - p0).norm(), 1e-10 * (p0.norm() + 1.0));
}

TEST(ForceElement, PreloadAtTheRotatedPointGivesTheGeometricStiffness) {
  // A body carried by a spring whose top is h below its CG (z down: ρ_z = +h) with preload W:
  // rolling by φ moves the point laterally by −h·φ, so the preload's moment is +W·h·φ
  // (destabilising, the inverted-pendulum term M·g·h of docs/model.md §4, ≈ 0.2 MN·m/rad for the car
  // body on its air springs).
  const double W = 1e5, h = 0.52, phi = 1e-3;
  SpringDamper s;
  s.at = {0, 1, Vec3(0.0, 0.0, h), Vec3(0.0, 0.0, -0.3)};
  s.preload = Vec3(0.0, 0.0, -W);
  BodyKinematics a, b;
  a.theta = Vec3(phi, 0.0, 0.0);
  // Move the point with the body so that the spring itself is undeflected: only the preload acts.
  b.u = a.theta.cross(s.at.rho_a);
  const Deflection d = deflection(s.at, a, b);
  EXPECT_LT(d.delta.norm(), 1e-15);
  BodyLoad la, lb;
  apply_force(s.at, d, s.force(d), a, b, la, lb, false, false);
  EXPECT_NEAR(la.moment[0], W * h * phi, 1e-9 * W * h * phi);
}

TEST(ForceElement, BodiesInRotatedFramesSeeTheRelativeFrameRotation) {
  // B's frame yawed by r relative to A's (a bogie 8.75 m ahead on R = 600 m: r = 14.6 mrad),
  // origins coinciding. A displacement of B along its own x appears in A's frame turned by r.
  const double r = 8.75 / 600.0;
  FramePair fp;
  fp.pose.R << std::cos(r), -std::sin(r), 0.0, std::sin(r), std::cos(r), 0.0, 0.0, 0.0, 1.0;
  Attachment at{0, 1, Vec3(0.0, 1.35, 0.0), Vec3(0.0, 1.35, 0.0)};
  BodyKinematics a, b;
  b.u = Vec3(0.01, 0.0, 0.0);
  const Deflection d = deflection(at, fp, a, b);
  // The frame yaw alone moves B's point at lateral arm 1.35 m by (−1.35·sin r, 1.35·(cos r − 1))
  // (zero deflection is the straight-track geometry, so the yaw is a real deflection).
  EXPECT_NEAR(d.delta[0], 0.01 * std::cos(r) - 1.35 * std::sin(r), 1e-15);
  EXPECT_NEAR(d.delta[1], 0.01 * std::sin(r) + 1.35 * (std::cos(r) - 1.0), 1e-15);
  EXPECT_NEAR(d.rotation[2], std::sin(r), 1e-15);
  // The reaction on B is −f turned into B's frame: −Rᵀ·f.
  SpringDamper s;
  s.at = at;
  s.k = Vec3(1e6, 1e6, 1e6);
  BodyLoad la, lb;
  apply_force(at, d, s.force(d), a, b, la, lb, false, false);
  EXPECT_NEAR(lb.force[0], -(std::cos(r) * la.force[0] + std::sin(r) * la.force[1]), 1e-9);
  EXPECT_NEAR(lb.force[1], -(-std::sin(r) * la.force[0] + std::cos(r) * la.force[1]), 1e-9);
}

TEST(BilinearDamperElement, MaxwellStateFollowsTheFirstOrderLaw) {
  // A Maxwell element with a linear damper law (C1 = C2) driven at constant Δ̇: the series spring
  // force relaxes to c·Δ̇ with time constant c/K_s. Integrate the embedded second-order form with
  // small explicit steps and compare with the exact first-order solution F = cΔ̇(1 − e^{−t K/c}).
  BilinearDamper dm;
  dm.axis = kX;
  dm.law = {2e4, 0.1, 2e4, 4e6};
  dm.state = 0;
  dm.at = {0, 1, Vec3::Zero(), Vec3::Zero()};
  const double rate = 0.05, tau = 2e4 / 4e6;  // 5 ms
  double e = 0.0, de = 0.0, t = 0.0, dde = 0.0;
  const double dt = 1e-6;
  for (int i = 0; i < 20000; ++i) {  // 20 ms = 4 time constants
    Deflection d;
    d.delta[0] = rate * t;
    d.rate[0] = rate;
    dm.force(d, e, de, &dde);
    de += dt * dde;
    e += dt * de;
    t += dt;
  }
  Deflection d;
  d.delta[0] = rate * t;
  d.rate[0] = rate;
  const double f = dm.force(d, e, de, &dde);
  const double exact = 2e4 * rate * (1.0 - std::exp(-t / tau));
  // Explicit Euler with dt/τ = 2e−4: error O(dt/τ) relative.
  EXPECT_NEAR(f, exact, 1e-3 * exact);
}

}  // namespace
