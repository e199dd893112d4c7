// Quasi-static curving (docs/model.md §4, §10.8): R = 9000 m, 125 mm cant, half-cosine transition; the
// 42-DOF car run through the transition into the circle on rigid track with the linearised conical
// contact. At the balance speed v_b = sqrt(g·R·tan φ_se) ≈ 309 km/h the left/right wheel-load
// difference in the circle is below 1 % of P0 and the car body stays centred on the track; below
// v_b the low-rail (right) wheels carry more, above v_b the high-rail (left) wheels.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "reference/analytic/balance_speed.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

struct CurveResult {
  std::array<double, 4> PL{}, PR{};  // mean wheel loads over the window, N
  double body_y = 0.0;               // mean car-body lateral displacement, m
  std::array<double, 4> ws_y{};      // mean wheelset lateral displacement, m
  std::array<double, 4> Fy{};        // mean lateral contact force on the wheelset, N
};

line::Alignment line(line::RampShape ramp = line::RampShape::half_cosine) {
  return line::Alignment({{line::SegmentKind::tangent, 30.0},
                           {line::SegmentKind::transition, 200.0},
                           {line::SegmentKind::circle, 1000.0, 9000.0, 0.125}},
                          ramp);
}

// Runs until the car centre is at s_end and averages over the last `window` metres (the whole car
// is then more than 400 m into the circle: the car-body lateral mode, 0.6 Hz with ζ ≈ 0.17, has
// decayed by e^{−5} since the transition).
CurveResult run(double v, line::RampShape ramp = line::RampShape::half_cosine,
               double s_end = 800.0, double window = 150.0) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  const line::Alignment al = line(ramp);
  Car car(p, al, contact, {v, 0.0, 0});
  const double dt = 2e-4;  // car limit ≈ 6.8e-4 s
  integrator::ZhaiExplicit z(car.size(), dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  z.initialize(car, 0.0, zero, zero);
  const long n = std::lround(s_end / v / dt);
  const long n0 = std::lround((s_end - window) / v / dt);
  CurveResult r;
  long count = 0;
  for (long i = 0; i < n; ++i) {
    z.step(car);
    // Linear ramp: the cant-rate jumps at the ramp ends as frame velocity changes (no-op for the
    // half-cosine ramp).
    car.apply_frame_velocity_jumps(z.time() - dt, z.time(), z.v_mut());
    if (i < n0) continue;
    ++count;
    for (int k = 0; k < 4; ++k) {
      r.PL[k] += car.contact(k).wheel[kLeft].P;
      r.PR[k] += car.contact(k).wheel[kRight].P;
      r.ws_y[k] += z.x()[Car::dof(Car::wheelset(k), kY)];
      r.Fy[k] += car.contact(k).force[1];
    }
    r.body_y += z.x()[Car::dof(Car::kCarBody, kY)];
  }
  for (int k = 0; k < 4; ++k) {
    r.PL[k] /= count;
    r.PR[k] /= count;
    r.ws_y[k] /= count;
    r.Fy[k] /= count;
  }
  r.body_y /= count;
  return r;
}

TEST(QuasiStaticCurving, BalanceSpeedOfTheV4Curve) {
  const double vb = reference::balance_speed(9000.0, 0.125);
  EXPECT_NEAR(vb * 3.6, 309.0, 1.0);  // issue 4: ≈ 309 km/h
  EXPECT_NEAR(reference::cant_deficiency_acceleration(vb, 9000.0, 0.125), 0.0, 1e-12);
}

TEST(QuasiStaticCurving, NoLoadTransferAndNoBodyOffsetAtTheBalanceSpeed) {
  const auto p = vtest::crh380a();
  const double P0 = p.static_wheel_load();
  const double vb = reference::balance_speed(9000.0, 0.125);
  const CurveResult r = run(vb);
  const double b0 = p.contact_half_distance();
  const double gyro = p.wheelset.Iy * (vb / p.wheel_radius) * vb / 9000.0;
  for (int k = 0; k < 4; ++k) {
    std::printf("v_b: ws%d P_L = %.1f N, P_R = %.1f N, y = %.3f mm, F_y = %.1f N\n", k + 1, r.PL[k],
                r.PR[k], 1e3 * r.ws_y[k], r.Fy[k]);
    // The wheelset's roll balance pins the signs: b0·(P_L − P_R) = I_wy·(v/r0)·v·κ − 2·P0·y
    // + r0·F_y — the gyroscopic roll moment (≈ 234 N·m, outer wheel heavier; a flipped sign
    // would give the inner one more), the shift of the contact points under the steering offset
    // y, and the lateral contact force F_y acting r0 below the CG. F_y is the curving force that
    // the primary yaw stiffness demands (the wheelsets are turned by ±a/R against the bogie:
    // ≈ ±2.3 kN on R = 9000 m, leading wheelset pushed out, trailing in), so P_L − P_R alternates
    // by ≈ ±1.3 kN between the wheelsets of a bogie. 15 %: primary-suspension roll moments and
    // creep spin are left out.
    const double expected = (gyro - 2.0 * P0 * r.ws_y[k] + p.wheel_radius * r.Fy[k]) / b0;
    EXPECT_NEAR(r.PL[k] - r.PR[k], expected, 0.15 * std::abs(expected)) << "wheelset " << k + 1;
  }
  // Per bogie (the curving forces' ±r0·F_y cancel): the remainder is the gyroscopic moment and
  // the contact shift, 2·P0·y/b0 with the wheelsets ≈ 2.4 mm out to steer against the primary
  // yaw stiffness (≈ 1.1 % of P0 together): 1.5 % of P0 bounds it. (Corrected: the bound was 1 %
  // per wheelset while the curve's relative yaw did not load the primary suspension.)
  for (int kb = 0; kb < 2; ++kb) {
    const double mean = 0.5 * ((r.PL[2 * kb] - r.PR[2 * kb]) + (r.PL[2 * kb + 1] - r.PR[2 * kb + 1]));
    EXPECT_LT(std::abs(mean), 0.015 * P0) << "bogie " << kb + 1;
  }
  std::printf("v_b: car body y = %.3f mm\n", 1e3 * r.body_y);
  // "Near zero": the car body follows the wheelsets' steering offset (≈ −2.4 mm: rolling-radius
  // difference against the primary yaw stiffness), far below the ≈ 17 mm it moves at 250 km/h.
  EXPECT_LT(std::abs(r.body_y), 3e-3);
}

TEST(QuasiStaticCurving, LowRailCarriesMoreBelowAndHighRailAboveTheBalanceSpeed) {
  const auto p = vtest::crh380a();
  const double P0 = p.static_wheel_load();
  const CurveResult slow = run(250.0 / 3.6), fast = run(350.0 / 3.6);
  for (int k = 0; k < 4; ++k) {
    std::printf("250 km/h: ws%d P_L − P_R = %.1f N; 350 km/h: %.1f N\n", k + 1,
                slow.PL[k] - slow.PR[k], fast.PL[k] - fast.PR[k]);
    // Right-hand curve: the right rail is the low rail. The transfer scales with the cant
    // deficiency (−0.28 m/s² at 250, +0.27 m/s² at 350 km/h): a few per cent of P0, so 0.5 % P0
    // is a margin well clear of the balance-speed residual.
    EXPECT_GT(slow.PR[k] - slow.PL[k], 0.005 * P0) << "wheelset " << k + 1;
    EXPECT_GT(fast.PL[k] - fast.PR[k], 0.005 * P0) << "wheelset " << k + 1;
  }
  std::printf("car body y: 250 km/h %.2f mm, 350 km/h %.2f mm\n", 1e3 * slow.body_y,
              1e3 * fast.body_y);
  // Below v_b the car body leans toward the low rail (+y, right), above it toward the high rail.
  EXPECT_GT(slow.body_y, 5e-3);
  EXPECT_LT(fast.body_y, -5e-3);
}

TEST(QuasiStaticCurving, LinearRampReachesTheSameCircleState) {
  // The linear-ramp option (cant-rate jumps applied as frame velocity changes) must settle to the
  // same quasi-static state in the circle as the default half-cosine ramp: the circle's state
  // does not depend on how it was entered. 0.1 % of P0 and 0.1 mm: the residual transients.
  const auto p = vtest::crh380a();
  const double v = 280.0 / 3.6;
  const CurveResult a = run(v), b = run(v, line::RampShape::linear);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.PL[k], b.PL[k], 1e-3 * p.static_wheel_load()) << "wheelset " << k + 1;
    EXPECT_NEAR(a.PR[k], b.PR[k], 1e-3 * p.static_wheel_load()) << "wheelset " << k + 1;
  }
  EXPECT_NEAR(a.body_y, b.body_y, 1e-4);
}

}  // namespace
