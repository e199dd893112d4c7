#include "tools/harness/params/critical_speed.hpp"

#include <cmath>

namespace ttdyn::harness {

double beam_on_foundation_critical_speed(double EI, double k, double m) {
  return std::pow(4.0 * EI * k / (m * m), 0.25);
}

namespace {

double in_series(double a, double b) { return 1.0 / (1.0 / a + 1.0 / b); }

}  // namespace

CriticalSpeed track_critical_speed(const track::TrackParameters& p) {
  const double d = p.sleeper.spacing;
  const double rail_mass = p.rail.rho * p.rail.A;       // kg/m
  const double half_sleeper = 0.5 * p.sleeper.mass / d;  // kg/m, per rail
  // Vertical: one ballast block per rail seat (two per sleeper).
  CriticalSpeed v;
  v.direction = "vertical";
  v.bending_stiffness = p.rail.E * p.rail.I_vertical;
  v.foundation =
      in_series(in_series(p.fastener.K_vertical, p.ballast.K_sleeper), p.ballast.K_subgrade) / d;
  v.mass = rail_mass + half_sleeper + p.ballast.block_mass / d;
  v.speed = beam_on_foundation_critical_speed(v.bending_stiffness, v.foundation, v.mass);
  // Lateral: the sleeper's ballast spring K_by is shared by the two rails.
  CriticalSpeed l;
  l.direction = "lateral";
  l.bending_stiffness = p.rail.E * p.rail.I_lateral;
  l.foundation = in_series(p.fastener.K_lateral, 0.5 * p.sleeper.K_lateral_ballast) / d;
  l.mass = rail_mass + half_sleeper;
  l.speed = beam_on_foundation_critical_speed(l.bending_stiffness, l.foundation, l.mass);
  return l.speed < v.speed ? l : v;
}

}  // namespace ttdyn::harness
