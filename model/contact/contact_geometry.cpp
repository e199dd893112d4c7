#include "model/contact/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ttdyn::contact {
namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}

struct WheelRailGeometry::PoseCache {
  double cpsi, spsi, cphi, sphi;  // wheelset yaw / roll
  double cy, cz;                  // axle centre, side-local
  double r0, y_ax0;               // nominal radius, axle coordinate of the wheel profile origin
  double rail_y0, rail_z0;        // displaced rail profile origin
  double cr, sr;                  // rail roll
  double tz;                      // torsion centre depth in the rail frame
  double rail_roll;
  // Coarse pass (see trace() for the full form). With σ = sign(cos ψ) and
  // K = √(cos²ψ + sin²ψ·sin²φ), the trace-line equation of a point with tangent (t_y, t_z) has
  // √(A² + B²) = |t_y|·K, u = g·t_z/t_y, sin θ = u·a − v·b, cos θ = v·a + u·b (v = √(1 − u²)),
  // a = |cos ψ|/K, b = σ·sin ψ·sin φ/K, g = −σ·sin ψ·cos φ/K; the wheel point (p_x, p_y, p_z) then
  // maps to the rail frame by one affine map (wheelset rotation and centre, rail translation and
  // roll about the torsion centre, composed).
  double kp, a, b, g;
  double ry0, ryx, ryy, ryz;  // rail_y = ry0 + ryx·p_x + ryy·p_y + ryz·p_z
  double rz0, rzx, rzy, rzz;  // rail_z = rz0 + rzx·p_x + rzy·p_y + rzz·p_z
};

Profile rotated_profile(const Profile& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<ProfilePoint> pts = p.points();
  for (auto& q : pts) q = {c * q.y - s * q.z, s * q.y + c * q.z};
  return Profile(std::move(pts), p.name());
}

WheelRailGeometry::WheelRailGeometry(const Profile& wheel, const Profile& rail,
                                     const Mounting& mounting, Side side,
                                     const GeometrySearchOptions& options)
    : wheel_(wheel),
      // A rail head turned toward the track centre is a negative roll in the side-local frame.
      rail_(mounting.rail_inclination == 0.0 ? rail
                                             : rotated_profile(rail, -mounting.rail_inclination)),
      mounting_(mounting),
      side_(side) {
  mounting_.validate();
  wheel_samples_ = SampledProfile::from(wheel_, options.wheel_sample_spacing);
  rail_samples_ = SampledProfile::from(rail_, options.rail_sample_spacing);
  // The rail lookup by y needs y non-decreasing along the samples; a spline overshoot on a
  // near-vertical face can break that by ~1e-12 m, so enforce it (it only affects the coarse pass).
  for (std::size_t i = 1; i < rail_samples_.samples.size(); ++i)
    rail_samples_.samples[i].y = std::max(rail_samples_.samples[i].y, rail_samples_.samples[i - 1].y);

  // Gauge point: the innermost rail point within gauge_height below the rail top. Where the profile
  // first enters that band (coming up the gauge face) the crossing is found on the spline by
  // bisection, so the result does not depend on the sampling.
  const double z_top = rail_.z_min(), band = z_top + mounting_.gauge_height;
  double y_gauge = inf;
  const auto& rs = rail_samples_.samples;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (rs[i].z > band) continue;
    y_gauge = std::min(y_gauge, rs[i].y);
    if (i > 0 && rs[i - 1].z > band) {
      double lo = rs[i - 1].s, hi = rs[i].s;  // z(lo) > band >= z(hi)
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rail_.at(mid).z > band ? lo : hi) = mid;
      }
      y_gauge = std::min(y_gauge, rail_.at(hi).y);
    }
  }
  rail_origin_y_ = 0.5 * mounting_.gauge - y_gauge;
  wheel_origin_y_ = 0.5 * mounting_.flange_back_distance - mounting_.flange_back_position;
  torsion_centre_z_ = z_top + mounting_.torsion_centre_depth;

  // Pose-independent constants of the coarse pass.
  coarse_wheel_.reserve(wheel_samples_.samples.size());
  for (const ProfileSample& w : wheel_samples_.samples)
    coarse_wheel_.push_back({wheel_origin_y_ + w.y, mounting_.nominal_radius + w.z, std::abs(w.ty),
                             w.ty != 0.0 ? w.tz / w.ty : 0.0});
  coarse_axle_y_rises_ = true;
  for (std::size_t i = 0; i < coarse_wheel_.size(); ++i) {
    coarse_max_radius_ = std::max(coarse_max_radius_, coarse_wheel_[i].radius);
    if (i > 0 && coarse_wheel_[i].axle_y < coarse_wheel_[i - 1].axle_y) coarse_axle_y_rises_ = false;
  }
  rail_slope_.assign(rs.size(), 0.0);
  for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
    const double dy = rs[i + 1].y - rs[i].y;
    if (dy > 0.0) rail_slope_[i] = (rs[i + 1].z - rs[i].z) / dy;
  }
}

LocalPose WheelRailGeometry::to_local(const WheelsetPose& ws, const RailPose& rail) const {
  if (side_ == Side::right) return {ws, rail};
  // Mirror y → −y: lateral displacements, roll and yaw change sign; vertical ones do not.
  return {{-ws.y, ws.z, -ws.roll, -ws.yaw}, {-rail.y, rail.z, -rail.roll}};
}

WheelRailGeometry::PoseCache WheelRailGeometry::make_cache(const LocalPose& pose) const {
  PoseCache c;
  c.cpsi = std::cos(pose.wheelset.yaw);
  c.spsi = std::sin(pose.wheelset.yaw);
  c.cphi = std::cos(pose.wheelset.roll);
  c.sphi = std::sin(pose.wheelset.roll);
  c.r0 = mounting_.nominal_radius;
  c.cy = pose.wheelset.y;
  c.cz = pose.wheelset.z - c.r0;
  c.y_ax0 = wheel_origin_y_;
  c.rail_y0 = rail_origin_y_ + pose.rail.y;
  c.rail_z0 = pose.rail.z;
  c.cr = std::cos(pose.rail.roll);
  c.sr = std::sin(pose.rail.roll);
  c.tz = torsion_centre_z_;
  c.rail_roll = pose.rail.roll;
  const double sigma = c.cpsi < 0.0 ? -1.0 : 1.0;
  c.kp = std::sqrt(c.cpsi * c.cpsi + c.spsi * c.spsi * c.sphi * c.sphi);
  c.a = std::abs(c.cpsi) / c.kp;
  c.b = sigma * c.spsi * c.sphi / c.kp;
  c.g = -sigma * c.spsi * c.cphi / c.kp;
  // Track position P = (cy, cz) + R(ψ)R(φ)·p (rows y, z of trace()), then
  // rail_y = cr·(P_y − y0) + sr·(P_z − z0 − tz), rail_z = −sr·(P_y − y0) + cr·(P_z − z0 − tz) + tz.
  const double dy0 = c.cy - c.rail_y0, dz0 = c.cz - c.rail_z0 - c.tz;
  const double py_x = c.spsi, py_y = c.cpsi * c.cphi, py_z = -c.cpsi * c.sphi;
  const double pz_y = c.sphi, pz_z = c.cphi;
  c.ry0 = c.cr * dy0 + c.sr * dz0;
  c.ryx = c.cr * py_x;
  c.ryy = c.cr * py_y + c.sr * pz_y;
  c.ryz = c.cr * py_z + c.sr * pz_z;
  c.rz0 = -c.sr * dy0 + c.cr * dz0 + c.tz;
  c.rzx = -c.sr * py_x;
  c.rzy = -c.sr * py_y + c.cr * pz_y;
  c.rzz = -c.sr * py_z + c.cr * pz_z;
  return c;
}

WheelRailGeometry::Eval WheelRailGeometry::trace(const PoseCache& c, double y_p, double z_p,
                                                 double ty, double tz) const {
  Eval e;
  // Outward wheel normal at circle angle θ (θ = 0 at the bottom), wheelset frame:
  //   n = (ty·sinθ, −tz, ty·cosθ)  for the unit profile tangent (ty, tz).
  // Trace line: the x component of R(ψ)R(φ)·n vanishes ⇔ A sinθ + B cosθ = C.
  double A = c.cpsi * ty, B = c.spsi * c.sphi * ty, C = -c.spsi * c.cphi * tz;
  if (A < 0.0) {  // same equation; keeps the root near θ = 0 (the bottom of the wheel)
    A = -A;
    B = -B;
    C = -C;
  }
  const double rn = std::sqrt(A * A + B * B);
  if (!(rn > 1e-12)) return e;
  const double u = C / rn;
  if (std::abs(u) >= 1.0) return e;  // no point of this circle faces the rail (vertical face, yawed)
  const double v = std::sqrt(1.0 - u * u);
  const double sin_t = (u * A - v * B) / rn, cos_t = (v * A + u * B) / rn;
  const double r = c.r0 + z_p;
  const double px = r * sin_t, py = c.y_ax0 + y_p, pz = r * cos_t;
  // Track (side-local) position: C + Rz(ψ)·Rx(φ)·p.
  e.px = c.cpsi * px - c.spsi * c.cphi * py + c.spsi * c.sphi * pz;
  e.py = c.cy + c.spsi * px + c.cpsi * c.cphi * py - c.cpsi * c.sphi * pz;
  e.pz = c.cz + c.sphi * py + c.cphi * pz;
  // Into the rail cross-section frame: undo the rail's translation and its roll about the torsion
  // centre.
  const double qy = e.py - c.rail_y0, qz = e.pz - c.rail_z0 - c.tz;
  e.rail_y = c.cr * qy + c.sr * qz;
  e.rail_z = -c.sr * qy + c.cr * qz + c.tz;
  e.ok = true;
  return e;
}

double WheelRailGeometry::rail_z_linear(double y, std::size_t& hint) const {
  const auto& s = rail_samples_.samples;
  if (y < s.front().y || y > s.back().y) return inf;
  std::size_t i = std::min(hint, s.size() - 2);
  while (i + 2 < s.size() && y > s[i + 1].y) ++i;
  while (i > 0 && y < s[i].y) --i;
  hint = i;
  if (!(s[i + 1].y > s[i].y)) return std::min(s[i].z, s[i + 1].z);
  return s[i].z + (y - s[i].y) * rail_slope_[i];
}

ProfileSample WheelRailGeometry::rail_at_y(double y, Hints& hints, Detail detail) const {
  const auto& s = rail_samples_.samples;
  // Bracketing samples by y — the last sample with s[i].y <= y (0 if none), at most size − 2, as an
  // upper_bound would give — walked from the previous call's bracket; then the spline root
  // y(s) = y inside them (safeguarded Newton).
  std::size_t i = std::min(hints.rail_sample, s.size() - 1);
  while (i + 1 < s.size() && s[i + 1].y <= y) ++i;
  while (i > 0 && s[i].y > y) --i;
  hints.rail_sample = i;
  i = std::min(i, s.size() - 2);
  double lo = s[i].s, hi = s[i + 1].s;
  const double dy = s[i + 1].y - s[i].y;
  double x = dy > 0.0 ? lo + (hi - lo) * std::clamp((y - s[i].y) / dy, 0.0, 1.0) : 0.5 * (lo + hi);
  // The Newton steps use y and t_y only, which both details give identically.
  auto at = [&](double arc) {
    return detail == Detail::curvature ? rail_.at(arc, hints.rail_knot)
                                       : rail_.tangent_at(arc, hints.rail_knot);
  };
  ProfileSample e = at(x);
  for (int k = 0; k < 30; ++k) {
    const double f = e.y - y;
    if (std::abs(f) < 1e-14) break;
    if (f < 0.0) lo = x;
    else hi = x;
    double next = e.ty > 1e-12 ? x - f / e.ty : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo < 1e-15) break;
    x = next;
    e = at(x);
  }
  return e;
}

WheelRailGeometry::TracedPoint WheelRailGeometry::traced_point(const PoseCache& c, double s,
                                                               Hints& hints, Detail detail) const {
  TracedPoint p;
  p.wheel = detail == Detail::curvature ? wheel_.at(s, hints.wheel)
                                        : wheel_.tangent_at(s, hints.wheel);
  p.trace = trace(c, p.wheel.y, p.wheel.z, p.wheel.ty, p.wheel.tz);
  const auto& rs = rail_samples_.samples;
  if (!p.trace.ok || p.trace.rail_y < rs.front().y || p.trace.rail_y > rs.back().y) {
    p.separation = inf;
    return p;
  }
  p.rail = rail_at_y(p.trace.rail_y, hints, detail);
  p.separation = p.rail.z - p.trace.rail_z;
  return p;
}

double WheelRailGeometry::refined_separation(const PoseCache& c, double s, double& rail_s,
                                             Hints& hints) const {
  const TracedPoint p = traced_point(c, s, hints, Detail::tangent);
  if (std::isfinite(p.separation)) rail_s = p.rail.s;
  return p.separation;
}

double WheelRailGeometry::separation_at(const LocalPose& pose, double wheel_s) const {
  double rail_s = 0.0;
  Hints hints;
  return refined_separation(make_cache(pose), wheel_s, rail_s, hints);
}

ContactPoint WheelRailGeometry::point_at(const LocalPose& pose, double wheel_s) const {
  const PoseCache c = make_cache(pose);
  Hints hints;
  double rail_s = 0.0;
  const double sep = refined_separation(c, wheel_s, rail_s, hints);
  return describe(c, wheel_s, sep, hints);
}

std::array<double, 2> WheelRailGeometry::col_between(const LocalPose& pose, double s_a,
                                                     double s_b) const {
  const PoseCache c = make_cache(pose);
  Hints hints;
  double rail_s = 0.0;
  auto f = [&](double s) {
    const double v = refined_separation(c, s, rail_s, hints);
    return std::isfinite(v) ? v : 1.0;  // off the rail: surely a gap
  };
  constexpr double invphi = 0.6180339887498949;
  double a = s_a, b = s_b;
  double x1 = b - invphi * (b - a), x2 = a + invphi * (b - a), f1 = f(x1), f2 = f(x2);
  while (b - a > 1e-9) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - invphi * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + invphi * (b - a), f2 = f(x2);
    }
  }
  const double s = 0.5 * (a + b);
  return {s, f(s)};
}

bool WheelRailGeometry::sample_region(const LocalPose& pose, double s0,
                                      std::span<RegionStrip> strips,
                                      std::array<double, 2>& region,
                                      std::array<double, 2> bounds) const {
  const PoseCache c = make_cache(pose);
  Hints hints;
  double rail_s = 0.0;
  auto refined = [&](double s) { return refined_separation(c, s, rail_s, hints); };
  const double f0 = refined(s0);
  if (!(f0 < 0.0) || strips.empty()) return false;
  const std::size_t n_samples = wheel_samples_.samples.size();
  const double step = wheel_.length() / static_cast<double>(n_samples - 1);
  const double lo = std::max(0.0, bounds[0]), hi = std::min(wheel_.length(), bounds[1]);
  // Out to the first point that does not penetrate (or the bound) on either side.
  auto edge = [&](double direction) {
    // The coarse pass's samples first (a few ns each, rail linear between its 0.2 mm samples):
    // the last sample strictly inside the bounds that still penetrates.
    double s_in = s0;
    std::size_t hint = 0;
    const double k0 = direction > 0.0 ? std::floor(s0 / step) + 1.0 : std::ceil(s0 / step) - 1.0;
    for (double k = k0; k >= 0.0 && k < static_cast<double>(n_samples); k += direction) {
      const double s = k * step;
      if (!(s > lo && s < hi)) break;
      if (!(coarse_separation(c, static_cast<std::size_t>(k), hint) < 0.0)) break;
      s_in = s;
    }
    // On the splines: s_in must penetrate there too (coarse and refined Δz differ by ~10 nm),
    // else start again from s0; then step on at the coarse spacing (usually once) to a point that
    // does not penetrate.
    double f_in = refined(s_in);
    if (!(f_in < 0.0)) s_in = s0, f_in = f0;
    for (;;) {
      const double s = std::clamp(s_in + direction * step, lo, hi);
      if (s == s_in) return s_in;  // the profile or the bound ends inside the region
      const double f = refined(s);
      if (!(f < 0.0)) return region_edge(c, s_in, f_in, s, f, hints);
      s_in = s, f_in = f;
    }
  };
  region = {edge(-1.0), edge(1.0)};
  const double h = (region[1] - region[0]) / static_cast<double>(strips.size());
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const double s = region[0] + (static_cast<double>(i) + 0.5) * h;
    const TracedPoint p = traced_point(c, s, hints, Detail::tangent);
    RegionStrip& strip = strips[i];
    strip = RegionStrip{};
    strip.wheel_s = s;
    if (!std::isfinite(p.separation)) continue;  // off the rail: no overlap (Δz = 0 there)
    // describe()'s angles from the unit tangents: δ_rail = −atan2(t_z, t_y) of the rail, and the
    // track-frame δ = δ_rail − φ_r by the angle difference.
    strip.separation = p.separation;
    const double cos_rail = p.rail.ty, sin_rail = -p.rail.tz;
    strip.cos_angle_rail = cos_rail;
    strip.cos_angle = cos_rail * c.cr + sin_rail * c.sr;
    strip.sin_angle = sin_rail * c.cr - cos_rail * c.sr;
    strip.rolling_curvature = p.wheel.ty / (c.r0 + p.wheel.z);
  }
  return true;
}

// Δz = 0 between s_in (inside) and s_out, by the Illinois variant of regula falsi (Dowell &
// Jarratt, BIT 11 (1971) 168–174: superlinear, and the bracket is kept), to a bracket of 3e-11 m or
// |Δz| < 1e-15 m; a step that does not shrink the bracket by half falls back to bisection. Off the
// rail (Δz = +inf) the outside point is the edge, as the walk found it.
double WheelRailGeometry::region_edge(const PoseCache& c, double s_in, double f_in, double s_out,
                                      double f_out, Hints& hints) const {
  if (!std::isfinite(f_out)) return s_out;
  double rail_s = 0.0;
  double a = s_in, fa = f_in, b = s_out, fb = f_out;  // fa < 0 ≤ fb
  int stuck = 0;                                     // which end stayed twice: −1 a, +1 b
  for (int it = 0; it < 60 && std::abs(b - a) > 3e-11; ++it) {
    const double width = std::abs(b - a);
    double m = fb > fa ? a - fa * (b - a) / (fb - fa) : 0.5 * (a + b);
    if (!(std::min(a, b) < m && m < std::max(a, b))) m = 0.5 * (a + b);
    double fm = refined_separation(c, m, rail_s, hints);
    if (!std::isfinite(fm)) fm = 1.0;  // off the rail inside the bracket: outside
    if (std::abs(fm) < 1e-15) return m;
    if (fm < 0.0) {
      a = m, fa = fm;
      if (stuck == 1) fb *= 0.5;  // Illinois: halve the end that stayed
      stuck = 1;
    } else {
      b = m, fb = fm;
      if (stuck == -1) fa *= 0.5;
      stuck = -1;
    }
    if (std::abs(b - a) > 0.5 * width) {  // slow: one bisection step
      const double mid = 0.5 * (a + b);
      double fmid = refined_separation(c, mid, rail_s, hints);
      if (!std::isfinite(fmid)) fmid = 1.0;
      (fmid < 0.0 ? a : b) = mid;
      (fmid < 0.0 ? fa : fb) = fmid;
      stuck = 0;
    }
  }
  return 0.5 * (a + b);
}

double WheelRailGeometry::coarse_separation(const PoseCache& c, std::size_t i,
                                            std::size_t& hint) const {
  // trace() on the prepared constants (PoseCache): the same point up to round-off.
  // A point's rail-frame y differs from ry0 + ryy·p_y by at most (|ryx| + |ryz|)·radius
  // (|sin θ|, |cos θ| ≤ 1): points surely beyond the rail's lateral extent are not over the rail
  // (separation +inf, as rail_z_linear would return) and skip the trace. The 1e-9 m margin covers
  // the rounding of the bound.
  const double rail_y_lo = rail_samples_.samples.front().y - 1e-9;
  const double rail_y_hi = rail_samples_.samples.back().y + 1e-9;
  const double lean = std::abs(c.ryx) + std::abs(c.ryz);
  const CoarseSample& w = coarse_wheel_[i];
  const double centre_y = c.ry0 + c.ryy * w.axle_y, reach = lean * w.radius;
  const bool over_rail = centre_y + reach >= rail_y_lo && centre_y - reach <= rail_y_hi;
  const double u = c.g * w.slope;
  if (!over_rail || !(w.abs_ty * c.kp > 1e-12) || !(std::abs(u) < 1.0)) return inf;
  const double v = std::sqrt(1.0 - u * u);
  const double px = w.radius * (u * c.a - v * c.b), pz = w.radius * (v * c.a + u * c.b);
  const double rail_y = c.ry0 + c.ryx * px + c.ryy * w.axle_y + c.ryz * pz;
  const double rail_z = c.rz0 + c.rzx * px + c.rzy * w.axle_y + c.rzz * pz;
  return rail_z_linear(rail_y, hint) - rail_z;
}

void WheelRailGeometry::evaluate_local(const LocalPose& pose, ContactGeometry& out) const {
  const PoseCache c = make_cache(pose);
  CoarseMinima best{};
  const std::size_t n_best = coarse_minima(c, best);
  out = ContactGeometry{};
  if (n_best == 0) return;

  const double h0 = wheel_.length() / static_cast<double>(wheel_samples_.samples.size() - 1);
  std::array<ContactPoint, ContactGeometry::max_candidates> refined{};
  std::size_t n_ref = 0;
  Hints hints;
  for (std::size_t k = 0; k < n_best; ++k) {
    Minimum m{wheel_samples_.samples[best[k].index].s, 0.0, 0.0};
    double h = h0;
    m.separation = refined_separation(c, m.wheel_s, m.rail_s, hints);
    // Far candidates (more than 1 mm above the deepest one) cannot touch in this step: skip them.
    if (best[k].value > best[0].value + 1e-3) break;
    bracket_minimum(c, m, h, hints);
    polish_minimum(c, m, h, hints);
    if (!std::isfinite(m.separation)) continue;
    bool duplicate = false;
    for (std::size_t j = 0; j < n_ref; ++j) {
      if (std::abs(refined[j].wheel_s - m.wheel_s) < 1e-7) {
        duplicate = true;
        if (m.separation < refined[j].separation)
          refined[j].separation = m.separation, refined[j].wheel_s = m.wheel_s,
          refined[j].rail_s = m.rail_s;
      }
    }
    if (duplicate) continue;
    refined[n_ref].separation = m.separation;
    refined[n_ref].wheel_s = m.wheel_s;
    refined[n_ref].rail_s = m.rail_s;
    ++n_ref;
  }
  if (n_ref == 0) return;
  for (std::size_t k = 1; k < n_ref; ++k)  // insertion sort of at most 4 entries, deepest first
    for (std::size_t j = k; j > 0 && refined[j].separation < refined[j - 1].separation; --j)
      std::swap(refined[j], refined[j - 1]);
  out.found = true;
  for (std::size_t k = 0; k < n_ref; ++k) {
    // The rail point under the minimum is the one its last Δz evaluation solved for (rail_s): the
    // spline there, now with its curvature, is what rail_at_y would find again.
    const ProfileSample w = wheel_.at(refined[k].wheel_s, hints.wheel);
    const Eval t = trace(c, w.y, w.z, w.ty, w.tz);
    const ProfileSample r = rail_.at(refined[k].rail_s, hints.rail_knot);
    out.candidates[k] = describe(c, refined[k].wheel_s, refined[k].separation, w, t, r);
  }
  out.candidate_count = n_ref;
  static_cast<ContactPoint&>(out) = out.candidates[0];
  share_merged_penetration(c, out);
}

// Coarse pass: stream the separations over the wheel samples that can lie over the rail and keep
// the deepest local minima, deepest first (no buffer needed).
std::size_t WheelRailGeometry::coarse_minima(const PoseCache& c, CoarseMinima& best) const {
  std::size_t n_best = 0;
  auto offer = [&](double value, std::size_t index) {
    if (n_best < best.size()) {
      best[n_best++] = {value, index};
    } else if (value < best[n_best - 1].value) {
      best[n_best - 1] = {value, index};
    } else {
      return;
    }
    for (std::size_t k = n_best - 1; k > 0 && best[k].value < best[k - 1].value; --k)
      std::swap(best[k], best[k - 1]);
  };
  std::size_t hint = 0;
  double prev2 = inf, prev1 = inf;
  const auto [first, end] = coarse_range(c);
  for (std::size_t i = first; i <= end; ++i) {
    const double cur = i < end ? coarse_separation(c, i, hint) : inf;
    if (i >= 1 && std::isfinite(prev1) && prev1 < prev2 && prev1 <= cur) offer(prev1, i - 1);
    prev2 = prev1;
    prev1 = cur;
  }
  return n_best;
}

std::array<std::size_t, 2> WheelRailGeometry::coarse_range(const PoseCache& c) const {
  const std::size_t n = coarse_wheel_.size();
  if (!coarse_axle_y_rises_ || !(c.ryy > 0.0)) return {0, n};
  // coarse_separation's over-rail test, centre_y ± reach against the rail's lateral extent, with
  // the largest radius: ry0 + ryy·axle_y must lie within [lo − reach, hi + reach]. The bounds are
  // widened by 1e-6 m (far above their rounding) and by a sample each way; the samples inside
  // still take the exact test, so the minima found are the same as over all samples.
  const double reach = (std::abs(c.ryx) + std::abs(c.ryz)) * coarse_max_radius_ + 1e-6;
  const double y_lo = (rail_samples_.samples.front().y - reach - c.ry0) / c.ryy;
  const double y_hi = (rail_samples_.samples.back().y + reach - c.ry0) / c.ryy;
  auto below = [](const CoarseSample& w, double y) { return w.axle_y < y; };
  const auto lo = static_cast<std::size_t>(
      std::lower_bound(coarse_wheel_.begin(), coarse_wheel_.end(), y_lo, below) - coarse_wheel_.begin());
  const auto hi = static_cast<std::size_t>(
      std::lower_bound(coarse_wheel_.begin(), coarse_wheel_.end(), y_hi, below) - coarse_wheel_.begin());
  return {lo > 0 ? lo - 1 : 0, std::min(hi + 1, n)};
}

double WheelRailGeometry::separation_at(const PoseCache& c, double s, Hints& hints) const {
  double rail_s = 0.0;  // not needed here
  return refined_separation(c, s, rail_s, hints);
}

// Refinement on the splines: two steps of successive parabolic interpolation with a shrinking
// bracket (h0, then h0/8) bring s within the minimum's quadratic basin; h leaves as h0/64.
void WheelRailGeometry::bracket_minimum(const PoseCache& c, Minimum& m, double& h,
                                        Hints& hints) const {
  for (int it = 0; it < 2; ++it) {
    const double s0 = m.wheel_s, f0 = m.separation;
    const double fm = separation_at(c, std::max(s0 - h, 0.0), hints);
    const double fp = separation_at(c, std::min(s0 + h, wheel_.length()), hints);
    double step = 0.0;
    const double curv = fm - 2.0 * f0 + fp;
    if (std::isfinite(fm) && std::isfinite(fp) && curv > 0.0) {
      step = std::clamp(0.5 * h * (fm - fp) / curv, -h, h);
    } else if (std::isfinite(fm) && fm < f0) {
      step = -h;
    } else if (std::isfinite(fp) && fp < f0) {
      step = h;
    }
    const double s1 = std::clamp(s0 + step, 0.0, wheel_.length());
    double rail_s1 = m.rail_s;
    const double f1 = refined_separation(c, s1, rail_s1, hints);
    if (f1 <= f0) m = {s1, f1, rail_s1};
    h *= 0.125;
  }
}

// Polish: the value of a minimum fixes its location only to ~sqrt(ε·Δz/Δz'') ≈ 1e-8 m, so finish
// with Newton steps on the central-difference slope (step 1e-6 m: slope error ~ε/1e-6, location
// error ~1e-11 m). h is the last bracket: a step beyond it leaves the quadratic basin.
void WheelRailGeometry::polish_minimum(const PoseCache& c, Minimum& m, double h,
                                       Hints& hints) const {
  for (int it = 0; it < 4 && std::isfinite(m.separation); ++it) {
    const double s0 = m.wheel_s, f0 = m.separation;
    constexpr double d = 1e-6;
    if (s0 - d < 0.0 || s0 + d > wheel_.length()) break;
    const double fm = separation_at(c, s0 - d, hints);
    const double fp = separation_at(c, s0 + d, hints);
    const double curv = (fm - 2.0 * f0 + fp) / (d * d);
    if (!std::isfinite(fm) || !std::isfinite(fp) || !(curv > 0.0)) break;
    const double step = -(fp - fm) / (2.0 * d) / curv;
    if (!(std::abs(step) < std::max(4.0 * d, 8.0 * h))) break;
    const double s1 = s0 + step;
    double rail_s1 = m.rail_s;
    const double f1 = refined_separation(c, s1, rail_s1, hints);
    if (!(f1 <= f0 + 1e-15)) break;
    m = {s1, f1, rail_s1};
    if (std::abs(step) < 1e-12) break;
  }
}

ContactPoint WheelRailGeometry::describe(const PoseCache& c, double wheel_s, double separation,
                                         Hints& hints) const {
  const ProfileSample w = wheel_.at(wheel_s, hints.wheel);
  const Eval t = trace(c, w.y, w.z, w.ty, w.tz);
  const ProfileSample r = rail_at_y(t.rail_y, hints, Detail::curvature);
  return describe(c, wheel_s, separation, w, t, r);
}

ContactPoint WheelRailGeometry::describe(const PoseCache& c, double wheel_s, double separation,
                                         const ProfileSample& w, const Eval& t,
                                         const ProfileSample& r) const {
  ContactPoint p;
  p.separation = separation;
  p.contact_angle_rail = -std::atan2(r.tz, r.ty);
  // A rail rolled by φ_r turns its surface tangent by +φ_r, so the normal's lean toward the track
  // centre (δ) decreases by φ_r.
  p.contact_angle = p.contact_angle_rail - c.rail_roll;
  p.wheel_angle = -std::atan2(w.tz, w.ty);
  p.rolling_radius = c.r0 + w.z;
  p.wheel_profile_y = w.y;
  p.rail_profile_y = r.y;
  p.wheel_s = wheel_s;
  p.rail_s = r.s;
  p.x = t.px;
  p.y = t.py;
  p.z = t.pz;
  // Wheel: material above the curve, so a convex (toward the rail) run has dγ/ds < 0.
  // Rail: material below, so its convex crown has dγ/ds > 0.
  p.wheel_curvature_transverse = -w.curvature;
  p.rail_curvature_transverse = r.curvature;
  p.wheel_curvature_rolling = std::cos(p.wheel_angle) / p.rolling_radius;
  return p;
}

// Merged minima. Two penetrating minima i, j whose separating maximum of Δz also penetrates
// (col Δz_c < 0) lie in one interpenetration region: a depth c = −Δz_c of it is common to both and
// would be counted twice if each took its full depth d. As the shallower one merges into the
// deeper one (a fold of Δz: its prominence e = d − c → 0) its patch must vanish continuously, and
// as the col rises through Δz = 0 the two become separate patches with full depths. Splitting c
// in proportion to the OTHER minimum's prominence,
//   share_i = c·e_j/(e_i + e_j),   share_j = c·e_i/(e_i + e_j),
// does both and is symmetric in i and j (no jump when they swap depth order): e_j → 0 gives
// share_j → c (its effective depth d_j − c → 0) and share_i → 0; c → 0 gives full depths. The col
// is the largest coarse Δz between the two (the coarse values bound it to ~0.4 µm: see the coarse
// pass), and the search stops at the first sample that does not penetrate (separate patches).
void WheelRailGeometry::share_merged_penetration(const PoseCache& c, ContactGeometry& out) const {
  std::array<std::size_t, ContactGeometry::max_candidates> order{};
  std::size_t n = 0;
  for (std::size_t k = 0; k < out.candidate_count; ++k)
    if (out.candidates[k].separation < 0.0) order[n++] = k;
  if (n < 2) return;
  for (std::size_t k = 1; k < n; ++k)  // along the wheel arc
    for (std::size_t j = k; j > 0 && out.candidates[order[j]].wheel_s <
                                         out.candidates[order[j - 1]].wheel_s; --j)
      std::swap(order[j], order[j - 1]);
  const double h = wheel_.length() / static_cast<double>(wheel_samples_.samples.size() - 1);
  std::size_t hint = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    ContactPoint& a = out.candidates[order[k]];
    ContactPoint& b = out.candidates[order[k + 1]];
    double col = std::max(a.separation, b.separation);
    const auto first = static_cast<std::size_t>(std::ceil(a.wheel_s / h));
    for (std::size_t i = first; col < 0.0 && i < wheel_samples_.samples.size() &&
                                wheel_samples_.samples[i].s < b.wheel_s;
         ++i)
      col = std::max(col, coarse_separation(c, i, hint));
    if (!(col < 0.0)) continue;
    const double shared = -col;
    const double ea = std::max(-a.separation - shared, 0.0);
    const double eb = std::max(-b.separation - shared, 0.0);
    const double sum = ea + eb;
    a.shared_penetration += sum > 0.0 ? shared * eb / sum : 0.5 * shared;
    b.shared_penetration += sum > 0.0 ? shared * ea / sum : 0.5 * shared;
  }
  out.shared_penetration = out.candidates[0].shared_penetration;
}

}  // namespace ttdyn::contact
