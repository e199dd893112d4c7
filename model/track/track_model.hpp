#pragma once
// The interface the coupled train–track system uses (docs/model.md §6): vehicle-agnostic point loads at
// fixed positions of the moving window, rail motion queried at the same points, the track's own
// state vectors and their accelerations in the form of the Zhai integrator's System concept
// (model/integrator/zhai_explicit.hpp), the highest frequency for the Δt check, and static
// equilibrium. The flexible three-layer track, the `equivalent` and the `rigid` options implement
// it (flexible_track.hpp, equivalent_track.hpp, rigid_track.hpp).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/integrator/exact_linear_modes.hpp"
#include "model/kinematics/motion.hpp"

namespace ttdyn::track {

using Vec = Eigen::VectorXd;
using VecRef = Eigen::Ref<Vec>;
using ConstVecRef = Eigen::Ref<const Vec>;

enum class Rail { left = 0, right = 1 };

// A point where a load acts on a rail: `xi` is the window coordinate [m] from the rear end
// (0 ≤ ξ ≤ l_r), x forward.
struct LoadPoint {
  Rail rail = Rail::left;
  double xi = 0.0;
};

// Load on the rail at a load point, in track axes (docs/model.md §3: y right, z down): vertical force
// Fz [N] (downward positive), lateral force Fy [N] (positive to the right), moment Mx [N·m] about
// the x axis through the rail's torsion centre.
struct PointLoad {
  double Fz = 0.0, Fy = 0.0, Mx = 0.0;
};

struct StaticSolveReport {
  int iterations = 0;
  double relative_residual = 0.0;
};

class TrackModel {
 public:
  virtual ~TrackModel() = default;

  // Number of generalized coordinates (the track's part of the system state).
  virtual Eigen::Index dofs() const = 0;

  // Setup (may allocate): the points where loads act and motion is queried.
  virtual void set_load_points(const std::vector<LoadPoint>& points) = 0;
  virtual int load_point_count() const = 0;
  // Per step (no allocation): the current load at point j.
  virtual void set_load(int j, const PointLoad& load) = 0;
  // Rail motion at load point j (its torsion centre, at the fixed window point): pose and rate
  // y, z, roll (kinematics/motion.hpp; x and yaw 0).
  virtual kinematics::Motion rail_motion(int j, const ConstVecRef& x, const ConstVecRef& v) const = 0;
  // Per step (no allocation): out[j] = rail_motion(j, x, v) for every load point, bit for bit;
  // a track may read all its points in one pass (out holds load_point_count() entries).
  virtual void rail_motions(const ConstVecRef& x, const ConstVecRef& v, kinematics::Motion* out) {
    for (int j = 0; j < load_point_count(); ++j) out[j] = rail_motion(j, x, v);
  }

  // The System concept of the Zhai integrator: a = M⁻¹(loads − K·x − C·v) at time t. No
  // allocation.
  virtual void accelerations(double t, const ConstVecRef& x, const ConstVecRef& v, VecRef a) = 0;
  // After each accepted step: discrete events of the moving window (sleepers re-entering at the
  // front in their static state). Default: none.
  virtual void after_step(double /*t*/, VecRef /*x*/, VecRef /*v*/) {}

  // The rail's instantaneous response at load point j to a load at point l: d(ÿ, z̈, φ̈)_j /
  // d(F_y, F_z, M_x)_l, the accelerations of the rail motion's (y, z, roll) per unit PointLoad before any
  // spring or damper of the track reacts — the high-frequency limit of the (transfer) mobility
  // (×iω). For modal rails the sum over the modes of the mass-normalised shapes at the two points;
  // zero for points on different rails and where the rail does not move (rigid). The time-step
  // guard puts the contact's stiffness and creep damping on it (docs/model.md §8).
  virtual Eigen::Matrix3d point_inverse_mass(int j, int l) const = 0;

  // Highest natural angular frequency [rad/s] (a safe estimate), what it belongs to, and an upper
  // estimate of its damping ratio, for integrator::require_stable_time_step.
  virtual double highest_omega() const = 0;
  virtual std::string highest_mode_name() const = 0;
  virtual double highest_mode_damping_ratio() const = 0;
  // Throws std::invalid_argument when dt is beyond the explicit method's stability limit.
  void check_time_step(double dt) const;

  // The modal-exact scheme (docs/model.md §8): the coordinates this track lets the integrator
  // propagate exactly (its segment starts at `offset` in the system state), and the highest
  // frequency of what then stays explicit, as above. Default: none, so the explicit bound is the
  // one above.
  virtual void add_exact_modes(integrator::ExactLinearModes& /*modes*/, Eigen::Index /*offset*/) const {}
  struct ModeBound {
    double omega = 0.0, zeta = 0.0;
    std::string name;
  };
  virtual ModeBound highest_explicit_mode_with_exact_rails() const {
    return {highest_omega(), highest_mode_damping_ratio(), highest_mode_name()};
  }
  // The highest of the exactly propagated modes that a wheel load excites (omega 0: none). A load
  // taken explicitly from the step reverses its effect on a mode with ω·Δt > π (the exact
  // response to a held load's impulse is sin(ω·Δt)/ω), so a damping load such as the contact's
  // creep then feeds it: the guard keeps that mode below ω·Δt = π.
  virtual ModeBound highest_exact_loaded_mode() const { return {}; }

  // Static displacement under the current loads at time t (window geometry of t), velocities 0.
  virtual StaticSolveReport static_equilibrium(double t, VecRef x) = 0;
};

}  // namespace ttdyn::track
