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

#include "model/coupling/draft_gear.hpp"
#include "model/coupling/intercar_connection.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train.hpp"
#include "model/system/train_static.hpp"
#include "suites/unit/train/train_fixture.hpp"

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
  const track::Alignment line({{track::SegmentKind::circle, 2000.0, R, 0.0}});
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
  // DESIGN §5's "≈ ±50 mm" is the antisymmetric part, b·2·sin θ ≈ 1.2·25/600 = 50.0 mm; both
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

TEST(InterCarCurveGeometry, AtRestOnTheCantedCurveTheElementsAreUndeflected) {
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
  const track::Alignment line({{track::SegmentKind::circle, 3000.0, R, h}});
  const double phi = std::asin(h / track::Alignment::kCantBase);
  const double vb = std::sqrt(f.car.gravity * R * std::tan(phi));
  system::Train train(f.cars(), line, f.pointers, system::ttest::crh380a_intercar(), {vb, 1000.0});
  integrator::ZhaiExplicit z(train.size(), 1e-4);
  z.initialize(train, 0.0, Eigen::VectorXd::Zero(train.size()), Eigen::VectorXd::Zero(train.size()));
  const double delta = car_body_chord_offset(R, f.car.half_bogie_distance, f.car.half_wheelbase);
  const auto ic = system::ttest::crh380a_intercar();
  const double H = ic.damper.height, x_end = -0.5 * ic.car_body_length;
  const double y_left = -ic.damper.lateral_offset * std::cos(phi) + H * std::sin(phi) + delta;
  const double y_right = ic.damper.lateral_offset * std::cos(phi) + H * std::sin(phi) + delta;
  const double straight = ic.car_centre_spacing - ic.car_body_length;
  const double dl_left = closed_form_length(R, y_left, x_end, ic.car_centre_spacing) - straight;
  const double dl_right = closed_form_length(R, y_right, x_end, ic.car_centre_spacing) - straight;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    z.step(train);
    if (i < 10000) continue;  // the second second: settled
    for (int k = 0; k < train.connections(); ++k) {
      const auto& L = train.connection_loads(k);
      worst = std::max({worst, std::abs(L.damper[0].elongation - dl_left),
                        std::abs(L.damper[1].elongation - dl_right)});
    }
  }
  EXPECT_LE(worst, 1e-3);
  std::printf("closed-form damper elongations %.2f / %.2f mm\n", 1e3 * dl_left, 1e3 * dl_right);
  for (int k = 0; k < train.connections(); ++k) {
    const auto& L = train.connection_loads(k);
    // The antisymmetric part is still 2·1.2·sin θ·cos φ ≈ 50 mm.
    EXPECT_NEAR(0.5 * (L.damper[0].elongation - L.damper[1].elongation), 0.050, 1e-3) << k;
    // On their chords the bodies' coupler pivots are inside the 1 mm slack: exactly no force.
    EXPECT_EQ(L.coupler.force, 0.0);
  }
  // The train did move off the nominal state (quasi-static curving is not the zero state).
  EXPECT_GT(z.x().cwiseAbs().maxCoeff(), 1e-5);
  std::printf("max |dX − closed form| over the settled run: %.3e m; car-body y %.3e m\n", worst,
              z.x()[vehicle::Car::dof(vehicle::Car::kCarBody, vehicle::kY)]);
}

}  // namespace
