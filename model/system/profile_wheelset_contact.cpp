#include "model/system/profile_wheelset_contact.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ttdyn::system {

ProfileWheelsetContact::ProfileWheelsetContact(const contact::WheelRailPair& left,
                                               const contact::WheelRailPair& right,
                                               const line::Alignment& line,
                                               const excitation::Irregularity& irregularity,
                                               int wheelsets, double static_wheel_load)
    : left_(left), right_(right), line_(line), irr_(irregularity),
      rolling_radius_(left.geometry().mounting().nominal_radius),
      results_(static_cast<std::size_t>(wheelsets)), clamp_(static_cast<std::size_t>(wheelsets)),
      multi_patch_(static_cast<std::size_t>(wheelsets), 0),
      lifts_(static_cast<std::size_t>(wheelsets)) {
  if (wheelsets < 1) throw std::invalid_argument("profile contact: at least one wheelset");
  if (!(static_wheel_load > 0.0)) throw std::invalid_argument("profile contact: P0 must be > 0");

  // z0: centred wheelset at rest on undisturbed straight rails carrying 2·P0. The total load grows
  // monotonically with z (z down = deeper), so bisection on a bracket of ±5 mm around the contact's
  // zero converges to round-off.
  vehicle::WheelsetMotion m;
  m.speed = 1.0;
  // On undisturbed rails: the irregularity at this probe's s = 0 must not enter z0.
  vehicle::WheelsetRails still;
  still.irregularity = {0.0, 0.0};
  std::array<contact::WheelRailContactResult, 2> res;
  auto load = [&](double z) {
    evaluate_sides(m, z, 0.0, res, still);
    return res[0].P + res[1].P;
  };
  double lo = -5e-3, hi = 5e-3;
  if (!(load(lo) < 2.0 * static_wheel_load && load(hi) > 2.0 * static_wheel_load))
    throw std::invalid_argument(
        "profile contact: no height within ±5 mm carries the static wheel load (check the "
        "profiles and the mounting)");
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (load(mid) < 2.0 * static_wheel_load ? lo : hi) = mid;
  }
  z0_ = 0.5 * (lo + hi);
  (void)load(z0_);
  for (int s = 0; s < 2; ++s) nominal_contact_y_[s] = res[s].contact_point[1];
  // Free rolling: the nominal spin Ω = v/r_roll with the static rolling radius, so the centred
  // wheelset has no longitudinal creepage at rest in the moving frame (with the nominal r0 instead,
  // a rolling radius off r0 by Δr gives creepage Δr/r0 and a spurious pitch load transfer).
  rolling_radius_ = 0.5 * (res[0].geometry.rolling_radius + res[1].geometry.rolling_radius);
  // Tangent vertical stiffness per wheel at P0 (Hertz: dP/dδ = 1.5·P/δ), with a factor 2 margin
  // for loads up to ~2.8·P0 (stiffness ∝ P^{1/3}).
  const double dz = 1e-7;
  const double k = (load(z0_ + dz) - load(z0_ - dz)) / (2.0 * dz) / 2.0;
  stiffness_bound_ = 2.0 * k;
}

ConformalClampStats ProfileWheelsetContact::conformal_clamps() const {
  ConformalClampStats all;
  for (const ConformalClampStats& c : clamp_) {
    if (c.patches == 0) continue;
    if (all.patches == 0 || c.min_curvature_ratio < all.min_curvature_ratio) {
      all.min_curvature_ratio = c.min_curvature_ratio;
      all.worst_time = c.worst_time;
    }
    all.patches += c.patches;
  }
  return all;
}

long ProfileWheelsetContact::multi_patch_evaluations() const {
  long n = 0;
  for (long k : multi_patch_) n += k;
  return n;
}

WheelLiftStats ProfileWheelsetContact::wheel_lifts() const {
  WheelLiftStats all;
  for (const WheelLiftStats& l : lifts_) {
    all.wheel_evaluations += l.wheel_evaluations;
    if (l.wheelset_evaluations == 0) continue;
    if (all.wheelset_evaluations == 0 || l.first_wheelset_time < all.first_wheelset_time)
      all.first_wheelset_time = l.first_wheelset_time;
    all.wheelset_evaluations += l.wheelset_evaluations;
  }
  return all;
}

void ProfileWheelsetContact::reset_conformal_clamps() {
  for (ConformalClampStats& c : clamp_) c = ConformalClampStats{};
  for (long& k : multi_patch_) k = 0;
  for (WheelLiftStats& l : lifts_) l = WheelLiftStats{};
}

void ProfileWheelsetContact::evaluate_sides(const vehicle::WheelsetMotion& m, double z,
                                            double frame_roll_rate,
                                            std::array<contact::WheelRailContactResult, 2>& res,
                                            const vehicle::WheelsetRails& rails) const {
  excitation::WheelsetIrregularity irr = irr_.at(m.s);
  const vehicle::IrregularityScale& seen = rails.irregularity;
  if (seen.vertical != 1.0 || seen.lateral != 1.0)  // exactly as given otherwise
    for (auto* r : {&irr.left, &irr.right}) {
      r->vertical *= seen.vertical;
      r->lateral *= seen.lateral;
      r->d_vertical_ds *= seen.vertical;
      r->d_lateral_ds *= seen.lateral;
    }
  for (int side = 0; side < 2; ++side) {
    const auto& e = side == 0 ? irr.left : irr.right;
    contact::WheelOnRailKinematics k;
    k.wheelset.pose = m.pose;
    k.wheelset.pose.z = z;
    k.wheelset.rate = m.rate;
    // Vehicle: ω_y = −v/r0 + perturbation; contact: axle angular velocity −Ω along +y.
    k.rolling_speed = m.speed / rolling_radius_ - m.spin_rate_perturbation;
    // The axle centre's forward speed: the frame's v plus the wheelset's own ẋ in the frame, so
    // the longitudinal creepage is (ẋ + r·β̇)/v as in LinearConicalContact (creep resists x and the
    // spin adds I_y/r² to the longitudinal mass). The contact divides the creepages by this same
    // speed: Kalker's creepages are relative to the rolling speed; the difference from v is
    // second order (ẋ/v times the creepage).
    k.speed = m.speed + m.rate.x;
    k.frame_yaw_rate = m.speed * m.curvature;
    k.frame_roll_rate = frame_roll_rate;
    k.rail = rails[side];
    k.irregularity.pose.y = e.lateral;
    k.irregularity.pose.z = e.vertical;
    k.irregularity.rate.y = m.speed * e.d_lateral_ds;
    k.irregularity.rate.z = m.speed * e.d_vertical_ds;
    (side == 0 ? left_ : right_).evaluate(k, res[side]);
  }
}

void ProfileWheelsetContact::evaluate(double t, const vehicle::WheelsetMotion& m,
                                      const vehicle::WheelsetRails& rails,
                                      vehicle::WheelsetContactForces& out) {
  const auto w = static_cast<std::size_t>(m.index);
  auto& res = results_.at(w);
  const double frame_roll_rate = m.speed * line_.at(m.s).dcant_ds;
  evaluate_sides(m, m.pose.z + z0_, frame_roll_rate, res, rails);
  out.force = {0.0, 0.0, 0.0};
  out.moment = {0.0, 0.0, 0.0};
  for (int side = 0; side < 2; ++side) {
    const auto& r = res[side];
    for (int i = 0; i < 3; ++i) {
      out.force[i] += r.force_on_wheelset[i];
      out.moment[i] += r.moment_on_wheelset[i];
    }
    auto& wc = out.wheel[side];
    wc.P = r.P;
    wc.Q = r.Q;
    wc.creep_x = r.force_on_wheelset[0];
    wc.creep_y = r.creep_y;
    wc.spin_moment = r.spin_moment;
    wc.contact_y = r.contact_point[1] - nominal_contact_y_[side];
    wc.separation = r.geometry.separation;  // Δz: > 0 gap (lifted), ≤ 0 penetration
    wc.patches = static_cast<int>(r.patch_count);
    wc.flange_force = r.flange_force;
    if (r.patch_count >= 2) ++multi_patch_[w];
    if (r.clamped_patches > 0) {
      ConformalClampStats& c = clamp_[w];
      if (c.patches == 0 || r.min_curvature_ratio < c.min_curvature_ratio) {
        c.min_curvature_ratio = r.min_curvature_ratio;
        c.worst_time = t;
      }
      c.patches += static_cast<long>(r.clamped_patches);
    }
    vehicle::RailLoad& L = wc.on_rail;
    L.force = r.force_on_rail;
    L.torsion_moment = r.rail_torsion_moment;
    L.x = r.contact_point[0];
  }
  const bool left_off = !res[0].in_contact, right_off = !res[1].in_contact;
  if (left_off || right_off) {
    WheelLiftStats& l = lifts_[w];
    l.wheel_evaluations += int{left_off} + int{right_off};
    if (left_off && right_off) {
      if (l.wheelset_evaluations == 0) l.first_wheelset_time = t;
      ++l.wheelset_evaluations;
    }
  }
}

}  // namespace ttdyn::system
