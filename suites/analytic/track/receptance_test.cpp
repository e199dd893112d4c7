// docs/model.md §10.5: the track's point receptance from a time-domain simulation shows the
// pinned–pinned resonance near the Timoshenko frequency of one sleeper span, and the full-track
// resonance below it.
#include <gtest/gtest.h>

#include <iostream>

#include "model/track/receptance.hpp"
#include "reference/analytic/pinned_pinned_frequency.hpp"

namespace {

using namespace ttdyn::track;
namespace ref = ttdyn::reference;

TEST(Receptance, VerticalMidspanPeakNearPinnedPinnedFrequency) {
  TrackParameters p;
  TrackDiscretization d;
  d.window_length = 60.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = 200;  // M = 2N: between-sleeper bending
  ReceptanceOptions o;
  o.fmin = 20.0;
  o.fmax = 1600.0;
  o.df = 2.0;
  o.duration = 0.4;
  const ReceptanceResult mid = point_receptance(p, d, o);
  o.position = ReceptancePosition::on_sleeper;
  const ReceptanceResult over = point_receptance(p, d, o);
  const double fpp = ref::pinned_pinned_frequency_hz(p.rail.E, p.rail.G, p.rail.rho, p.rail.A,
                                                     p.rail.I_vertical, p.rail.kappa_vertical,
                                                     p.sleeper.spacing);
  const double peak = receptance_peak(mid, 900.0, 1500.0);
  const double track = receptance_peak(mid, 30.0, 400.0);
  auto mag_at = [](const ReceptanceResult& r, double f) {
    for (const auto& pt : r.points)
      if (pt.f_Hz >= f) return pt.magnitude;
    return 0.0;
  };
  std::cout << "[receptance] pinned-pinned (Timoshenko, 0.6 m) " << fpp << " Hz; mid-span peak "
            << peak << " Hz, |H| " << mag_at(mid, peak) << " m/N; on sleeper at that f "
            << mag_at(over, peak) << " m/N; full-track resonance " << track << " Hz, |H| "
            << mag_at(mid, track) << " m/N; decay residual " << mid.residual_ratio << "\n";
  // The record has decayed (otherwise the transform is truncated).
  EXPECT_LT(mid.residual_ratio, 1e-3);
  // The pinned–pinned peak sits at or slightly above the free-span frequency (the pads add
  // stiffness at the nodes): accept −3 % … +12 %.
  EXPECT_GT(peak, 0.97 * fpp);
  EXPECT_LT(peak, 1.12 * fpp);
  // At the pinned–pinned frequency the rail is far more compliant mid-span than over a sleeper.
  EXPECT_GT(mag_at(mid, peak), 3.0 * mag_at(over, peak));
  // The full-track resonance (rail + sleeper mass on pad/ballast) lies in 50–300 Hz.
  EXPECT_GT(track, 50.0);
  EXPECT_LT(track, 300.0);
}

}  // namespace

namespace {

TEST(Receptance, LateralMidspanPeakNearPinnedPinnedFrequency) {
  TrackParameters p;
  TrackDiscretization d;
  d.window_length = 60.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = 200;
  ReceptanceOptions o;
  o.direction = ReceptanceDirection::lateral;
  o.fmin = 20.0;
  o.fmax = 900.0;
  o.df = 1.0;
  o.duration = 0.4;
  const ReceptanceResult mid = point_receptance(p, d, o);
  const double fpp = ref::pinned_pinned_frequency_hz(p.rail.E, p.rail.G, p.rail.rho, p.rail.A,
                                                     p.rail.I_lateral, p.rail.kappa_lateral,
                                                     p.sleeper.spacing);
  const double peak = receptance_peak(mid, 400.0, 800.0);
  std::cout << "[receptance] lateral: pinned-pinned " << fpp << " Hz, mid-span peak " << peak
            << " Hz, full-track resonance " << receptance_peak(mid, 20.0, 300.0) << " Hz\n";
  // Same band as vertical: the lateral pad (at the foot, coupled to roll) barely shifts it.
  EXPECT_GT(peak, 0.97 * fpp);
  EXPECT_LT(peak, 1.12 * fpp);
}

}  // namespace
