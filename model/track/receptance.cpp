#include "model/track/receptance.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "model/track/flexible_track.hpp"
#include "model/track/track_stepper.hpp"

namespace ttdyn::track {

ReceptanceResult point_receptance(const TrackParameters& p, const TrackDiscretization& d,
                                  const ReceptanceOptions& o) {
  if (!(o.fmin > 0.0) || !(o.fmax > o.fmin) || !(o.df > 0.0))
    throw std::invalid_argument("receptance: need 0 < fmin < fmax and df > 0");
  if (!(o.duration > 10.0 * o.pulse_width) || !(o.pulse_width > 2.0 * o.dt))
    throw std::invalid_argument("receptance: duration must exceed the pulse, pulse must span steps");
  const double spacing = p.sleeper.spacing;
  const double xi = 0.5 * d.sleeper_count(p) * spacing;
  // Sleepers at ε + n·d: put one at ξ (on_sleeper) or ξ half way between two (midspan).
  double eps = std::fmod(xi, spacing);
  if (o.position == ReceptancePosition::midspan) eps = std::fmod(eps + 0.5 * spacing, spacing);
  FlexibleTrackOptions fo;
  fo.initial_offset = eps;
  FlexibleTrack t(p, d, fo);
  t.set_load_points({{Rail::left, xi}});
  ZhaiTrackStepper integ(t, o.dt);  // checks Δt against the stability limit
  integ.initialize(0.0, Vec::Zero(t.dofs()), Vec::Zero(t.dofs()));
  const long steps = std::lround(o.duration / o.dt);
  const bool vert = o.direction == ReceptanceDirection::vertical;
  auto force = [&](double time) {
    if (time > o.pulse_width) return 0.0;
    const double s = std::sin(M_PI * time / o.pulse_width);
    return o.pulse_force * s * s;
  };
  std::vector<double> xs(steps + 1), fs(steps + 1);
  xs[0] = 0.0;
  fs[0] = 0.0;
  double xmax = 0.0;
  for (long i = 1; i <= steps; ++i) {
    const double ti = i * o.dt;  // the load at t_{n+1} enters the accelerations of that step
    const double F = force(ti);
    t.set_load(0, vert ? PointLoad{F, 0.0, 0.0} : PointLoad{0.0, F, 0.0});
    integ.step();
    const kinematics::Motion m = t.rail_motion(0, integ.x(), integ.v());
    xs[i] = vert ? m.pose.z : m.pose.y;
    fs[i] = F;
    xmax = std::max(xmax, std::abs(xs[i]));
  }
  ReceptanceResult r;
  r.steps = steps;
  r.residual_ratio = std::abs(xs[steps]) / xmax;
  const long nf = std::lround((o.fmax - o.fmin) / o.df);
  for (long j = 0; j <= nf; ++j) {
    const double f = o.fmin + j * o.df;
    const std::complex<double> w(std::cos(-2.0 * M_PI * f * o.dt), std::sin(-2.0 * M_PI * f * o.dt));
    std::complex<double> X = 0.0, F = 0.0, e = 1.0;
    for (long i = 0; i <= steps; ++i) {
      if ((i & 255) == 0) e = std::polar(1.0, -2.0 * M_PI * f * i * o.dt);  // re-seed the rotation
      X += xs[i] * e;
      F += fs[i] * e;
      e *= w;
    }
    const std::complex<double> H = X / F;
    r.points.push_back({f, std::abs(H), std::arg(H)});
  }
  return r;
}

double receptance_peak(const ReceptanceResult& r, double f_lo, double f_hi) {
  double best = -1.0, fbest = 0.0;
  for (const auto& pt : r.points)
    if (pt.f_Hz >= f_lo && pt.f_Hz <= f_hi && pt.magnitude > best) best = pt.magnitude, fbest = pt.f_Hz;
  return fbest;
}

}  // namespace ttdyn::track
