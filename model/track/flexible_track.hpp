#pragma once
// The flexible three-layer ballast track (paper §2.3, §2.5, §2.6; docs/model.md §6):
//  * per rail, Timoshenko lateral and vertical bending and St-Venant torsion by modal synthesis
//    (rail_modal.hpp), hinged at both ends of the window;
//  * at each rail seat a fastener: two vertical springs/dampers of K_pv/2, C_pv/2 at ±e
//    (e = 0.075 m) restraining rail roll (K_pv·e² per seat), and a lateral spring/damper acting
//    h = 0.082 m below the torsion centre, so it couples rail lateral motion and roll
//    (lateral pad stretch = y_r − h·φ_r − Y_s, axes of docs/model.md §3);
//  * per sleeper, vertical free–free Euler modes (sleeper_modal.hpp) resting on a uniformly
//    distributed support along its length, the left half on the left ballast block and the right
//    half on the right one, and a rigid lateral mass on the lateral ballast spring K_by (Eq. (18));
//  * two ballast blocks per sleeper on the subgrade, with shear springs/dampers to the
//    neighbouring blocks along the track and between the left and the right block
//    (Eqs. (19)–(20)); beyond both ends of the window a fixed (static) block;
//  * the moving-support window (moving_window.hpp): sleepers and blocks travel backward at the
//    train speed, the chain is a ring that re-enters at the front in its static state. The pad
//    deformation rate is the rate seen by the travelling sleeper, ∂w/∂t − v·∂w/∂ξ.
// Rail deflections at all sleepers and the modal forces of all pad reactions use the shifted sine
// transform (sine_transform.hpp); the direct summation is selectable for tests and benchmarks.
//
// State layout: per rail (left, then right) [lateral q (NMY) | lateral w (NMY) | vertical q (NMZ) |
// vertical w (NMZ) | torsion q (NMT)], then per sleeper slot [vertical modes (NMS) | lateral Y_s |
// block left Z_bL | block right Z_bR]. All displacements are measured from the static state of the
// unloaded track.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "model/track/moving_window.hpp"
#include "model/track/rail_modal.hpp"
#include "model/track/sine_transform.hpp"
#include "model/track/sleeper_modal.hpp"
#include "model/track/station_sine_basis.hpp"
#include "model/track/track_model.hpp"
#include "model/track/track_parameters.hpp"

namespace ttdyn::track {

struct FlexibleTrackOptions {
  // Train speed [m/s] (≥ 0): the sleepers move backward through the window at this speed.
  // 0 gives the ground-fixed configuration of the analytic checks (docs/model.md §6, §10.4–10.6).
  double speed = 0.0;
  // Window position of sleeper slot 0 at t = 0 [m], in [0, d).
  double initial_offset = 0.0;
  // false: rails alone, hinged at the window ends, without fasteners or sleepers (Frýba check).
  bool supported = true;
  TransformMethod transform = TransformMethod::fast;
};

class FlexibleTrack final : public TrackModel {
 public:
  FlexibleTrack(const TrackParameters& p, const TrackDiscretization& d,
                FlexibleTrackOptions options = {});

  Eigen::Index dofs() const override { return dofs_; }
  void set_load_points(const std::vector<LoadPoint>& points) override;
  int load_point_count() const override { return static_cast<int>(points_.size()); }
  void set_load(int j, const PointLoad& load) override { loads_[j] = load; }
  // Moves load point j to window position xi (O(modes) std::sin, no allocation): a load
  // travelling over a ground-fixed rail. A point that shared its station (below) gets its own.
  void move_load_point(int j, double xi);
  // One point: the sums of rail_motions, in the same order (the same bits).
  kinematics::Motion rail_motion(int j, const ConstVecRef& x, const ConstVecRef& v) const override;
  // Every point in one pass over the modes (station_sine_basis.hpp).
  void rail_motions(const ConstVecRef& x, const ConstVecRef& v, kinematics::Motion* out) override;
  // Rail motion at any window position (O(modes) with std::sin; for tests and outputs).
  kinematics::Motion rail_motion_at(Rail rail, double xi, const ConstVecRef& x,
                            const ConstVecRef& v) const;

  void accelerations(double t, const ConstVecRef& x, const ConstVecRef& v, VecRef a) override;
  void after_step(double t, VecRef x, VecRef v) override;
  // Re-synchronizes the re-entry bookkeeping with time t (call when starting at t ≠ 0).
  void sync_window(double t) { last_wraps_ = window_.at(t).wraps; }

  // Diagonal: Σ_k Y_k(ξ_j)·Y_k(ξ_l), the same with Z_k and Φ_k, over the modes kept (the shapes
  // of the paper's Eqs. (13)–(15)); the section rotations and the sleepers carry no point load, so
  // they do not enter; zero when j and l are on different rails.
  Eigen::Matrix3d point_inverse_mass(int j, int l) const override;
  double highest_omega() const override;
  std::string highest_mode_name() const override;
  double highest_mode_damping_ratio() const override;
  // Every rail mode: the bending/shear pairs and the torsion modes of both rails (unit masses).
  void add_exact_modes(integrator::ExactLinearModes& modes, Eigen::Index offset) const override;
  // With the rail modes exact: the pads' explicit stiffness on the rail modes, the sleepers, the
  // ballast blocks.
  ModeBound highest_explicit_mode_with_exact_rails() const override;
  // The highest rail shear branch or torsion mode (every rail mode carries wheel loads).
  ModeBound highest_exact_loaded_mode() const override;

  StaticSolveReport static_equilibrium(double t, VecRef x) override;

  // Generalized forces (loads − K·x − C·v, including the convective pad rate at `speed`) at time
  // t; accelerations() is this divided by the generalized masses.
  void generalized_forces(double t, const ConstVecRef& x, const ConstVecRef& v, double speed,
                          bool with_loads, VecRef f);
  // Vertical pad force of every rail seat of one rail, ordered by window index (rear to front),
  // from the last accelerations() call [N, rail pushed down on the sleeper positive].
  const std::vector<double>& seat_vertical_forces(Rail r) const { return rz_[idx(r)]; }

  // Structure and layout, for outputs and tests.
  const TrackParameters& parameters() const { return p_; }
  const TrackDiscretization& discretization() const { return d_; }
  const TimoshenkoModalFamily& lateral_bending() const { return lat_; }
  const TimoshenkoModalFamily& vertical_bending() const { return ver_; }
  const TorsionModalFamily& torsion() const { return tor_; }
  const SleeperModal& sleeper_modes() const { return sm_; }
  const MovingWindow& window() const { return window_; }
  int sleepers() const { return n_; }
  Eigen::Index lateral_q(Rail r) const { return rail_base(r); }
  Eigen::Index lateral_w(Rail r) const { return rail_base(r) + my_; }
  Eigen::Index vertical_q(Rail r) const { return rail_base(r) + 2 * my_; }
  Eigen::Index vertical_w(Rail r) const { return rail_base(r) + 2 * my_ + mz_; }
  Eigen::Index torsion_q(Rail r) const { return rail_base(r) + 2 * my_ + 2 * mz_; }
  // First coordinate of sleeper slot s; +NMS lateral, +NMS+1 left block, +NMS+2 right block.
  Eigen::Index slot_base(int s) const { return sleeper_base_ + Eigen::Index(s) * slot_size_; }
  // Generalized mass of every coordinate (1 for modal coordinates).
  const Vec& masses() const { return mass_; }

 private:
  static int idx(Rail r) { return r == Rail::left ? 0 : 1; }
  Eigen::Index rail_base(Rail r) const { return idx(r) * rail_size_; }
  // The rail-side parts of the pad forces at every seat of both rails, synthesized directly from
  // modal combinations (they are linear in the rail motion): vz_ = K_pv·z_r + C_pv·ż_r,
  // vy_ = K_pl·(y_r − h·φ_r) + C_pl·(ẏ_r − h·φ̇_r), vt_ = e²·(K_pv·φ_r + C_pv·φ̇_r), where a rate
  // is the one seen by the travelling sleeper, Σ amp·(q̇·sin − speed·λ·q·cos).
  void synthesize_pad_fields(const ConstVecRef& x, const ConstVecRef& v, double speed,
                             double offset);
  // Sleeper and block forces and the pad reactions rz_, ry_, rt_ of every seat (NS: see .cpp).
  // [Ling Eq. 18] sleeper lateral; [Ling Eq. 19] [Ling Eq. 20] left and right ballast blocks.
  template <int NS>
  void sleeper_forces(const MovingWindow::Geometry& g, const ConstVecRef& x, const ConstVecRef& v,
                      VecRef f);
  // The static solve's steps (flexible_track_static.cpp): K·p by a force evaluation, and the
  // block preconditioner.
  void apply_stiffness(double t, const Vec& p, Vec& out);
  void apply_preconditioner(const Vec& r, Vec& z) const;
  void build_preconditioner();

  TrackParameters p_;
  TrackDiscretization d_;
  FlexibleTrackOptions opt_;
  int n_ = 0, my_ = 0, mz_ = 0, mt_ = 0, ns_ = 0;
  Eigen::Index rail_size_ = 0, sleeper_base_ = 0, slot_size_ = 0, dofs_ = 0;
  TimoshenkoModalFamily lat_, ver_;
  TorsionModalFamily tor_;
  int mmax_ = 0;  // max(my_, mz_, mt_): one transform serves all families (same grid and sines)
  Vec lambda_;    // kπ/l_r, k = 1..mmax_
  ShiftedSineTransform tr_;
  SleeperModal sm_;
  MovingWindow window_;
  long last_wraps_ = 0;

  // Sleeper-side constants.
  Vec seat_shape_[2];            // mode shapes at the left / right rail seat
  Eigen::MatrixXd kb_ss_, cb_ss_;  // distributed ballast support projected on the modes
  std::vector<double> sleeper_k_, sleeper_c_;  // kb_ss_ + modal stiffness, cb_ss_; row-major
  Vec kb_int_[2], cb_int_[2];     // coupling of the modes to the left / right block
  double k_shear_ = 0.0, c_shear_ = 0.0;
  Vec mass_, inv_mass_;

  // Load points and their stations: the distinct window positions, where the sine basis is kept
  // once for the three families and both rails (the mass-normalized shape of family f at point j
  // is amp_f·basis at station_of_[j]).
  std::vector<LoadPoint> points_;
  std::vector<PointLoad> loads_;
  std::vector<int> station_of_;
  StationSineBasis basis_;
  // Mode k's row of the reads: [family y, z, φ][rail][x, v] (zero beyond a family's modes).
  void gather_read_panel(const ConstVecRef& x, const ConstVecRef& v);
  // The rail families in the wheel points' order (0 lateral y, 1 vertical z, 2 torsion φ): their
  // shape amplitudes, mode counts and first coordinates on rail r.
  std::array<double, 3> family_amplitudes() const {
    return {lat_.shape_amplitude(), ver_.shape_amplitude(), tor_.shape_amplitude()};
  }
  std::array<int, 3> family_modes() const { return {my_, mz_, mt_}; }
  std::array<Eigen::Index, 3> family_bases(Rail r) const {
    return {lateral_q(r), vertical_q(r), torsion_q(r)};
  }
  // The modal loads of all point loads, added to f (the right-hand sides of Eqs. (10)–(12)).
  void add_point_loads(VecRef f);

  // Scratch (preallocated).
  std::vector<double> vz_[2], vy_[2], vt_[2];
  std::vector<double> rz_[2], ry_[2], rt_[2];
  // Modal sine / cosine coefficients of vz_, vy_, vt_ ([family][rail], family 0 z, 1 y, 2 φ).
  std::vector<double> coef_s_[3][2], coef_c_[3][2], modal_f_[2];
  // The point reads' and loads' panels (StationSineBasis layouts).
  std::vector<double> read_panel_, read_out_, load_in_, load_out_;

  // Static-solve preconditioner: rail 2×2 blocks and one dense factor for every sleeper slot.
  Vec pre_lat_a_, pre_ver_a_, pre_tor_;
  Eigen::MatrixXd slot_inverse_;
};

}  // namespace ttdyn::track
