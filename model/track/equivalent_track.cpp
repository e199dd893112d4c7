#include "model/track/equivalent_track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::track {
namespace {

double series(std::initializer_list<double> v) {
  double s = 0.0;
  for (double x : v) s += 1.0 / x;
  return 1.0 / s;
}

}  // namespace

EquivalentTrack::EquivalentTrack(const TrackParameters& p, const TrackDiscretization& d)
    : p_(p), d_(d) {
  p_.validate();
  d_.validate(p_);
  mass_ = p_.rail.rho * p_.rail.A * p_.sleeper.spacing + 0.5 * p_.sleeper.mass;
  cz_ = series({p_.fastener.C_vertical, p_.ballast.C_sleeper, p_.ballast.C_subgrade});
  cy_ = series({p_.fastener.C_lateral, p_.sleeper.C_lateral_ballast});
}

void EquivalentTrack::set_load_points(const std::vector<LoadPoint>& points) {
  points_ = points;
  const std::size_t n = points.size();
  loads_.assign(n, PointLoad{});
  kz_.assign(n, 0.0);
  ky_.assign(n, 0.0);
  moment_coupling_.assign(n, 0.0);
  if (n == 0) return;
  const double L = d_.sleeper_count(p_) * p_.sleeper.spacing;
  for (const auto& pt : points)
    if (!(pt.xi > 0.0 && pt.xi < L))
      throw std::invalid_argument("track load point: xi must lie inside the window");
  // Compliances with sleepers at offset ε and ε + d/2 (ε from the first point: over a sleeper and
  // mid-span for it), averaged: the wheels see both once per spacing. Lateral: the wheel acts on
  // the rail head, h above the torsion centre, and the contact reads the head's lateral motion
  // y + h·φ (a point h above the centre moves by h·φ under a roll φ about +x). By superposition of
  // a unit lateral force at the torsion centre (F) and a unit torsion moment (M):
  //   head compliance to a head force  c_h  = (y_F + h·φ_F) + h·(y_M + h·φ_M)
  //   head compliance to a moment      c_hM = y_M + h·φ_M.
  const double h = p_.rail.torsion_centre_to_top;
  std::vector<double> cz(n, 0.0), ch(n, 0.0), chm(n, 0.0);
  const double d = p_.sleeper.spacing;
  for (double shift : {0.0, 0.5 * d}) {
    FlexibleTrackOptions o;
    o.initial_offset = std::fmod(std::fmod(points[0].xi, d) + shift, d);
    FlexibleTrack t(p_, d_, o);
    t.set_load_points(points);
    Vec x(t.dofs());
    const Vec v = Vec::Zero(t.dofs());
    auto solve = [&](const PointLoad& unit) {
      for (std::size_t j = 0; j < n; ++j) t.set_load(static_cast<int>(j), unit);
      t.static_equilibrium(0.0, x);
    };
    auto head_y = [&](std::size_t j) {
      const kinematics::Motion m = t.rail_motion(static_cast<int>(j), x, v);
      return m.pose.y + h * m.pose.roll;
    };
    solve({1.0, 0.0, 0.0});
    for (std::size_t j = 0; j < n; ++j)
      cz[j] += 0.5 * t.rail_motion(static_cast<int>(j), x, v).pose.z;
    solve({0.0, 1.0, 0.0});
    for (std::size_t j = 0; j < n; ++j) ch[j] += 0.5 * head_y(j);
    solve({0.0, 0.0, 1.0});
    for (std::size_t j = 0; j < n; ++j) {
      ch[j] += 0.5 * h * head_y(j);
      chm[j] += 0.5 * head_y(j);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    kz_[j] = 1.0 / cz[j];
    ky_[j] = 1.0 / ch[j];
    moment_coupling_[j] = chm[j] / ch[j];
  }
}

double EquivalentTrack::head_force(std::size_t j) const {
  const PointLoad& l = loads_[j];
  return l.Fy + moment_coupling_[j] * (l.Mx - p_.rail.torsion_centre_to_top * l.Fy);
}

kinematics::Motion EquivalentTrack::rail_motion(int j, const ConstVecRef& x,
                                               const ConstVecRef& v) const {
  kinematics::Motion m;
  m.pose.y = x[2 * j];
  m.pose.z = x[2 * j + 1];
  m.rate.y = v[2 * j];
  m.rate.z = v[2 * j + 1];
  return m;
}

void EquivalentTrack::accelerations(double, const ConstVecRef& x, const ConstVecRef& v, VecRef a) {
  for (std::size_t j = 0; j < points_.size(); ++j) {
    a[2 * j] = (head_force(j) - ky_[j] * x[2 * j] - cy_ * v[2 * j]) / mass_;
    a[2 * j + 1] = (loads_[j].Fz - kz_[j] * x[2 * j + 1] - cz_ * v[2 * j + 1]) / mass_;
  }
}

Eigen::Matrix3d EquivalentTrack::point_inverse_mass(int j, int l) const {
  const double beta = moment_coupling_[j], h = p_.rail.torsion_centre_to_top;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (j != l) return m;
  m(0, 0) = (1.0 - beta * h) / mass_;  // head_force() per unit F_y
  m(0, 2) = beta / mass_;              // … per unit M_x
  m(1, 1) = 1.0 / mass_;
  return m;
}

double EquivalentTrack::highest_omega() const {
  double k = 0.0;
  for (std::size_t j = 0; j < points_.size(); ++j) k = std::max({k, kz_[j], ky_[j]});
  return std::sqrt(k / mass_);
}

double EquivalentTrack::highest_mode_damping_ratio() const {
  double z = 0.0;
  for (std::size_t j = 0; j < points_.size(); ++j)
    z = std::max({z, cz_ / (2.0 * std::sqrt(kz_[j] * mass_)), cy_ / (2.0 * std::sqrt(ky_[j] * mass_))});
  return z;
}

StaticSolveReport EquivalentTrack::static_equilibrium(double, VecRef x) {
  for (std::size_t j = 0; j < points_.size(); ++j) {
    x[2 * j] = head_force(j) / ky_[j];
    x[2 * j + 1] = loads_[j].Fz / kz_[j];
  }
  return {1, 0.0};
}

TrackOption parse_track_option(const std::string& text, const std::string& key) {
  if (text == "flexible") return TrackOption::flexible;
  if (text == "equivalent") return TrackOption::equivalent;
  if (text == "rigid") return TrackOption::rigid;
  throw std::invalid_argument(key + ": expected flexible, equivalent or rigid, got '" + text + "'");
}

std::unique_ptr<TrackModel> make_track(TrackOption option, const TrackParameters& p,
                                       const TrackDiscretization& d,
                                       const FlexibleTrackOptions& flex) {
  switch (option) {
    case TrackOption::flexible: return std::make_unique<FlexibleTrack>(p, d, flex);
    case TrackOption::equivalent: return std::make_unique<EquivalentTrack>(p, d);
    case TrackOption::rigid: return std::make_unique<RigidTrack>();
  }
  throw std::invalid_argument("track option: unknown");
}

}  // namespace ttdyn::track
