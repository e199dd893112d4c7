// docs/model.md §10.6: a constant force moving over the rail alone (hinged ends, no supports) vs Frýba's
// series solution, integrated with the Zhai method as in a run.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/flexible_track.hpp"
#include "reference/analytic/fryba_moving_load.hpp"

namespace {

using namespace ttdyn::track;
namespace ref = ttdyn::reference;

double worst_relative_error(double speed_ratio) {
  TrackParameters p;
  TrackDiscretization d;
  d.window_length = 12.0;  // 20 spacings; a 12 m simply supported rail (c_cr = 86 m/s)
  d.modes_vertical = 40;
  d.modes_lateral = d.modes_torsion = 1;
  FlexibleTrackOptions o;
  o.supported = false;
  FlexibleTrack t(p, d, o);
  const double l = t.window().length();
  const double EI = p.rail.E * p.rail.I_vertical, mu = p.rail.rho * p.rail.A;
  const double w1 = (M_PI / l) * (M_PI / l) * std::sqrt(EI / mu);
  const double c = speed_ratio * w1 * l / M_PI;  // α = c/c_cr
  const double P = 64.7e3;
  t.set_load_points({{Rail::left, 0.0}});
  t.set_load(0, {P, 0.0, 0.0});
  const double dt = 2e-5;  // ω_max·dt ≈ 0.8 for the shear branch of k = 40
  t.check_time_step(dt);
  ttdyn::integrator::ZhaiExplicit integ(t.dofs(), dt);
  integ.initialize(t, 0.0, Vec::Zero(t.dofs()), Vec::Zero(t.dofs()));
  const long steps = static_cast<long>(std::floor(l / c / dt));
  double max_ref = 0.0, max_err = 0.0;
  const Vec v0 = Vec::Zero(t.dofs());
  for (long i = 1; i <= steps; ++i) {
    t.move_load_point(0, std::min(l, c * i * dt));  // load position at t_{n+1}
    integ.step(t);
    if (i % 50 == 0) {
      const double zm = t.rail_motion_at(Rail::left, 0.5 * l, integ.x(), v0).pose.z;
      const double zr = ref::fryba_deflection(P, c, EI, mu, l, 0.5 * l, integ.time());
      max_ref = std::max(max_ref, std::abs(zr));
      max_err = std::max(max_err, std::abs(zm - zr));
    }
  }
  std::cout << "[fryba] alpha = " << speed_ratio << ", c = " << c << " m/s: max mid-span "
            << max_ref * 1e3 << " mm, worst error " << max_err / max_ref * 100.0 << " %\n";
  return max_err / max_ref;
}

TEST(FrybaMovingLoad, MidSpanHistoryWithinOnePercent) {
  // Differences: Timoshenko shear and rotary inertia (12·EI/(κGA·l²) ≈ 1.7e-3 of the static
  // deflection for a 12 m span), the 40-mode truncation (Σ 1/k⁴ beyond 40: < 1e-6), and the
  // O(Δt²) integrator error.
  // The bound is 1 % of the largest mid-span deflection.
  EXPECT_LT(worst_relative_error(0.25), 0.01);
  EXPECT_LT(worst_relative_error(0.5), 0.01);
}

}  // namespace
