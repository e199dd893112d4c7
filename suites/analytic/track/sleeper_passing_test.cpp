// docs/model.md §6, §10.5: a steady load in the moving window sees the sleepers pass at v/d; once the
// start transient has decayed the rail deflection under the load is periodic with period d/v.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/flexible_track.hpp"

namespace {

using namespace ttdyn::track;

TEST(SleeperPassing, SteadyLoadGivesPeriodicResponseAtSleeperPassingFrequency) {
  TrackParameters p;
  TrackDiscretization d;
  d.window_length = 60.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = 143;  // 1000 modes per 420 m
  FlexibleTrackOptions o;
  o.speed = 300.0 / 3.6;
  FlexibleTrack t(p, d, o);
  t.set_load_points({{Rail::left, 40.0}, {Rail::right, 40.0}});
  t.set_load(0, {64.7e3, 0.0, 0.0});
  t.set_load(1, {64.7e3, 0.0, 0.0});
  const double dt = 1.4e-5;
  t.check_time_step(dt);
  Vec x0(t.dofs());
  t.static_equilibrium(0.0, x0);
  ttdyn::integrator::ZhaiExplicit integ(t.dofs(), dt);
  integ.initialize(t, 0.0, x0, Vec::Zero(t.dofs()));
  const double T = p.sleeper.spacing / o.speed;  // 7.2 ms
  // Run-in 0.15 s (12.5 m, ≈ 20 sleepers), then record 8 periods.
  const long run_in = std::lround(0.15 / dt);
  const long record = std::lround(8 * T / dt);
  std::vector<double> z;
  z.reserve(record);
  for (long i = 0; i < run_in + record; ++i) {
    integ.step(t);
    t.after_step(integ.time(), integ.x_mut(), integ.v_mut());
    if (i >= run_in) z.push_back(t.rail_motion(0, integ.x(), integ.v()).pose.z);
  }
  double zmin = 1e9, zmax = -1e9;
  for (double v : z) zmin = std::min(zmin, v), zmax = std::max(zmax, v);
  const double p2p = zmax - zmin;
  // Periodicity: z(t + T) vs z(t). T is not a whole number of steps, so interpolate linearly.
  const double shift = T / dt;
  double worst = 0.0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(shift) + 1 < z.size(); ++i) {
    const double s = i + shift;
    const auto j = static_cast<std::size_t>(s);
    const double zs = z[j] + (s - j) * (z[j + 1] - z[j]);
    worst = std::max(worst, std::abs(zs - z[i]));
  }
  // Dominant frequency by a DFT scan over 20–1000 Hz of the mean-removed record.
  double mean = 0.0;
  for (double v : z) mean += v;
  mean /= z.size();
  double best_f = 0.0, best_a = 0.0;
  for (double f = 20.0; f <= 1000.0; f += 0.5) {
    std::complex<double> acc = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i)
      acc += (z[i] - mean) * std::exp(std::complex<double>(0.0, -2.0 * M_PI * f * i * dt));
    if (std::abs(acc) > best_a) best_a = std::abs(acc), best_f = f;
  }
  std::cout << "[sleeper-passing] mean deflection " << mean * 1e3 << " mm, peak-to-peak "
            << p2p * 1e6 << " um, periodicity error " << worst / p2p * 100 << " % of p-p, "
            << "dominant " << best_f << " Hz (v/d = " << 1.0 / T << " Hz)\n";
  EXPECT_GT(p2p, 1e-3 * mean);             // the discrete supports are felt
  EXPECT_LT(worst, 0.05 * p2p);            // periodic to 5 % of its own variation
  EXPECT_NEAR(best_f, 1.0 / T, 1.0 / (8 * T));  // within the record's frequency resolution
}

}  // namespace
