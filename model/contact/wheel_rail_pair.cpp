#include "model/contact/wheel_rail_pair.hpp"

#include "model/contact/kik_piotrowski.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ttdyn::contact {
namespace {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace

WheelRailPair::WheelRailPair(const Profile& wheel, const Profile& rail, const Mounting& mounting,
                             Side side, const ContactMaterial& material,
                             const GeometrySearchOptions& search)
    : geometry_(wheel, rail, mounting, side, search), material_(material) {
  material_.validate();
  e_star_ = contact_modulus(material_.youngs_modulus, material_.poisson_ratio);
}

void WheelRailPair::evaluate(const WheelOnRailKinematics& k, WheelRailContactResult& out) const {
  out = WheelRailContactResult{};
  // Everything below is in the side-local frame (mirror y for the left wheel): lateral
  // displacements, rolls, yaws and their rates change sign; vertical ones and Ω do not.
  const double m = geometry_.side() == Side::right ? 1.0 : -1.0;
  const kinematics::Pose& w = k.wheelset.pose;
  const LocalPose pose{{m * w.y, w.z, m * w.roll, m * w.yaw},
                       {m * (k.rail.pose.y + k.irregularity.pose.y),
                        k.rail.pose.z + k.irregularity.pose.z, m * k.rail.pose.roll}};
  ContactGeometry& g = out.geometry;
  geometry_.evaluate_local(pose, g);
  if (!g.found) return;
  out.contact_point = {g.x, m * g.y, g.z};
  if (material_.normal_model == NormalModel::kik_piotrowski) {
    out.patch_count = evaluate_regions(k, pose, g, out);
  } else {
    for (std::size_t c = 0; c < g.candidate_count; ++c) {
      const ContactPoint& point = g.candidates[c];
      if (!(point.separation + point.shared_penetration < 0.0)) continue;  // a gap: no force
      ContactPatch& patch = out.patches[out.patch_count];
      evaluate_patch(k, pose, point, patch);
      if (patch.normal_force > 0.0) ++out.patch_count;
    }
  }
  std::array<double, 3> weighted_point{};
  double max_angle = -1.0;
  for (std::size_t c = 0; c < out.patch_count; ++c) {
    const ContactPatch& patch = out.patches[c];
    if (patch.hertz_clamped) {
      out.min_curvature_ratio = out.clamped_patches == 0
                                    ? patch.curvature_ratio
                                    : std::min(out.min_curvature_ratio, patch.curvature_ratio);
      ++out.clamped_patches;
    }
    out.normal_force += patch.normal_force;
    for (int i = 0; i < 3; ++i) {
      out.force_on_wheelset[i] += patch.force_on_wheelset[i];
      out.moment_on_wheelset[i] += patch.moment_on_wheelset[i];
      out.force_on_rail[i] += patch.force_on_rail[i];
      weighted_point[i] += patch.normal_force * patch.contact_point[i];
    }
    out.rail_torsion_moment += patch.rail_torsion_moment;
    out.Q += patch.Q;
    out.P += patch.P;
    // t2 lies in the contact plane toward the field side: its real track-y component is m·cos δ.
    out.creep_y += m * patch.creep.fy * std::cos(patch.point.contact_angle);
    out.spin_moment += patch.creep.mz;
    if (patch.point.contact_angle > max_angle) {
      max_angle = patch.point.contact_angle;
      out.flange_force = patch.normal_force;
    }
  }
  out.in_contact = out.patch_count > 0;
  if (!out.in_contact) return;
  for (int i = 0; i < 3; ++i) out.contact_point[i] = weighted_point[i] / out.normal_force;
  // The flange patch leans beyond 45° (its normal force has a larger lateral than vertical part):
  // on S1002/UIC60 the tread patches stay below ≈ 0.35 rad, the flange flank is at ≈ 1.2 rad (the
  // root between is crossed by one sliding patch). Two tread patches carry no flange force.
  constexpr double flange_lean = 0.25 * std::numbers::pi;
  if (!(max_angle > flange_lean)) out.flange_force = 0.0;
}

namespace {

// A patch's loads times `weight` (a share of a blended pair of treatments, see evaluate_regions).
void scale_patch(ContactPatch& p, double weight) {
  p.normal_force *= weight;
  p.creep.fx *= weight;
  p.creep.fy *= weight;
  p.creep.mz *= weight;
  for (int i = 0; i < 3; ++i) {
    p.force_on_wheelset[i] *= weight;
    p.moment_on_wheelset[i] *= weight;
    p.force_on_rail[i] *= weight;
  }
  p.rail_torsion_moment *= weight;
  p.Q *= weight;
  p.P *= weight;
}

}  // namespace

bool WheelRailPair::region_patch(const WheelOnRailKinematics& k, const LocalPose& pose,
                                 const RegionRequest& request, ContactPatch& patch) const {
  // At most this many strips per region (kik_piotrowski.hpp); validate() bounds region_strips.
  constexpr std::size_t max_strips = 128;
  std::array<RegionStrip, max_strips> points{};
  std::array<KikPiotrowskiStrip, max_strips> strips{};
  std::array<double, max_strips> loads{};
  const std::size_t n = material_.region_strips;
  std::array<double, 2> region{};
  if (!geometry_.sample_region(pose, request.seed, std::span(points.data(), n), region,
                               request.bounds))
    return false;
  const double h = (region[1] - region[0]) / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i)
    strips[i] = {points[i].wheel_s, -(points[i].separation + request.shared) * points[i].cos_angle_rail,
                 points[i].rolling_curvature};
  const KikPiotrowskiResult kp =
      kik_piotrowski(std::span(strips.data(), n), h, material_.youngs_modulus,
                     material_.poisson_ratio, material_.virtual_penetration,
                     std::span(loads.data(), n));
  if (!(kp.normal_force > 0.0)) return false;
  // The strips' normal loads lean with their own contact angles: the patch carries their
  // resultant, at the load centroid, along the resultant's direction.
  double fy = 0.0, fz = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    fy += loads[i] * points[i].sin_angle;
    fz += loads[i] * points[i].cos_angle;
  }
  patch = ContactPatch{};
  patch.point = geometry_.point_at(pose, kp.centroid_s);
  patch.point.shared_penetration = request.shared;
  const double rail_roll = patch.point.contact_angle_rail - patch.point.contact_angle;
  patch.point.contact_angle = std::atan2(fy, fz);
  patch.point.contact_angle_rail = patch.point.contact_angle + rail_roll;
  patch.normal_approach = kp.max_penetration;
  patch.normal_force = std::hypot(fy, fz);
  patch.hertz.a = kp.equivalent_a;
  patch.hertz.b = kp.equivalent_b;
  patch.hertz.approach = kp.max_penetration;
  patch.hertz.max_pressure = kp.max_pressure;
  resolve(k, pose, patch);
  if (request.weight != 1.0) scale_patch(patch, request.weight);
  return true;
}

// Regions. Penetrating minima along the wheel arc (seeds) and the cols between neighbours: a col
// that does not penetrate separates two regions (the walk is bounded there, however narrow the
// gap). Two minima whose col penetrates are one region, with two treatments:
//  (A) split at the col, each part with its own maximum, less the depth both share (the share
//      rule of the multi-point Hertz model, contact_geometry.cpp "Merged minima"): equal to two
//      separate regions as the col rises to Δz = 0, and vanishing for the shallower part as it
//      folds into the deeper (its prominence → 0);
//  (B) one region with one Kik–Piotrowski solution (prominence-weighted compatibility).
// They are blended with w = 3μ² − 2μ³ of μ = (col depth)/(the shallower minimum's depth): A alone
// when the col just penetrates (μ → 0, where B would jump), B alone at the fold (μ → 1, where A
// would jump). Regions of three or more minima take B.
std::size_t WheelRailPair::evaluate_regions(const WheelOnRailKinematics& k, const LocalPose& pose,
                                            const ContactGeometry& g,
                                            WheelRailContactResult& out) const {
  constexpr std::size_t max_seeds = ContactGeometry::max_candidates;
  std::array<double, max_seeds> seeds{}, depths{};  // wheel arc [m], −Δz [m]
  std::size_t n_seeds = 0;
  for (std::size_t c = 0; c < g.candidate_count; ++c)
    if (g.candidates[c].separation < 0.0) {
      seeds[n_seeds] = g.candidates[c].wheel_s;
      depths[n_seeds++] = -g.candidates[c].separation;
    }
  for (std::size_t i = 1; i < n_seeds; ++i)  // insertion sort of at most 4 along the arc
    for (std::size_t j = i; j > 0 && seeds[j] < seeds[j - 1]; --j) {
      std::swap(seeds[j], seeds[j - 1]);
      std::swap(depths[j], depths[j - 1]);
    }
  // col_s[i], col_depth[i]: the col between seeds i − 1 and i (depth > 0: it penetrates).
  std::array<double, max_seeds + 1> col_s{}, col_depth{};
  col_s[0] = 0.0;
  col_s[n_seeds] = 1e300;
  for (std::size_t i = 1; i < n_seeds; ++i) {
    const auto col = geometry_.col_between(pose, seeds[i - 1], seeds[i]);
    col_s[i] = col[0];
    col_depth[i] = -col[1];
  }
  std::size_t count = 0;
  auto add = [&](const RegionRequest& request) {
    if (count < out.patches.size() && region_patch(k, pose, request, out.patches[count])) ++count;
  };
  for (std::size_t i = 0; i < n_seeds;) {
    std::size_t last = i;  // the seeds of this region: up to the next col that does not penetrate
    while (last + 1 < n_seeds && col_depth[last + 1] > 0.0) ++last;
    const std::array<double, 2> bounds{col_s[i], col_s[last + 1]};
    if (last == i + 1) {
      const double c = col_depth[last], da = depths[i], db = depths[last];
      const double mu = std::clamp(c / std::min(da, db), 0.0, 1.0);
      const double w = mu * mu * (3.0 - 2.0 * mu);
      const double ea = std::max(da - c, 0.0), eb = std::max(db - c, 0.0);
      const double share_a = ea + eb > 0.0 ? c * eb / (ea + eb) : 0.5 * c;
      // Δz + share: the vertical share is taken off the separation (the Hertz model's rule).
      if (w < 1.0) {
        add({seeds[i], {bounds[0], col_s[last]}, share_a, 1.0 - w});
        add({seeds[last], {col_s[last], bounds[1]}, c - share_a, 1.0 - w});
      }
      if (w > 0.0) add({seeds[i], bounds, 0.0, w});
    } else {
      add({seeds[i], bounds, 0.0, 1.0});
    }
    i = last + 1;
  }
  return count;
}

void WheelRailPair::evaluate_patch(const WheelOnRailKinematics& k, const LocalPose& pose,
                                   const ContactPoint& g, ContactPatch& out) const {
  out = ContactPatch{};
  out.point = g;  // resolve() sets the track-frame contact point from it
  // Normal contact (docs/model.md §7.2): approach along the normal from the vertical penetration.
  out.normal_approach = -(g.separation + g.shared_penetration) * std::cos(g.contact_angle_rail);
  const double A = 0.5 * g.wheel_curvature_rolling;
  double B = 0.5 * (g.wheel_curvature_transverse + g.rail_curvature_transverse);
  out.curvature_ratio = B / A;
  if (B < material_.min_curvature_ratio * A) {
    B = material_.min_curvature_ratio * A;
    out.hertz_clamped = true;
  }
  const HertzShape shape = hertz_shape(A, B, e_star_);
  double G = shape.G;
  if (material_.normal_model == NormalModel::zhai_conical) G = zhai_G_conical(g.rolling_radius);
  if (material_.normal_model == NormalModel::zhai_worn) G = zhai_G_worn(g.rolling_radius);
  out.normal_force = hertz_normal_force(out.normal_approach, G);
  if (!(out.normal_force > 0.0)) return;
  out.hertz = hertz_contact(shape, out.normal_force);
  out.hertz.G = G;
  resolve(k, pose, out);
}

void WheelRailPair::resolve(const WheelOnRailKinematics& k, const LocalPose& pose,
                            ContactPatch& out) const {
  const double m = geometry_.side() == Side::right ? 1.0 : -1.0;
  const ContactPoint& g = out.point;
  out.contact_point = {g.x, m * g.y, g.z};
  // Kinematics in the side-local frame.
  const double cpsi = std::cos(pose.wheelset.yaw), spsi = std::sin(pose.wheelset.yaw);
  const double cphi = std::cos(pose.wheelset.roll), sphi = std::sin(pose.wheelset.roll);
  const Vec3 centre{0.0, pose.wheelset.y, pose.wheelset.z - geometry_.mounting().nominal_radius};
  const Vec3 point{g.x, g.y, g.z};
  const Vec3 r = point - centre;
  const Vec3 axle{-spsi * cphi, cpsi * cphi, sphi};
  const Vec3 w_frame{m * k.frame_roll_rate, 0.0, m * k.frame_yaw_rate};
  const kinematics::Rate& wr = k.wheelset.rate;
  const Vec3 w_wheel = w_frame + Vec3{m * wr.roll, 0.0, m * wr.yaw} - k.rolling_speed * axle;
  // Wheel material at the contact: frame origin speed v, the frame's rotation carrying the axle
  // centre, the centre's velocity in the frame, and the wheelset's absolute rotation.
  const Vec3 v_wheel = Vec3{k.speed, m * wr.y, wr.z} + cross(w_frame, centre) + cross(w_wheel, r);
  // Rail material at the contact: its translation (vibration + irregularity rate) and its roll
  // about the torsion centre.
  const Vec3 torsion_centre{0.0, geometry_.rail_origin_y() + pose.rail.y,
                            pose.rail.z + geometry_.torsion_centre_z()};
  const Vec3 w_rail{m * k.rail.rate.roll, 0.0, 0.0};
  const Vec3 v_rail = Vec3{0.0, m * (k.rail.rate.y + k.irregularity.rate.y),
                           k.rail.rate.z + k.irregularity.rate.z} +
                      cross(w_rail, point - torsion_centre);
  const Vec3 dv = v_wheel - v_rail;
  const double cd = std::cos(g.contact_angle), sd = std::sin(g.contact_angle);
  const Vec3 t1{1.0, 0.0, 0.0}, t2{0.0, cd, -sd}, t3{0.0, sd, cd};
  const double v_ref = std::max(std::abs(k.speed), material_.min_creep_speed);
  out.creepages.longitudinal = dot(dv, t1) / v_ref;
  out.creepages.lateral = dot(dv, t2) / v_ref;
  out.creepages.spin = dot(w_wheel - w_rail, t3) / v_ref;

  const CreepCoefficients f =
      kalker_linear(out.hertz.a, out.hertz.b, material_.shear_modulus, material_.poisson_ratio);
  out.creep = shen_hedrick_elkins(f, out.creepages, out.normal_force, material_.friction);

  // Resolution (side-local): the rail pushes the wheel along −t3.
  const Vec3 F = out.creep.fx * t1 + out.creep.fy * t2 - out.normal_force * t3;
  const Vec3 M = cross(r, F) + out.creep.mz * t3;
  const Vec3 arm = point - torsion_centre;
  const Vec3 Fr = -1.0 * F;
  const double rail_torsion = arm.y * Fr.z - arm.z * Fr.y;  // t3 has no x part: no spin share
  // Back to the real track frame: y components of forces and x, z components of moments flip.
  out.force_on_wheelset = {F.x, m * F.y, F.z};
  out.moment_on_wheelset = {m * M.x, M.y, m * M.z};
  out.force_on_rail = {Fr.x, m * Fr.y, Fr.z};
  out.rail_torsion_moment = m * rail_torsion;
  out.Q = Fr.y;  // side-local +y is the field side
  out.P = Fr.z;
}

}  // namespace ttdyn::contact
