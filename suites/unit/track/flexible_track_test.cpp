// The flexible track as a dynamic system: static equilibrium, load mapping, the convective pad
// rate, the moving window with its ring, and allocation-free stepping (docs/model.md §6, §13).
#include <vector>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/flexible_track.hpp"

// Counting global allocator: lets a test assert that stepping does not allocate.
#include "suites/support/counting_allocator.hpp"
#include "suites/support/rel_near.hpp"

namespace flexible_track_test {

using namespace ttdyn::track;

// The seats' sum balances the loads only to the modal basis' truncation (measured 3e-5).
constexpr double kSeatForceSum = 5e-3;
// Modal tail beyond 2000 modes ≈ l·P/(π²·κGA·2000): 1e-5 of the deflection, with margin.
constexpr double kModalTail = 1e-4;

TrackDiscretization small_window(double L = 60.0, int modes = 143) {
  TrackDiscretization d;
  d.window_length = L;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = modes;
  return d;
}

TEST(FlexibleTrack, StaticEquilibriumHasZeroAccelerations) {
  TrackParameters p;
  FlexibleTrack t(p, small_window());
  t.set_load_points({{Rail::left, 30.1}, {Rail::right, 30.1}, {Rail::left, 32.5}});
  t.set_load(0, {64.7e3, 8e3, 200.0});
  t.set_load(1, {64.7e3, -5e3, -100.0});
  t.set_load(2, {50e3, 0.0, 0.0});
  Vec x(t.dofs()), v = Vec::Zero(t.dofs()), a(t.dofs()), f(t.dofs());
  const auto rep = t.static_equilibrium(0.0, x);
  EXPECT_LT(rep.relative_residual, 1e-12);
  t.generalized_forces(0.0, x, v, 0.0, true, f);
  // Residual force relative to the applied load: CG stops at 1e-12 of ‖F‖.
  Vec F(t.dofs());
  t.generalized_forces(0.0, Vec::Zero(t.dofs()), v, 0.0, true, F);
  EXPECT_LT(f.norm() / F.norm(), 1e-11);
  // Vertical load pushes the rail down, lateral load to the right.
  const ttdyn::kinematics::Motion m = t.rail_motion(0, x, v);
  EXPECT_GT(m.pose.z, 0.0);
  EXPECT_GT(m.pose.y, 0.0);
  // A lateral force at the torsion centre, resisted at the foot 0.082 m below, tilts the head
  // toward the force: φ > 0 about x (axes of docs/model.md §3; the right rail is pushed the other way).
  EXPECT_GT(m.pose.roll, 0.0);
  EXPECT_LT(t.rail_motion(1, x, v).pose.roll, 0.0);
  // Total vertical pad force on the left rail balances the two left loads (114.7 kN). The sum
  // over seats of the rail's modal equilibrium holds to the truncation of the modal basis, not
  // exactly: 0.5 % (measured 3e-5).
  t.accelerations(0.0, x, v, a);
  double sum = 0.0;
  for (double r : t.seat_vertical_forces(Rail::left)) sum -= r;
  std::cout << "[static] seat force sum / applied load = " << sum / 114.7e3 << "\n";
  EXPECT_REL_NEAR(sum, 114.7e3, kSeatForceSum);
}

// The time-step guard's rail point (TrackModel::point_inverse_mass): Σ_k Y_k(ξ)² with the
// mass-normalised sines of the paper's Eqs. (13)–(15), against the closed form of the sum (Lagrange's
// trigonometric identity) Σ_{k=1}^{N} sin²(kθ) = N/2 + 1/4 − sin((2N+1)θ)/(4·sin θ), θ = πξ/l_r,
// times the squared amplitudes 2/(ρA·l_r) (bending) and 2/(ρI_0·l_r) (torsion).
TEST(FlexibleTrack, PointInverseMassIsTheClosedFormSumOfTheSquaredShapes) {
  TrackParameters p;
  const double L = 60.0;
  const int N = 143;
  FlexibleTrack t(p, small_window(L, N));
  const double xi[] = {0.37, 21.5, 30.0, 44.44};
  t.set_load_points({{Rail::left, xi[0]}, {Rail::right, xi[1]}, {Rail::left, xi[2]}, {Rail::right, xi[3]}});
  const double rA = p.rail.rho * p.rail.A, rI = p.rail.rho * p.rail.I_polar;
  for (int j = 0; j < 4; ++j) {
    const double th = M_PI * xi[j] / L;
    const double sum = N / 2.0 + 0.25 - std::sin((2 * N + 1) * th) / (4.0 * std::sin(th));
    const Eigen::Matrix3d W = t.point_inverse_mass(j, j);
    // Round-off of 143 terms of O(1) against a closed form: 1e-12 relative.
    EXPECT_NEAR(W(0, 0), 2.0 / (rA * L) * sum, 1e-12 * W(0, 0)) << "lateral, point " << j;
    EXPECT_NEAR(W(1, 1), 2.0 / (rA * L) * sum, 1e-12 * W(1, 1)) << "vertical, point " << j;
    EXPECT_NEAR(W(2, 2), 2.0 / (rI * L) * sum, 1e-12 * W(2, 2)) << "torsion, point " << j;
    EXPECT_EQ(W(0, 1), 0.0);  // the families are independent coordinates
    EXPECT_EQ(W(0, 2), 0.0);
  }
  // Transfer term between points 0 and 2 (same rail): Σ sin(kα)·sin(kβ) = ½·[D(α−β) − D(α+β)]
  // with D(x) = Σ_{k=1}^{N} cos(kx) = sin((N+½)x)/(2·sin(x/2)) − ½ (Dirichlet's kernel).
  auto D = [&](double x) { return std::sin((N + 0.5) * x) / (2.0 * std::sin(0.5 * x)) - 0.5; };
  const double a = M_PI * xi[0] / L, b = M_PI * xi[2] / L;
  const double cross = 0.5 * (D(a - b) - D(a + b));
  EXPECT_NEAR(t.point_inverse_mass(0, 2)(0, 0), 2.0 / (rA * L) * cross, 1e-12 * t.point_inverse_mass(0, 0)(0, 0));
  EXPECT_NEAR(t.point_inverse_mass(2, 0)(2, 2), 2.0 / (rI * L) * cross, 1e-12 * t.point_inverse_mass(0, 0)(2, 2));
  EXPECT_TRUE(t.point_inverse_mass(0, 1).isZero(0.0));  // different rails
}

TEST(FlexibleTrack, RailAloneMatchesSimplySupportedTimoshenkoBeam) {
  // Central point load on a hinged rail: w = P·l³/(48EI) + P·l/(4κGA) (bending + shear).
  TrackParameters p;
  TrackDiscretization d = small_window(6.0, 2000);
  FlexibleTrackOptions o;
  o.supported = false;
  FlexibleTrack t(p, d, o);
  t.set_load_points({{Rail::right, 3.0}});
  const double P = 10e3;
  t.set_load(0, {P, 0.0, 0.0});
  Vec x(t.dofs());
  t.static_equilibrium(0.0, x);
  const double EI = p.rail.E * p.rail.I_vertical, kGA = p.rail.kappa_vertical * p.rail.G * p.rail.A;
  const double ref = P * 216.0 / (48.0 * EI) + P * 6.0 / (4.0 * kGA);
  // Modal tail beyond 2000 modes: ≈ l·P/(π²·κGA·2000) relative 1e-5 of w; 1e-4 margin.
  EXPECT_REL_NEAR(t.rail_motion(0, x, Vec::Zero(t.dofs())).pose.z, ref, kModalTail);
}

TEST(FlexibleTrack, ConvectivePadRateIsMinusSpeedTimesSlope) {
  // docs/model.md §6: at 350 km/h under a static wheel the convective rate is ≈ 0.05 m/s, ≈ 2.7 kN per
  // seat through C_pv = 50 kN·s/m. Compare the pad forces with and without the train speed.
  TrackParameters p;
  TrackDiscretization d = small_window();
  FlexibleTrackOptions o;
  o.speed = 350.0 / 3.6;
  o.initial_offset = 0.3;
  FlexibleTrack t(p, d, o);
  t.set_load_points({{Rail::left, 30.0}, {Rail::right, 30.0}});
  t.set_load(0, {64.7e3, 0.0, 0.0});
  t.set_load(1, {64.7e3, 0.0, 0.0});
  Vec x(t.dofs()), v = Vec::Zero(t.dofs()), f(t.dofs());
  t.static_equilibrium(0.0, x);
  t.generalized_forces(0.0, x, v, 0.0, true, f);
  const std::vector<double> still = t.seat_vertical_forces(Rail::left);
  t.generalized_forces(0.0, x, v, o.speed, true, f);
  const std::vector<double> moving = t.seat_vertical_forces(Rail::left);
  double worst = 0.0, max_df = 0.0;
  for (int n = 0; n < t.sleepers(); ++n) {
    const double xi = o.initial_offset + n * p.sleeper.spacing;
    // Rail slope at the seat by central differences of the modal shape (h = 1 mm: O(h²) ≈ 1e-7).
    const double h = 1e-3;
    const double slope = (t.rail_motion_at(Rail::left, xi + h, x, v).pose.z -
                          t.rail_motion_at(Rail::left, xi - h, x, v).pose.z) / (2 * h);
    // Rail-side generalized force −R_z changes by −C_pv·(−v·slope) = C_pv·v·slope.
    const double expected = p.fastener.C_vertical * o.speed * slope;
    worst = std::max(worst, std::abs((moving[n] - still[n]) - expected));
    max_df = std::max(max_df, std::abs(expected));
  }
  EXPECT_LT(worst, 1e-4 * max_df);
  std::cout << "[convective] largest convective pad force " << max_df << " N\n";
  EXPECT_NEAR(max_df, 2.7e3, 0.5e3) << "largest convective pad force [N]";
}

TEST(FlexibleTrack, FastAndDirectTransformsGiveTheSameForces) {
  // The whole force evaluation (moving window, convective term, all couplings) with the FFT path
  // vs the direct sums, at a random state: 1e-10 of the largest force (sums of ~N·M terms).
  TrackParameters p;
  TrackDiscretization d = small_window(30.0, 120);
  FlexibleTrackOptions o;
  o.speed = 90.0;
  o.initial_offset = 0.17;
  FlexibleTrack fast(p, d, o);
  o.transform = TransformMethod::direct;
  FlexibleTrack direct(p, d, o);
  for (auto* t : {&fast, &direct}) {
    t->set_load_points({{Rail::left, 12.3}, {Rail::right, 17.0}});
    t->set_load(0, {6e4, 1e4, 300.0});
    t->set_load(1, {5e4, -2e4, -100.0});
  }
  Vec x(fast.dofs()), v(fast.dofs()), a1(fast.dofs()), a2(fast.dofs());
  std::srand(3);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    x[i] = 1e-4 * (std::rand() / double(RAND_MAX) - 0.5);
    v[i] = 1e-2 * (std::rand() / double(RAND_MAX) - 0.5);
  }
  fast.generalized_forces(0.0123, x, v, o.speed, true, a1);
  direct.generalized_forces(0.0123, x, v, o.speed, true, a2);
  EXPECT_LT((a1 - a2).cwiseAbs().maxCoeff(), 1e-10 * a2.cwiseAbs().maxCoeff());
}

TEST(FlexibleTrack, PadForcesMatchTheRailMotionAtEverySeatForUnequalModeCounts) {
  // The pad fields are formed in modal space over max(modes) with zeros beyond each family's
  // count (synthesize_pad_fields); check them, seat by seat, against the rail motion summed
  // directly (rail_motion_at) and the sleeper's own motion, with three different mode counts.
  // Speed 0: no convective term, so the direct rates are the modal ones.
  TrackParameters p;
  TrackDiscretization d = small_window(18.0, 0);
  d.modes_lateral = 41;
  d.modes_vertical = 57;
  d.modes_torsion = 23;
  FlexibleTrackOptions o;
  o.initial_offset = 0.21;
  FlexibleTrack t(p, d, o);
  Vec x(t.dofs()), v(t.dofs()), f(t.dofs());
  std::srand(11);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    x[i] = 1e-4 * (std::rand() / double(RAND_MAX) - 0.5);
    v[i] = 1e-2 * (std::rand() / double(RAND_MAX) - 0.5);
  }
  t.generalized_forces(0.0, x, v, 0.0, false, f);
  const auto g = t.window().at(0.0);
  const auto& fp = p.fastener;
  const auto& sm = t.sleeper_modes();
  const int ns = sm.modes();
  const double y_seat[2] = {0.5 * p.sleeper.length - p.sleeper.rail_seat_offset,
                            0.5 * p.sleeper.length + p.sleeper.rail_seat_offset};
  double worst_z = 0.0, worst_y = 0.0, scale_z = 0.0, scale_y = 0.0;
  for (int n = 0; n < t.sleepers(); ++n) {
    const int s = t.window().slot(g, n);
    const Eigen::Index b = t.slot_base(s);
    const double xi = g.offset + n * p.sleeper.spacing;
    double fy_expected = -p.sleeper.K_lateral_ballast * x[b + ns] -
                         p.sleeper.C_lateral_ballast * v[b + ns];
    for (Rail r : {Rail::left, Rail::right}) {
      const int h = r == Rail::left ? 0 : 1;
      const ttdyn::kinematics::Motion m = t.rail_motion_at(r, xi, x, v);
      double zs = 0.0, zsd = 0.0;
      for (int j = 0; j < ns; ++j) {
        zs += sm.shape(j, y_seat[h]) * x[b + j];
        zsd += sm.shape(j, y_seat[h]) * v[b + j];
      }
      const double Rz = fp.K_vertical * (m.pose.z - zs) + fp.C_vertical * (m.rate.z - zsd);
      const double got = t.seat_vertical_forces(r)[n];
      worst_z = std::max(worst_z, std::abs(got + Rz));
      scale_z = std::max(scale_z, std::abs(Rz));
      fy_expected += fp.K_lateral * (m.pose.y - fp.lateral_lever * m.pose.roll - x[b + ns]) +
                     fp.C_lateral * (m.rate.y - fp.lateral_lever * m.rate.roll - v[b + ns]);
    }
    worst_y = std::max(worst_y, std::abs(f[b + ns] - fy_expected));
    scale_y = std::max(scale_y, std::abs(fy_expected));
  }
  // Sums of ~60 modes and a transform of 2N = 60 points: round-off ~1e-14 of the largest force;
  // a dropped mode, a wrong amplitude or a wrong lever gives an O(1) relative error.
  EXPECT_LT(worst_z, 1e-10 * scale_z);
  EXPECT_LT(worst_y, 1e-10 * scale_y);
}

TEST(FlexibleTrack, UndampedFreeVibrationConservesEnergy) {
  // With every damper set to zero and the track at rest in the window (v = 0), the coupled
  // rail–pad–sleeper–ballast system is conservative: E = ½vᵀMv + ½xᵀKx must stay constant.
  // A wrong sign or a missing term in any coupling would break the symmetry of K and show here.
  TrackParameters p;
  p.fastener.C_vertical = p.fastener.C_lateral = 0.0;
  p.sleeper.C_lateral_ballast = 0.0;
  p.ballast.C_sleeper = p.ballast.C_shear = p.ballast.C_subgrade = 0.0;
  TrackDiscretization d = small_window(12.0, 40);
  FlexibleTrack t(p, d, {});
  t.set_load_points({{Rail::left, 6.1}, {Rail::right, 5.9}});
  t.set_load(0, {6e4, 1e4, 500.0});
  t.set_load(1, {6e4, -1e4, 0.0});
  Vec x0(t.dofs());
  t.static_equilibrium(0.0, x0);
  t.set_load(0, {});  // release
  t.set_load(1, {});
  Vec f(t.dofs());
  auto energy = [&](const Vec& x, const Vec& v) {
    t.generalized_forces(0.0, x, v, 0.0, false, f);
    return 0.5 * v.dot(t.masses().cwiseProduct(v)) - 0.5 * x.dot(f);
  };
  const double dt = 2e-6;  // ω_max·dt ≈ 0.18: the method's energy error O((ω·dt)²) stays small
  ttdyn::integrator::ZhaiExplicit integ(t.dofs(), dt);
  integ.initialize(t, 0.0, x0, Vec::Zero(t.dofs()));
  const double e0 = energy(x0, Vec::Zero(t.dofs()));
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {  // 40 ms: several periods of the track resonances
    integ.step(t);
    if (i % 100 == 0) worst = std::max(worst, std::abs(energy(integ.x(), integ.v()) / e0 - 1.0));
  }
  std::cout << "[energy] worst relative energy deviation " << worst << "\n";
  EXPECT_LT(worst, 1e-4);  // measured 8.6e-6; a flipped lever sign gives > 1e-2
}

TEST(FlexibleTrack, SameInputGivesBitIdenticalState) {
  // Determinism (house rules): two independent runs through re-entries agree bit for bit.
  auto run = [] {
    TrackParameters p;
    FlexibleTrackOptions o;
    o.speed = 97.2;
    o.initial_offset = 0.05;
    FlexibleTrack t(p, small_window(24.0, 57), o);
    t.set_load_points({{Rail::left, 12.0}, {Rail::right, 12.0}});
    t.set_load(0, {64.7e3, 2e3, 50.0});
    t.set_load(1, {64.7e3, -2e3, -50.0});
    ttdyn::integrator::ZhaiExplicit integ(t.dofs(), 1.4e-5);
    integ.initialize(t, 0.0, Vec::Zero(t.dofs()), Vec::Zero(t.dofs()));
    for (int i = 0; i < 1000; ++i) {  // 1.36 m: two sleepers re-enter
      integ.step(t);
      t.after_step(integ.time(), integ.x_mut(), integ.v_mut());
    }
    return Vec(integ.x());
  };
  const Vec a = run(), b = run();
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(a.cwiseAbs().maxCoeff(), 0.0);
}

TEST(MovingWindow, RingKeepsUniformSpacingAndWrapsOncePerSpacing) {
  const MovingWindow w(10, 0.6, 0.25, 100.0);
  const auto g0 = w.at(0.0);
  EXPECT_DOUBLE_EQ(g0.offset, 0.25);
  EXPECT_EQ(g0.head, 0);
  // After 0.3 m the sleepers have moved back past ξ = 0: slot 0 is now at the front.
  const auto g1 = w.at(0.3 / 100.0);
  EXPECT_NEAR(g1.offset, 0.55, 1e-12);
  EXPECT_EQ(g1.head, 1);
  EXPECT_EQ(w.slot(g1, 9), 0);
  // One full window later the ring is back to its start.
  const auto g2 = w.at(6.0 / 100.0);
  EXPECT_NEAR(g2.offset, 0.25, 1e-9);
  EXPECT_EQ(g2.head, 0);
}

TEST(FlexibleTrack, ReenteringSleeperStartsFromItsStaticState) {
  TrackParameters p;
  TrackDiscretization d = small_window(12.0, 40);
  FlexibleTrackOptions o;
  o.speed = 100.0;
  o.initial_offset = 0.1;
  FlexibleTrack t(p, d, o);
  Vec x = Vec::Constant(t.dofs(), 1e-4), v = Vec::Constant(t.dofs(), 1e-3);
  t.after_step(0.0005, x, v);  // moved 0.05 m: nothing left the window
  EXPECT_EQ(x[t.slot_base(0)], 1e-4);
  t.after_step(0.0015, x, v);  // moved 0.15 m: slot 0 left the rear and re-entered at the front
  for (Eigen::Index i = 0; i < 9; ++i) {
    EXPECT_EQ(x[t.slot_base(0) + i], 0.0);
    EXPECT_EQ(v[t.slot_base(0) + i], 0.0);
  }
  EXPECT_EQ(x[t.slot_base(1)], 1e-4);
}

TEST(FlexibleTrack, SteppingDoesNotAllocate) {
  TrackParameters p;
  FlexibleTrackOptions o;
  o.speed = 83.3;
  o.initial_offset = 0.1;
  FlexibleTrack t(p, small_window(), o);
  t.set_load_points({{Rail::left, 30.0}, {Rail::right, 30.0}});
  t.set_load(0, {64.7e3, 1e3, 10.0});
  t.set_load(1, {64.7e3, -1e3, 10.0});
  ttdyn::integrator::ZhaiExplicit integ(t.dofs(), 1.4e-5);
  integ.initialize(t, 0.0, Vec::Zero(t.dofs()), Vec::Zero(t.dofs()));
  integ.step(t);
  const long before = ttdyn::test::allocation_count();
  // 200 steps move the sleepers 0.23 m; from the offset 0.1 m one sleeper re-enters on the way.
  for (int i = 0; i < 200; ++i) {
    t.set_load(0, {64.7e3 + i, 1e3, 10.0});
    integ.step(t);
    t.after_step(integ.time(), integ.x_mut(), integ.v_mut());
    volatile double z = t.rail_motion(0, integ.x(), integ.v()).pose.z;
    (void)z;
  }
  EXPECT_EQ(ttdyn::test::allocation_count() - before, 0);
}

}  // namespace flexible_track_test

// The allocation checks above are only meaningful if the counting operator new is the one linked.
TEST(CountingAllocator, CountsAHeapAllocationInThisProgram) {
  const long before = ttdyn::test::allocation_count();
  auto* p = new std::vector<double>(16);
  EXPECT_GE(ttdyn::test::allocation_count() - before, 1);
  delete p;
}
