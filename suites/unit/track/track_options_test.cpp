// The `equivalent` and `rigid` track options behind the same interface as the flexible track.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/equivalent_track.hpp"
#include "suites/support/rel_near.hpp"

namespace track_options_test {

using namespace ttdyn::track;

// The equivalent stiffness comes from the same flexible solves (CG to 1e-12).
constexpr double kSameSolves = 1e-9;
// Settled after 0.7 s ≫ 2m/c against the flexible head: the same solves, exact superposition.
constexpr double kSettledHead = 1e-8;
// 0.7 s = 32 decay times (transient < e^{−32} ≈ 1e-14): F/k to the integrator's rounding.
constexpr double kSettledAtForceOverStiffness = 1e-9;

TrackDiscretization window60() {
  TrackDiscretization d;
  d.window_length = 120.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = 400;
  return d;
}

TEST(EquivalentTrack, StaticStiffnessEqualsTheFlexibleTracksAndMassIs155kg) {
  const TrackParameters p;
  const TrackDiscretization d = window60();
  auto eq = make_track(TrackOption::equivalent, p, d);
  eq->set_load_points({{Rail::left, 60.0}, {Rail::right, 60.0}});
  auto& e = static_cast<EquivalentTrack&>(*eq);
  EXPECT_NEAR(e.mass(), 155.0, 1.0);  // docs/model.md §6: ≈ 155 kg
  // Flexible compliance under unit vertical loads on both rails (a wheelset), over a sleeper and
  // mid-span.
  double c = 0.0;
  for (double eps : {0.0, 0.3}) {
    FlexibleTrackOptions o;
    o.initial_offset = eps;
    FlexibleTrack f(p, d, o);
    f.set_load_points({{Rail::left, 60.0}, {Rail::right, 60.0}});
    f.set_load(0, {1.0, 0.0, 0.0});
    f.set_load(1, {1.0, 0.0, 0.0});
    Vec x(f.dofs());
    f.static_equilibrium(0.0, x);
    c += 0.5 * f.rail_motion(0, x, Vec::Zero(f.dofs())).pose.z;
  }
  // Same solves (CG to 1e-12): agreement to 1e-9.
  EXPECT_REL_NEAR(e.vertical_stiffness(0), 1.0 / c, kSameSolves);
  // Left and right agree (symmetric track and loads).
  EXPECT_NEAR(e.vertical_stiffness(1), e.vertical_stiffness(0), 1e-9 * e.vertical_stiffness(0));
  std::cout << "[equivalent] k_z = " << e.vertical_stiffness(0) << " N/m, k_y = "
            << e.lateral_stiffness(0) << " N/m, c_z = " << e.vertical_damping()
            << " N s/m, c_y = " << e.lateral_damping() << " N s/m, m = " << e.mass() << " kg\n";
  // Series dampers: 1/(1/50 + 1/58.8 + 1/31) kN·s/m and 1/(1/50 + 1/40) kN·s/m.
  EXPECT_NEAR(e.vertical_damping(), 1.0 / (1 / 50e3 + 1 / 58.8e3 + 1 / 31e3), 1e-6);
  EXPECT_NEAR(e.lateral_damping(), 1.0 / (1 / 50e3 + 1 / 40e3), 1e-6);
  // Its static deflection under a load is the flexible one.
  eq->set_load(0, {64.7e3, 0.0, 0.0});
  eq->set_load(1, {64.7e3, 0.0, 0.0});
  Vec x(eq->dofs());
  eq->static_equilibrium(0.0, x);
  EXPECT_NEAR(eq->rail_motion(0, x, Vec::Zero(eq->dofs())).pose.z, 64.7e3 * c, 1e-9 * 64.7e3 * c);
}

// Issue 15 item 5: the wheel loads the rail head, h = 0.09453 m above the torsion centre, and the
// contact reads the head's y + h·φ. The equivalent track's static head deflection under a wheel's
// lateral force and torsion moment (head force F_y with its arm h, plus a vertical load's
// eccentricity) is the flexible track's, averaged over a sleeper and mid-span like its stiffness.
TEST(EquivalentTrack, StaticHeadDeflectionUnderALateralLoadEqualsTheFlexibleTracks) {
  const TrackParameters p;
  const TrackDiscretization d = window60();
  const std::vector<LoadPoint> pts{{Rail::left, 60.0}, {Rail::right, 60.0}};
  const double h = p.rail.torsion_centre_to_top;
  const double Q = 20e3, P = 64.7e3, e = 0.005;  // N, N, m: lateral force, wheel load, offset
  const PointLoad load{P, Q, h * Q + e * P};      // Mx about the torsion centre
  double head = 0.0, centre = 0.0, spread = 0.0;
  for (double eps : {0.0, 0.3}) {
    FlexibleTrackOptions o;
    o.initial_offset = eps;
    FlexibleTrack f(p, d, o);
    f.set_load_points(pts);
    for (int j = 0; j < 2; ++j) f.set_load(j, load);
    Vec x(f.dofs());
    f.static_equilibrium(0.0, x);
    const ttdyn::kinematics::Motion m = f.rail_motion(0, x, Vec::Zero(f.dofs()));
    head += 0.5 * (m.pose.y + h * m.pose.roll);
    spread += (eps == 0.0 ? -1.0 : 1.0) * (m.pose.y + h * m.pose.roll);
    // The old equivalent's view: a force at the torsion centre, read there.
    f.set_load(0, {0.0, 1.0, 0.0});
    f.set_load(1, {0.0, 1.0, 0.0});
    f.static_equilibrium(0.0, x);
    centre += 0.5 * f.rail_motion(0, x, Vec::Zero(f.dofs())).pose.y;
  }
  auto eq = make_track(TrackOption::equivalent, p, d);
  eq->set_load_points(pts);
  for (int j = 0; j < 2; ++j) eq->set_load(j, load);
  Vec x(eq->dofs());
  eq->static_equilibrium(0.0, x);
  const ttdyn::kinematics::Motion m = eq->rail_motion(0, x, Vec::Zero(eq->dofs()));
  const auto& E = static_cast<const EquivalentTrack&>(*eq);
  std::cout << "[equivalent] head deflection " << m.pose.y << " m (flexible " << head
            << " m, sleeper-passing spread " << spread << " m); head stiffness "
            << E.lateral_stiffness(0) << " N/m vs " << 1.0 / centre
            << " N/m at the torsion centre (ratio " << 1.0 / (centre * E.lateral_stiffness(0))
            << "), moment coupling " << E.lateral_moment_coupling(0) << " 1/m\n";
  // The same static solves (CG to 1e-12) and exact superposition: agreement to 1e-8.
  EXPECT_NEAR(m.pose.y, head, 1e-8 * std::abs(head));
  EXPECT_EQ(m.pose.roll, 0.0);  // roll is not a coordinate: the head displacement is all of y
  // The head is markedly softer than the torsion centre (issue: the old model was ≈ 1.5–2× stiff).
  EXPECT_GT(1.0 / (centre * E.lateral_stiffness(0)), 1.3);
  // Through the time-stepping interface the head settles at the same place.
  ttdyn::integrator::ZhaiExplicit integ(eq->dofs(), 1.4e-5);
  integ.initialize(*eq, 0.0, Vec::Zero(eq->dofs()), Vec::Zero(eq->dofs()));
  for (int i = 0; i < 50000; ++i) integ.step(*eq);  // 0.7 s ≫ the decay time 2m/c ≈ 0.014 s
  EXPECT_REL_NEAR(eq->rail_motion(0, integ.x(), integ.v()).pose.y, head, kSettledHead);
}

TEST(EquivalentTrack, StepsAsAnOscillatorThroughTheCommonInterface) {
  const TrackParameters p;
  auto eq = make_track(TrackOption::equivalent, p, window60());
  eq->set_load_points({{Rail::left, 60.0}});
  auto& e = static_cast<EquivalentTrack&>(*eq);
  eq->set_load(0, {10e3, 0.0, 0.0});
  eq->check_time_step(1.4e-5);
  ttdyn::integrator::ZhaiExplicit integ(eq->dofs(), 1.4e-5);
  integ.initialize(*eq, 0.0, Vec::Zero(eq->dofs()), Vec::Zero(eq->dofs()));
  // 0.7 s = 32 decay times 2m/c ≈ 0.0215 s: the transient is below e^{−32} ≈ 1e-14.
  for (int i = 0; i < 50000; ++i) integ.step(*eq);
  // Settles at F/k (to the integrator's rounding).
  EXPECT_REL_NEAR(eq->rail_motion(0, integ.x(), integ.v()).pose.z * e.vertical_stiffness(0), 10e3,
                  kSettledAtForceOverStiffness);
}

TEST(RigidTrack, HasNoCoordinatesAndDoesNotMove) {
  auto r = make_track(TrackOption::rigid, TrackParameters{}, window60());
  r->set_load_points({{Rail::left, 10.0}, {Rail::right, 10.0}});
  r->set_load(0, {1e5, 1e4, 0.0});
  EXPECT_EQ(r->dofs(), 0);
  EXPECT_EQ(r->load_point_count(), 2);
  const Vec none(0);
  EXPECT_EQ(r->rail_motion(0, none, none).pose.z, 0.0);
  EXPECT_NO_THROW(r->check_time_step(1e-3));
}

TEST(TrackOption, ParsesTheThreeNamesAndRejectsOthers) {
  EXPECT_EQ(parse_track_option("flexible"), TrackOption::flexible);
  EXPECT_EQ(parse_track_option("equivalent"), TrackOption::equivalent);
  EXPECT_EQ(parse_track_option("rigid"), TrackOption::rigid);
  EXPECT_THROW(parse_track_option("slab"), std::invalid_argument);
}

}  // namespace track_options_test
