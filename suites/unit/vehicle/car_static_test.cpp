// The assembled car (docs/model.md §4): 42 DOF + Maxwell states, static equilibrium (docs/model.md §7.3, §10.11),
// the Zhai time-step limit of the linearised car (docs/model.md §8).
#include <gtest/gtest.h>

#include <cmath>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "model/vehicle/car_channels.hpp"
#include "model/vehicle/linearization.hpp"
#include "model/vehicle/static_equilibrium.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

TEST(Car, HasFortyTwoBodyDofsAndOneStatePerMaxwellDamper) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {80.0, 0.0, 0});
  EXPECT_EQ(Car::kBodyDofs, 42);
  ASSERT_EQ(car.bodies().size(), 7u);
  // 8 primary dampers + 4 yaw dampers + 2 lateral dampers, all with series stiffness.
  EXPECT_EQ(car.dampers().size(), 14u);
  EXPECT_EQ(car.size(), 42 + 14);
  // 4 air springs + 2 traction rods + 8 primary springs (one per axle box); 2 bump-stops, 2 bars.
  EXPECT_EQ(car.springs().size(), 14u);
  EXPECT_EQ(car.bump_stops().size(), 2u);
  EXPECT_EQ(car.anti_roll_bars().size(), 2u);
  auto q = p;
  q.maxwell_dampers = false;
  Car plain(q, line, contact, {80.0, 0.0, 0});
  EXPECT_EQ(plain.size(), 42);
}

TEST(Car, StaticEquilibriumOnTangentTrack) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  const StaticResult r = solve_static_equilibrium(car);
  ASSERT_TRUE(r.converged);
  // The stated bound: residual ≤ 1e−9 of each body's weight (force) / weight·1 m (moment).
  EXPECT_LE(r.max_relative_residual, 1e-9);
  EXPECT_NEAR(r.wheel_load_sum, r.total_weight, 1e-9 * r.total_weight);
  const double P0 = (p.carbody.mass + 2 * p.bogie.mass + 4 * p.wheelset.mass) * p.gravity / 8.0;
  EXPECT_NEAR(P0, 64.7e3, 0.05e3);
  for (const auto& ws : r.wheel_loads)
    for (double P : ws) EXPECT_NEAR(P, P0, 0.005 * P0);
}

TEST(Car, StaticEquilibriumWhenTheContactPreloadDoesNotMatch) {
  // A contact linearised about a load 3 % above the car's P0: the zero state is no longer in
  // equilibrium, Newton has to lift the wheelsets by ΔP/k_H, and the loads must still come out as
  // the car's weight (the solver does not rely on the design preloads being right).
  const auto p = vtest::crh380a();
  auto cp = vtest::conical_contact(p);
  cp.static_load *= 1.03;
  LinearConicalContact contact(cp);
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  const StaticResult r = solve_static_equilibrium(car);
  ASSERT_TRUE(r.converged);
  EXPECT_GE(r.iterations, 1);
  EXPECT_LE(r.max_relative_residual, 1e-9);
  EXPECT_NEAR(r.wheel_load_sum, r.total_weight, 1e-9 * r.total_weight);
  const double P0 = p.static_wheel_load();
  for (const auto& ws : r.wheel_loads)
    for (double P : ws) EXPECT_NEAR(P, P0, 1e-6 * P0);
  const double lift = 0.03 * P0 / contact.vertical_stiffness_bound();
  EXPECT_NEAR(r.x[Car::dof(Car::wheelset(0), kZ)], -lift, 1e-3 * lift);
}

TEST(Car, StaticEquilibriumOnTheCantedCurveAtTheBalanceSpeed) {
  // Quasi-static curving by the static solver: on R = 9000 m with 125 mm cant at v_b the wheel
  // loads are nearly equal left/right and their sum is the weight divided by cos φ_se (the canted
  // frame's vertical load M(g cos φ + v²κ sin φ) = Mg/cos φ).
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  const line::Alignment line({{line::SegmentKind::tangent, 100.0},
                               {line::SegmentKind::transition, 100.0},
                               {line::SegmentKind::circle, 2000.0, 9000.0, 0.125}});
  const double phi = std::asin(0.125 / 1.5);
  const double vb = std::sqrt(p.gravity * 9000.0 * std::tan(phi));
  EXPECT_NEAR(vb * 3.6, 309.0, 1.0);
  Car car(p, line, contact, {vb, 1000.0, 0});
  const StaticResult r = solve_static_equilibrium(car);
  ASSERT_TRUE(r.converged);
  const double P0 = p.static_wheel_load();
  // 1e−8: the bodies' canted frames are turned against each other about the vertical by l·κ,
  // so their z axes differ by ≈ φ_se·l·κ and the loads they pass on are summed along slightly
  // different normals — second order, ≈ φ·(l·κ)²/2 ≈ 3e−8 at most.
  EXPECT_NEAR(r.wheel_load_sum, r.total_weight / std::cos(phi), 1e-8 * r.total_weight);
  // Per bogie the left/right difference is the wheelsets' gyroscopic roll moment and the contact
  // shift under the steering offset (≈ 1.1 % of P0 together, see
  // suites/analytic/vehicle/curving_test.cpp); between the two wheelsets of a bogie it alternates
  // by ≈ ±1.3 kN through the curving forces that the primary yaw stiffness demands (they act at
  // rail level). (Corrected: the bound was 1 % per wheelset while the curve's relative yaw did
  // not load the primary suspension.)
  for (int kb = 0; kb < 2; ++kb) {
    const double mean = 0.5 * ((r.wheel_loads[2 * kb][0] - r.wheel_loads[2 * kb][1]) +
                               (r.wheel_loads[2 * kb + 1][0] - r.wheel_loads[2 * kb + 1][1]));
    EXPECT_LT(std::abs(mean), 0.015 * P0) << "bogie " << kb + 1;
  }
  // The car body stays near the track's centre line: it follows the wheelsets' steering offset
  // (≈ 2.4 mm out against the primary yaw stiffness).
  EXPECT_LT(std::abs(r.x[Car::dof(Car::kCarBody, kY)]), 3e-3);
}

TEST(Car, ZhaiStepLimitOfTheLinearisedCarIsSharp) {
  // The limit from the linearised car's amplification matrix (docs/model.md §8): 0.9× the limit stays
  // bounded, 1.1× diverges — shown by integrating the full (nonlinear) car from a small offset.
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  Eigen::MatrixXd Jx, Jv;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(car.size()), v0 = x0;
  linearize(car, 0.0, x0, v0, Jx, Jv);
  const TimeStepEstimate e = time_step_estimate(Jx, Jv);
  std::printf("omega_max = %.1f rad/s (%.1f Hz), zeta = %.3f, dt_limit = %.3e s\n", e.omega_max,
              e.omega_max / (2 * M_PI), e.zeta, e.dt_limit);
  // The limit cannot exceed the undamped limit 2/ω of the highest pole; the stiff poles are the
  // Hertz contact on the wheelsets (≈ sqrt(2·k_H/M_w) ≈ 1.1e3 rad/s) and the Maxwell dampers'
  // critically damped relaxation (K_s/C2 ≈ 700 1/s for the lateral damper), so it must lie within
  // a factor 3 of 2/ω_max.
  EXPECT_LE(e.dt_limit, 2.0 / e.omega_max);
  EXPECT_GT(e.dt_limit, 2.0 / e.omega_max / 3.0);
  std::printf("spectral radius at 0.9x: %.9f, at 1.1x: %.9f\n",
              zhai_spectral_radius(Jx, Jv, 0.9 * e.dt_limit), zhai_spectral_radius(Jx, Jv, 1.1 * e.dt_limit));
  EXPECT_THROW(require_stable_dt(1.2 * e.dt_limit, e, "car"), std::invalid_argument);
  EXPECT_NO_THROW(require_stable_dt(1.4e-5, e, "car"));
  auto run = [&](double dt) {
    integrator::ZhaiExplicit z(car.size(), dt);
    Eigen::VectorXd x = x0;
    x[Car::dof(Car::wheelset(0), kZ)] = 1e-5;
    x[Car::dof(Car::kCarBody, kY)] = 1e-3;
    for (Eigen::Index j = Car::kBodyDofs; j < car.size(); ++j) x[j] = 1e-4;  // Maxwell states
    z.initialize(car, 0.0, x, v0);
    double m = 0.0;
    for (int i = 0; i < 5000 && std::isfinite(m) && m < 1.0; ++i) {
      z.step(car);
      for (int b = 0; b < Car::kBodies; ++b)
        for (int d : {kY, kZ, kRoll, kYaw}) m = std::max(m, std::abs(z.x()[Car::dof(b, d)]));
    }
    return m;
  };
  // The car's own limit adds the Maxwell elements on their C2 branch (the lateral damper's
  // K_s/C2 = 697 1/s): that is what a nonlinear run, whose dampers leave the C1 branch, needs.
  const Car::StepLimit lim = car.step_limit(0.0, x0, v0);
  std::printf("car step limit %.3e s (%s); Maxwell rate %.1f 1/s -> %.3e s\n", lim.dt_limit,
              lim.governed_by.c_str(), lim.maxwell_rate, lim.maxwell_dt_limit);
  EXPECT_LE(lim.dt_limit, e.dt_limit);
  EXPECT_NEAR(lim.maxwell_rate, p.lateral_damper.series_stiffness / p.lateral_damper.c2, 1e-9);
  EXPECT_LT(run(0.9 * lim.dt_limit), 1e-2);
  const double grown = run(1.1 * e.dt_limit);
  EXPECT_TRUE(!std::isfinite(grown) || grown > 1.0) << grown;
}

}  // namespace

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

TEST(Car, LinearRampCantRateJumpIsAppliedAsAFrameVelocityChange) {
  // Linear ramp: dφ_se/ds jumps at the transition start, so the frame's roll rate jumps by
  // v·Δφ'. A body's absolute motion cannot jump: its relative roll rate changes by −v·Δφ' and its
  // relative lateral rate by −h_cg·v·Δφ' (the frame point at the CG height moves with the frame's
  // roll about the rail-level axis). apply_frame_velocity_jumps does that once per crossing.
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  const line::Alignment line({{line::SegmentKind::tangent, 100.0},
                               {line::SegmentKind::transition, 200.0},
                               {line::SegmentKind::circle, 500.0, 9000.0, 0.125}},
                              line::RampShape::linear);
  const double v = 80.0;
  Car car(p, line, contact, {v, 50.0, 0});
  Eigen::VectorXd vel = Eigen::VectorXd::Zero(car.size());
  // Car centre from 50 m to 100.5 m: the car body, bogie 2 and wheelsets 3, 4 cross s = 100 m.
  const double t0 = 0.0, t1 = 50.5 / v;
  car.apply_frame_velocity_jumps(t0, t1, vel);
  const double jump = 0.125 / 200.0 / 1.5;  // dφ/ds at the ramp start
  for (int b = 0; b < Car::kBodies; ++b) {
    const double s0 = car.body_track_position(b, t0), s1 = car.body_track_position(b, t1);
    const bool crossed = s0 < 100.0 && s1 >= 100.0;
    EXPECT_NEAR(vel[Car::dof(b, kRoll)], crossed ? -v * jump : 0.0, 1e-15) << car.bodies()[b].name;
    EXPECT_NEAR(vel[Car::dof(b, kY)], crossed ? -car.bodies()[b].cg_height * v * jump : 0.0, 1e-15);
  }
  // Half-cosine ramp: nothing to apply.
  const line::Alignment smooth({{line::SegmentKind::tangent, 100.0},
                                 {line::SegmentKind::transition, 200.0},
                                 {line::SegmentKind::circle, 500.0, 9000.0, 0.125}});
  Car car2(p, smooth, contact, {v, 50.0, 0});
  Eigen::VectorXd vel2 = Eigen::VectorXd::Zero(car2.size());
  car2.apply_frame_velocity_jumps(t0, t1, vel2);
  EXPECT_EQ(vel2.norm(), 0.0);
}

TEST(Car, RestStateIsInEquilibriumOnTangentWithAndWithoutMaxwellStates) {
  // The zero state (velocities zero, nominal spin) is exactly balanced by the preloads: every
  // acceleration vanishes to round-off (1e−9 m/s²), for both damper options.
  for (bool maxwell : {true, false}) {
    auto p = vtest::crh380a();
    p.maxwell_dampers = maxwell;
    LinearConicalContact contact(vtest::conical_contact(p));
    line::Alignment line;
    Car car(p, line, contact, {90.0, 0.0, 0});
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
    Eigen::VectorXd a(car.size());
    car.accelerations(0.0, zero, zero, a);
    EXPECT_LT(a.cwiseAbs().maxCoeff(), 1e-9) << "maxwell " << maxwell;
    // The floor above bogie 1 sees no acceleration either.
    EXPECT_LT(Car::point_acceleration(a, Car::kCarBody, Vec3(8.75, 0.0, 0.3)).norm(), 1e-9);
  }
}

}  // namespace


namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

TEST(CarChannels, NamesFollowDesign3AndValuesMatchTheCar) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {80.0, 0.0, 0});
  const CarChannels ch(car, "car1", 1.2);
  // 7 bodies × 6 DOF × (x, v, a) + 2 floors × 3 + 8 wheels × 9 (incl. patches, flange_N) + elements (air springs 3 axes,
  // traction rods 1, primary springs 3; 14 dampers, 2 stops, 2 bars).
  EXPECT_EQ(ch.size(), 7u * 6 * 3 + 6 + 8 * 9 + (4 * 3 + 2 + 8 * 3) + 14 + 2 + 2);
  auto find = [&](const std::string& n) {
    for (std::size_t i = 0; i < ch.size(); ++i)
      if (ch.specs()[i].name == n) return static_cast<long>(i);
    return -1L;
  };
  ASSERT_GE(find("car1.body.az"), 0);
  EXPECT_EQ(ch.specs()[find("car1.body.az")].unit, "m/s2");
  ASSERT_GE(find("car1.ws1.L.P"), 0);
  ASSERT_GE(find("car1.ws4.R.Q"), 0);
  ASSERT_GE(find("car1.ws1.L.patches"), 0);
  EXPECT_EQ(ch.specs()[find("car1.ws3.R.flange_N")].unit, "N");
  ASSERT_GE(find("car1.ws2.spin"), 0);
  ASSERT_GE(find("car1.bogie1.yaw_damper.L.F"), 0);
  ASSERT_GE(find("car1.bogie2.air_spring.R.Fz"), 0);
  // Values at rest: static wheel loads and the air-spring preload (−Mc·g/4 on the car body).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  Eigen::VectorXd a(car.size());
  car.accelerations(0.0, zero, zero, a);
  std::vector<double> out(ch.size());
  ch.values(car, zero, zero, a, zero, out.data());
  EXPECT_NEAR(out[find("car1.ws1.L.P")], p.static_wheel_load(), 1e-6);
  EXPECT_NEAR(out[find("car1.bogie2.air_spring.R.Fz")], -p.carbody.mass * p.gravity / 4.0, 1e-6);
  EXPECT_EQ(out[find("car1.body.az")], a[Car::dof(Car::kCarBody, kZ)]);
}

}  // namespace

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

TEST(Car, ExternalLoadAndStateSegmentsForTrainAssembly) {
  // A train assembly evaluates each car on a segment of the train state and adds inter-car loads.
  // A 10 kN longitudinal pull on the car body at rest: a_x = F/Mc on the car body alone at the
  // first evaluation (the suspension has not moved yet), computed from a segment.
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {80.0, 0.0, 0});
  const Eigen::Index n = car.size();
  Eigen::VectorXd train_x = Eigen::VectorXd::Zero(3 * n), train_v = train_x, train_a = train_x;
  car.external_load(Car::kCarBody).force = Vec3(1e4, 0.0, 0.0);
  car.accelerations(0.0, train_x.segment(n, n), train_v.segment(n, n), train_a.segment(n, n));
  EXPECT_NEAR(train_a[n + Car::dof(Car::kCarBody, kX)], 1e4 / p.carbody.mass, 1e-12);
  EXPECT_LT(train_a.head(n).norm() + train_a.tail(n).norm(), 1e-300);  // neighbours untouched
  car.external_load(Car::kCarBody).clear();
  car.accelerations(0.0, train_x.segment(n, n), train_v.segment(n, n), train_a.segment(n, n));
  EXPECT_LT(train_a.segment(n, n).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
