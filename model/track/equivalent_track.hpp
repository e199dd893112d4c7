#pragma once
// Track options `equivalent` and `rigid` behind the TrackModel interface (docs/model.md §6), standing in
// for the simplified tracks of commercial codes in the HSTTSD-vs-SIMPACK comparison (case V1).
//
// equivalent: per load point (wheel) one co-moving rail mass m = ρA·d + M_s/2 (rail over one
// sleeper spacing plus half a sleeper, ≈ 155 kg) on a vertical and a lateral spring–damper to
// ground. The stiffness is the flexible track's static point stiffness under that wheel, computed
// by the flexible model with equal unit loads on all load points at once (static wheel loads are
// nearly equal, and the wheels of a wheelset share their sleepers: one wheel alone would be ≈ 10 %
// stiffer), lateral loads all in +y, and averaged in compliance over the sleeper-passing cycle
// (sleepers under the points' grid offset and half a spacing further); the damping is the pad,
// ballast and subgrade dampers in series like the springs (vertical: C_pv, C_b, C_f; lateral:
// C_ph, C_by).
// Lateral: the wheel acts on the rail head, h = torsion_centre_to_top above the torsion centre,
// where the flexible rail is softer than at its centre (its roll adds h·φ). The lateral coordinate
// is the head's lateral displacement, on the flexible track's static head stiffness: the
// compliance of y + h·φ under a lateral force at the head (F_y with the moment h·F_y about the
// torsion centre). The rest of the torsion moment (the vertical load's eccentricity, M_x − h·F_y)
// moves the head too: it enters as the head force F_y + β·(M_x − h·F_y), β the flexible track's
// head displacement per unit moment over that per unit head force, so the static head deflection
// under any (F_y, M_x) is the flexible one. Rail roll itself is not a coordinate (φ = 0 is reported
// and the contact translates the rail profile by the head displacement). State: per load point
// [y_head, z].
//
// rigid: no track coordinates; the rails do not move.
#include <memory>
#include <string>
#include <vector>

#include "model/track/flexible_track.hpp"
#include "model/track/track_model.hpp"
#include "model/track/track_parameters.hpp"

namespace ttdyn::track {

class EquivalentTrack final : public TrackModel {
 public:
  // `d` is the discretization of the flexible model used for the point stiffness.
  EquivalentTrack(const TrackParameters& p, const TrackDiscretization& d);

  Eigen::Index dofs() const override { return 2 * Eigen::Index(points_.size()); }
  void set_load_points(const std::vector<LoadPoint>& points) override;
  int load_point_count() const override { return static_cast<int>(points_.size()); }
  void set_load(int j, const PointLoad& load) override { loads_[j] = load; }
  kinematics::Motion rail_motion(int j, const ConstVecRef& x, const ConstVecRef& v) const override;
  void accelerations(double t, const ConstVecRef& x, const ConstVecRef& v, VecRef a) override;
  // The co-moving mass under the head force F_y + β·(M_x − h·F_y); φ does not move; each load
  // point has its own mass (zero for j ≠ l).
  Eigen::Matrix3d point_inverse_mass(int j, int l) const override;
  double highest_omega() const override;
  std::string highest_mode_name() const override { return "equivalent rail mass on its spring"; }
  double highest_mode_damping_ratio() const override;
  StaticSolveReport static_equilibrium(double t, VecRef x) override;

  double mass() const { return mass_; }
  double vertical_stiffness(int j) const { return kz_[j]; }
  double lateral_stiffness(int j) const { return ky_[j]; }  // at the rail head
  // β of the head force: head displacement per unit torsion moment / per unit head force [1/m].
  double lateral_moment_coupling(int j) const { return moment_coupling_[j]; }
  double vertical_damping() const { return cz_; }
  double lateral_damping() const { return cy_; }

 private:
  double head_force(std::size_t j) const;  // lateral force at the head equivalent to the loads

  TrackParameters p_;
  TrackDiscretization d_;
  double mass_ = 0.0, cz_ = 0.0, cy_ = 0.0;
  std::vector<LoadPoint> points_;
  std::vector<PointLoad> loads_;
  std::vector<double> kz_, ky_, moment_coupling_;
};

class RigidTrack final : public TrackModel {
 public:
  Eigen::Index dofs() const override { return 0; }
  void set_load_points(const std::vector<LoadPoint>& points) override { n_ = static_cast<int>(points.size()); }
  int load_point_count() const override { return n_; }
  void set_load(int, const PointLoad&) override {}
  kinematics::Motion rail_motion(int, const ConstVecRef&, const ConstVecRef&) const override { return {}; }
  void accelerations(double, const ConstVecRef&, const ConstVecRef&, VecRef) override {}
  Eigen::Matrix3d point_inverse_mass(int, int) const override { return Eigen::Matrix3d::Zero(); }
  double highest_omega() const override { return 0.0; }
  std::string highest_mode_name() const override { return "rigid track (no modes)"; }
  double highest_mode_damping_ratio() const override { return 0.0; }
  StaticSolveReport static_equilibrium(double, VecRef) override { return {}; }

 private:
  int n_ = 0;
};

enum class TrackOption { flexible, equivalent, rigid };

// "flexible" | "equivalent" | "rigid"; anything else throws std::invalid_argument naming `key`.
TrackOption parse_track_option(const std::string& text, const std::string& key = "track.option");

// One factory for the three options; `flex` applies to the flexible track only.
std::unique_ptr<TrackModel> make_track(TrackOption option, const TrackParameters& p,
                                       const TrackDiscretization& d,
                                       const FlexibleTrackOptions& flex = {});

}  // namespace ttdyn::track
