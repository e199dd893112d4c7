#include "model/contact/profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::contact {
namespace {

[[noreturn]] void refuse(const std::string& name, std::size_t index, const std::string& what) {
  throw std::invalid_argument("profile '" + name + "': point " + std::to_string(index + 1) + ": " +
                              what);
}

// Second derivatives of the natural cubic spline through (x_i, f_i) (tridiagonal solve, Thomas
// algorithm). Natural end conditions: f'' = 0 at both ends.
std::vector<double> natural_spline(const std::vector<double>& x, const std::vector<double>& f) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  // Rows i = 1..n-2: h_{i-1} m_{i-1} + 2(h_{i-1}+h_i) m_i + h_i m_{i+1} = 6(Δ_i - Δ_{i-1}).
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double rhs = 6.0 * ((f[i + 1] - f[i]) / h1 - (f[i] - f[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - (i > 1 ? h0 * c[i - 1] : 0.0);
    c[i] = h1 / diag;
    d[i] = (rhs - (i > 1 ? h0 * d[i - 1] : 0.0)) / diag;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
    if (i == 1) break;
  }
  return m;
}

}  // namespace

Profile::Profile(std::vector<ProfilePoint> points, std::string name)
    : name_(std::move(name)), points_(std::move(points)) {
  if (points_.size() < 10)
    throw std::invalid_argument("profile '" + name_ + "': " + std::to_string(points_.size()) +
                                " points, at least 10 are needed");
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (!std::isfinite(points_[i].y) || !std::isfinite(points_[i].z))
      refuse(name_, i, "coordinate is not a finite number");
  if (points_.back().y < points_.front().y) std::reverse(points_.begin(), points_.end());

  s_.resize(points_.size());
  s_[0] = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double dy = points_[i].y - points_[i - 1].y, dz = points_[i].z - points_[i - 1].z;
    const double ds = std::hypot(dy, dz);
    if (!(ds > 0.0)) refuse(name_, i, "repeats the previous point (zero-length step)");
    if (i >= 2) {
      const double py = points_[i - 1].y - points_[i - 2].y, pz = points_[i - 1].z - points_[i - 2].z;
      // A turn of 90° or more between consecutive chords means the list runs back on itself.
      if (py * dy + pz * dz <= 0.0) refuse(name_, i, "profile reverses direction along its arc");
    }
    s_[i] = s_[i - 1] + ds;
  }
  std::vector<double> y(points_.size()), z(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    y[i] = points_[i].y;
    z[i] = points_[i].z;
  }
  y2_ = natural_spline(s_, y);
  z2_ = natural_spline(s_, z);
  chord_slope_.resize(points_.size() - 1);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double h = s_[i + 1] - s_[i];
    chord_slope_[i] = {(points_[i + 1].y - points_[i].y) / h, (points_[i + 1].z - points_[i].z) / h};
  }
  y_min_ = *std::min_element(y.begin(), y.end());
  y_max_ = *std::max_element(y.begin(), y.end());
  z_min_ = *std::min_element(z.begin(), z.end());
}

std::size_t Profile::segment_of(double s) const {
  if (s <= s_.front()) return 0;
  if (s >= s_.back()) return s_.size() - 2;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  return static_cast<std::size_t>(it - s_.begin()) - 1;
}

std::size_t Profile::segment_of(double s, std::size_t hint) const {
  // The segment segment_of(s) returns is the one with s_i <= s < s_{i+1} (ends clamped), so a
  // hint that satisfies this is the answer; try it and its two neighbours first.
  const std::size_t last = s_.size() - 2;
  if (s > s_.front() && s < s_.back()) {
    for (std::size_t i : {hint, hint + 1, hint - 1})  // hint − 1 wraps to a huge value at 0
      if (i <= last && s_[i] <= s && s < s_[i + 1]) return i;
  }
  return segment_of(s);
}

ProfileSample Profile::at(double s) const {
  s = std::clamp(s, s_.front(), s_.back());
  return evaluate(s, segment_of(s), true);
}

ProfileSample Profile::at(double s, std::size_t& hint) const {
  s = std::clamp(s, s_.front(), s_.back());
  hint = segment_of(s, hint);
  return evaluate(s, hint, true);
}

ProfileSample Profile::tangent_at(double s, std::size_t& hint) const {
  s = std::clamp(s, s_.front(), s_.back());
  hint = segment_of(s, hint);
  return evaluate(s, hint, false);
}

ProfileSample Profile::evaluate(double s, std::size_t i, bool with_curvature) const {
  const double h = s_[i + 1] - s_[i];
  const double a = (s_[i + 1] - s) / h, b = (s - s_[i]) / h;
  // Cubic spline on [s_i, s_i+1] in the standard (a, b) form; first and second derivatives by s.
  auto value = [&](double f0, double f1, double m0, double m1) {
    return a * f0 + b * f1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
  };
  auto slope = [&](double chord, double m0, double m1) {
    return chord + (-(3.0 * a * a - 1.0) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
  };
  const ProfilePoint& p0 = points_[i];
  const ProfilePoint& p1 = points_[i + 1];
  ProfileSample out;
  out.s = s;
  out.y = value(p0.y, p1.y, y2_[i], y2_[i + 1]);
  out.z = value(p0.z, p1.z, z2_[i], z2_[i + 1]);
  const double dy = slope(chord_slope_[i].y, y2_[i], y2_[i + 1]);
  const double dz = slope(chord_slope_[i].z, z2_[i], z2_[i + 1]);
  const double speed = std::sqrt(dy * dy + dz * dz);
  out.ty = dy / speed;
  out.tz = dz / speed;
  if (with_curvature) {
    const double d2y = a * y2_[i] + b * y2_[i + 1], d2z = a * z2_[i] + b * z2_[i + 1];
    out.curvature = (dy * d2z - dz * d2y) / (speed * speed * speed);
  }
  return out;
}

SampledProfile SampledProfile::from(const Profile& p, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("sample spacing must be positive");
  const auto n = static_cast<std::size_t>(std::ceil(p.length() / spacing)) + 1;
  SampledProfile out;
  out.samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.samples.push_back(p.at(p.length() * static_cast<double>(i) / static_cast<double>(n - 1)));
  return out;
}

}  // namespace ttdyn::contact
