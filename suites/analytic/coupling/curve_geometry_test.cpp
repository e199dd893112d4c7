// Inter-car elements on a circular curve: on R = 600 m the inter-car dampers at ±1.2 m change
// length by ≈ ±50 mm purely geometrically. Every element's deflection is measured from its free
// geometry on straight track, so that change is a real stroke (toward the dampers' 80 mm stops);
// only each car body's chord offset (it rests on the chord between its bogies) is a choice of
// coordinates. (Corrected: these tests first encoded a zero-deflection reference in the nominal
// curved configuration, which drops the curve's loads on the connection.)
//
// Closed form (plane geometry, no cant): two car bodies whose centres are 25 m apart along a
// circle of radius R, each straight along its tangent. By symmetry about the bisecting radius
// (at θ = 12.5 m / R from each centre), a point at (x, y) of the front body (x < 0 at its rear
// end, y to the right, the curve's centre on the right) and its mirror image on the rear body
// are 2·[(R − y)·sin θ + x·cos θ] apart. The dampers sit at the body ends, x = −12.25 m: the
// straight length is 0.5 m and the change is 2·[(R − y)·sin θ − 12.25·cos θ] − 0.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "model/coupling/draft_gear.hpp"
#include "model/coupling/intercar_connection.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train.hpp"
#include "model/system/train_static.hpp"
#include "suites/unit/system/train_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::coupling;

double closed_form_length(double R, double y, double x_end, double spacing) {
  const double th = 0.5 * spacing / R;
  return 2.0 * ((R - y) * std::sin(th) + x_end * std::cos(th));
}

TEST(InterCarCurveGeometry, DamperLengthChangeOnR600IsAboutFiftyMillimetres) {
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, 1.52, 1.52);
  const double R = 600.0;
  const line::Alignment line({{line::SegmentKind::circle, 2000.0, R, 0.0}});
  const double sf = 1000.0, sr = sf - p.car_centre_spacing;
  const auto fr = connection_frame(line, sf, sr);  // bodies on their track points
  ConnectionLoads L;
  c.evaluate(fr, {}, {}, L);
  const double straight = p.car_centre_spacing - p.car_body_length;  // 0.5 m
  const double dl_left = L.damper[0].length - straight, dl_right = L.damper[1].length - straight;
  // Closed form; the alignment's relative frame integrates the heading with Simpson's rule
  // (exact to ~1e−12 m here), so 1e−9 m.
  EXPECT_NEAR(L.damper[0].length, closed_form_length(R, -1.2, -0.5 * p.car_body_length, 25.0), 1e-9);
  EXPECT_NEAR(L.damper[1].length, closed_form_length(R, 1.2, -0.5 * p.car_body_length, 25.0), 1e-9);
  // docs/model.md §5's "≈ ±50 mm" is the antisymmetric part, b·2·sin θ ≈ 1.2·25/600 = 50.0 mm; both
  // sides also lengthen by ≈ 3.5 mm because the body ends' tangents diverge from the centre line
  // (the closed form above contains both).
  EXPECT_NEAR(0.5 * (dl_left - dl_right), 1.2 * 2.0 * std::sin(12.5 / R), 1e-9);
  EXPECT_NEAR(0.5 * (dl_left - dl_right), 0.050, 0.1e-3);
  EXPECT_GT(dl_left, 0.045);    // outer (left) side of a right-hand curve lengthens
  EXPECT_LT(dl_right, -0.045);  // inner side shortens
  // Measured from the free (straight) lengths, the geometric change is the elongation.
  EXPECT_NEAR(L.damper[0].elongation, dl_left, 1e-9);
  EXPECT_NEAR(L.damper[1].elongation, dl_right, 1e-9);
  // The coupler pivots (11.65 m from the centres) are 3.25 mm farther apart than the straight
  // 1.7 m: past the 1 mm slack with the bodies on their track points.
  const double coupler_closed = closed_form_length(R, 0.0, -(0.5 * p.car_body_length - 0.6), 25.0);
  EXPECT_NEAR(L.coupler.elongation, coupler_closed - 1.7, 1e-9);
  EXPECT_NEAR(L.coupler.force, coupler_force(coupler_closed - 1.7, p.coupler), 1e-3);
  // The diaphragm is turned by the frames' relative yaw −25/R (rear relative to front).
  EXPECT_NEAR(L.diaphragm_rotation.z(), -std::sin(25.0 / R), 1e-9);
}

// Car-body chord offset on a circle (exact plane geometry): the bogie frame rests on the chord of
// its wheelsets, R·(1 − cos(a/R)) inside its track point, and the car body on the chord of the
// bogies' references: R·(1 − cos(l/R)) + (bogie's)·cos(l/R).
double car_body_chord_offset(double R, double l, double a) {
  return R * (1.0 - std::cos(l / R)) + R * (1.0 - std::cos(a / R)) * std::cos(l / R);
}

// Level-plane position of a body point on a right-hand circle of radius R (centre at y = R):
// the body's track point at arc angle α, its canted frame Rz(α)·Rx(φ), the point p in it.
Eigen::Vector3d on_circle(double R, double alpha, double phi, const Eigen::Vector3d& p) {
  const Eigen::Matrix3d F = (Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX())).toRotationMatrix();
  return Eigen::Vector3d(R * std::sin(alpha), R * (1.0 - std::cos(alpha)), 0.0) + F * p;
}

TEST(InterCarCurveGeometry, SettledOnTheCantedCurveTheElementsStrokeByTheChordGeometry) {
  // A 3-car train on R = 600 m with 100 mm cant at the balance speed v_b = sqrt(g·R·tan φ_se),
  // run for 2 s from the nominal state to its settled quasi-static curving state: every car sits
  // in the same state relative to its own frame (measured from its chord), so the inter-car
  // elements' elongations are the closed-form geometry of two car bodies on their chords: a
  // damper point at lateral offset y (right) and height H, on a body whose chord is δ inside its
  // track point, lies at y·cos φ + H·sin φ + δ from the centre line in the level plane, and the
  // mirror-image formula above gives its length. (The car's static Newton solver is only exercised on R = 9000 m; on
  // R = 600 m with the linearised conical contact it does not converge from the zero state, so
  // the settled run stands in for it here.) The bound is physics, not round-off: a common
  // outward shift y of both bodies in their own frames (quasi-static curving, ≈ 7 mm here) moves
  // their ends apart by ≈ 2·sin θ·y ≈ 0.042·y, a few tenths of a mm — so 1 mm.
  system::ttest::Formation f(3);
  const double R = 600.0, h = 0.1;
  const line::Alignment line({{line::SegmentKind::circle, 3000.0, R, h}});
  const double phi = std::asin(h / line::Alignment::kCantBase);
  const double vb = std::sqrt(f.car.gravity * R * std::tan(phi));
  system::Train train(f.cars(), line, f.pointers, system::ttest::crh380a_intercar(), {vb, 1000.0});
  integrator::ZhaiExplicit z(train.size(), 1e-4);
  z.initialize(train, 0.0, Eigen::VectorXd::Zero(train.size()), Eigen::VectorXd::Zero(train.size()));
  const double delta = car_body_chord_offset(R, f.car.half_bogie_distance, f.car.half_wheelbase);
  const auto ic = system::ttest::crh380a_intercar();
  const double straight = ic.car_centre_spacing - ic.car_body_length;
  const double H = ic.damper.height, hc = f.car.carbody_cg_height;
  // The chord reference is horizontal in the level plane: (0, δ, 0) turned into the canted frame.
  const Eigen::Vector3d chord(0.0, delta * std::cos(phi), -delta * std::sin(phi));
  // A car body's damper point in its canted frame from the body's state (small rotations).
  auto point = [&](const Eigen::VectorXd& x, int car, const Eigen::Vector3d& rho) {
    const Eigen::Index o = train.offset(car) + vehicle::Car::dof(vehicle::Car::kCarBody, 0);
    const Eigen::Vector3d u = x.segment<3>(o), th = x.segment<3>(o + 3);
    return Eigen::Vector3d(Eigen::Vector3d(0.0, 0.0, -hc) + chord + rho + u + th.cross(rho));
  };
  double worst = 0.0, worst_coupler = 0.0;
  for (int i = 0; i < 20000; ++i) {
    z.step(train);
    if (i < 10000) continue;  // the second second: settled
    for (int k = 0; k < train.connections(); ++k) {
      const auto& L = train.connection_loads(k);
      const double a_front = (train.car_centre(k, z.time()) - 1000.0) / R;
      const double a_rear = (train.car_centre(k + 1, z.time()) - 1000.0) / R;
      for (int j = 0; j < 2; ++j) {
        const double y = (j == 0 ? -1.0 : 1.0) * ic.damper.lateral_offset;
        const Eigen::Vector3d rho_f(-0.5 * ic.car_body_length, y, hc - H);
        const Eigen::Vector3d rho_r(0.5 * ic.car_body_length, y, hc - H);
        const double len = (on_circle(R, a_front, phi, point(z.x(), k, rho_f)) -
                            on_circle(R, a_rear, phi, point(z.x(), k + 1, rho_r))).norm();
        worst = std::max(worst, std::abs(L.damper[j].elongation - (len - straight)));
      }
      const double xc = 0.5 * ic.car_body_length - ic.coupler.pivot_inset;
      const Eigen::Vector3d cf(-xc, 0.0, hc - ic.coupler.pivot_height);
      const Eigen::Vector3d cr(xc, 0.0, hc - ic.coupler.pivot_height);
      const double lc = (on_circle(R, a_front, phi, point(z.x(), k, cf)) -
                         on_circle(R, a_rear, phi, point(z.x(), k + 1, cr))).norm();
      worst_coupler = std::max(worst_coupler, std::abs(L.coupler.elongation - (lc - 1.7)));
    }
  }
  // 1e−6 m: the closed form uses the same small-rotation point motion; what is left is the
  // heading integral's quadrature and the O(θ²) of the small rotations.
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(worst_coupler, 1e-6);
  std::printf("max |ΔX − closed form| %.2e m (dampers), %.2e m (coupler)\n", worst, worst_coupler);
  for (int k = 0; k < train.connections(); ++k) {
    const auto& L = train.connection_loads(k);
    // The antisymmetric part is 2·1.2·sin θ·cos φ ≈ 50 mm, plus the bodies' small yaw.
    EXPECT_NEAR(0.5 * (L.damper[0].elongation - L.damper[1].elongation), 0.050, 2e-3) << k;
    std::printf("connection %d: dampers ΔX %.2f / %.2f mm, coupler ΔX %.3f mm, F %.0f N\n", k,
                1e3 * L.damper[0].elongation, 1e3 * L.damper[1].elongation,
                1e3 * L.coupler.elongation, L.coupler.force);
  }
  // The train did move off the nominal state (quasi-static curving is not the zero state).
  EXPECT_GT(z.x().cwiseAbs().maxCoeff(), 1e-5);
  std::printf("max |dX − closed form| over the settled run: %.3e m; car-body y %.3e m\n", worst,
              z.x()[vehicle::Car::dof(vehicle::Car::kCarBody, vehicle::kY)]);
}

}  // namespace
