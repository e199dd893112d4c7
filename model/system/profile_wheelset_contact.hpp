#pragma once
// The vehicle's per-wheelset contact (model/vehicle/wheelset_contact.hpp) realised with the
// profile-based wheel–rail contact of model/contact/ (docs/model.md §7): for each wheelset, the left and
// right WheelRailPair evaluated on the rails' current motion at the wheel plus the track
// irregularity, then summed into the force and moment on the wheelset.
//
// Rails: evaluate() takes the two rails' motion at the wheels, and the share of the irregularity
// laid on them, as an argument (the coupled system reads the motion from the track and passes it
// through the car) and returns the reaction loads on the rails with the wheelset's forces
// (WheelContact::on_rail); on the rigid track the rails are still. Nothing of the rails is kept
// between calls.
//
// Static offset: the vehicle's zero state has every wheel loaded with P0 (the car's static
// preloads). The contact's own zero puts the axle centre r0 above the rail crowns, so this adapter
// adds the height offset z0 at which a centred wheelset on undisturbed rails carries 2·P0 (found by
// bisection at construction). The car's static solver then finds the exact equilibrium.
#include <array>
#include <vector>

#include "model/contact/wheel_rail_pair.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/kinematics/motion.hpp"
#include "model/line/alignment.hpp"
#include "model/vehicle/wheelset_contact.hpp"

namespace ttdyn::system {

// Where the conformal-contact clamp of the Hertz curvatures acted (ContactMaterial::
// min_curvature_ratio): patch evaluations counted over every evaluate() call since the last reset,
// the smallest B/A met and the time t of evaluate() at which it was met.
struct ConformalClampStats {
  long patches = 0;
  double min_curvature_ratio = 0.0;  // B/A before the clamp (meaningful when patches > 0)
  double worst_time = 0.0;           // [s]
};

// Wheels off the rail (no loaded patch) since the last reset: wheel evaluations, and evaluations of
// a wheelset with both wheels off (a hop: a sign of an impact or of an unstable wheelset, e.g. the
// rigid track's undamped contact modes, docs/model.md §6) with the time t of the first one.
struct WheelLiftStats {
  long wheel_evaluations = 0;
  long wheelset_evaluations = 0;
  double first_wheelset_time = 0.0;  // [s] (meaningful when wheelset_evaluations > 0)
};

class ProfileWheelsetContact final : public vehicle::WheelsetContact {
 public:
  // wheelsets: how many wheelsets this contact serves (WheelsetMotion::index 0..n−1).
  // static_wheel_load: P0 [N]. The pairs, alignment and irregularity must outlive this object.
  ProfileWheelsetContact(const contact::WheelRailPair& left, const contact::WheelRailPair& right,
                         const line::Alignment& line, const excitation::Irregularity& irregularity,
                         int wheelsets, double static_wheel_load);

  void evaluate(double t, const vehicle::WheelsetMotion& m, const vehicle::WheelsetRails& rails,
                vehicle::WheelsetContactForces& out) override;
  double vertical_stiffness_bound() const override { return stiffness_bound_; }

  // Diagnostics, never read by evaluate(): each wheel's full result from the last evaluation of
  // wheelset w (patches, geometry; for tests and outputs).
  const contact::WheelRailContactResult& result(int wheelset, int side) const {
    return results_[wheelset][side];
  }
  int wheelsets() const { return static_cast<int>(results_.size()); }
  const excitation::Irregularity& irregularity() const { return irr_; }
  double static_height_offset() const { return z0_; }
  double static_rolling_radius() const { return rolling_radius_; }
  // Conformal clamps since construction or the last reset, over all wheelsets (kept per wheelset,
  // so that the cars' parallel evaluations do not share a counter).
  ConformalClampStats conformal_clamps() const;
  // Wheel evaluations (each wheel at each evaluate() call) with two or more loaded patches since
  // construction or the last reset (multi-point contact, for the run's diagnostics).
  long multi_patch_evaluations() const;
  // Lifted wheels since construction or the last reset, over all wheelsets (kept per wheelset).
  WheelLiftStats wheel_lifts() const;
  void reset_conformal_clamps();  // resets the multi-patch and lift counts too

 private:
  void evaluate_sides(const vehicle::WheelsetMotion& m, double z, double roll_rate_frame,
                      std::array<contact::WheelRailContactResult, 2>& res,
                      const vehicle::WheelsetRails& rails) const;

  const contact::WheelRailPair& left_;
  const contact::WheelRailPair& right_;
  const line::Alignment& line_;
  const excitation::Irregularity& irr_;
  double rolling_radius_;  // static rolling radius of the centred wheelset (free rolling)
  double z0_ = 0.0;
  double stiffness_bound_ = 0.0;
  std::array<double, 2> nominal_contact_y_{};
  std::vector<std::array<contact::WheelRailContactResult, 2>> results_;
  std::vector<ConformalClampStats> clamp_;
  std::vector<long> multi_patch_;  // per wheelset, as clamp_
  std::vector<WheelLiftStats> lifts_;  // per wheelset, as clamp_
};

}  // namespace ttdyn::system
