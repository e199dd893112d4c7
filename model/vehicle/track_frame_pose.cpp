#include "model/vehicle/track_frame_pose.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ttdyn::vehicle {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

namespace {

// Right-handed rotations in the x forward, y right, z down axes: Rx(φ > 0) tips the y axis down
// (left rail high), Rz(ψ > 0) turns x toward +y (a right-hand curve).
Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}
Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}
Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}
// Rotation of the frame per unit length along the line, in its own axes.
Vec3 frame_rate(const line::AlignmentState& f) {
  return Vec3(f.dcant_ds, f.curvature * std::sin(f.cant_angle),
              f.curvature * std::cos(f.cant_angle));
}
Vec3 vee_antisymmetric(const Mat3& M) {
  return 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
}

constexpr double kMaxPanel = 0.5;  // m, Simpson panel length (see the header's error bound)

}  // namespace

Vec3 TrackFramePose::rotation() const { return vee_antisymmetric(R); }
Vec3 TrackFramePose::drotation_ds() const { return vee_antisymmetric(dR_ds); }

TrackFramePose track_frame_pose(const line::Alignment& line, double s_a,
                                const line::AlignmentState& a, double s_b,
                                const line::AlignmentState& b) {
  TrackFramePose p;
  const Mat3 front_cant_t = rot_x(a.cant_angle).transpose();
  p.R = front_cant_t * rot_z(b.heading - a.heading) * rot_x(b.cant_angle);
  // ∫ (cos Δψ − 1, sin Δψ) dσ: the departure from the straight line, exactly zero on a tangent.
  const double length = s_b - s_a;
  const int n = 2 * std::max(1, static_cast<int>(std::ceil(std::abs(length) / (2.0 * kMaxPanel))));
  const double h = length / n;
  double sx = 0.0, sy = 0.0;
  for (int i = 1; i <= n; ++i) {  // i = 0 contributes cos 0 − 1 = sin 0 = 0
    const double w = (i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double d = (i == n ? b.heading : line.heading(s_a + i * h)) - a.heading;
    sx += w * (std::cos(d) - 1.0);
    sy += w * std::sin(d);
  }
  p.offset = front_cant_t * Vec3(sx * h / 3.0, sy * h / 3.0, 0.0);
  const Vec3 wa = frame_rate(a), wb = frame_rate(b);
  const Vec3 origin = p.offset + Vec3(length, 0.0, 0.0);
  p.doffset_ds = p.R.col(0) - Vec3::UnitX() - wa.cross(origin);
  p.dR_ds = p.R * skew(wb) - skew(wa) * p.R;
  return p;
}

ChordOffset chord_offset(const line::AlignmentState& p, const TrackFramePose& front,
                         const ChordOffset& cf, double kf, const TrackFramePose& rear,
                         const ChordOffset& cr, double kr) {
  ChordOffset c;
  // Supports at ±l: their straight-track positions ±l·e_x cancel in the midpoint.
  c.offset = 0.5 * (front.offset + front.R * cf.offset + rear.offset + rear.R * cr.offset);
  c.d_ds = 0.5 * (front.doffset_ds + front.dR_ds * cf.offset + front.R * cf.d_ds +
                  rear.doffset_ds + rear.dR_ds * cr.offset + rear.R * cr.d_ds);
  const double lateral = 0.5 * (kf + kr - 2.0 * p.curvature);
  c.d2_ds2 = Vec3(0.0, lateral * std::cos(p.cant_angle), -lateral * std::sin(p.cant_angle)) +
             0.5 * (cf.d2_ds2 + cr.d2_ds2);
  return c;
}

}  // namespace ttdyn::vehicle
