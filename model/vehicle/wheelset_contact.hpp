#pragma once
// The vehicle's view of wheel–rail contact: one call per wheelset and evaluation, allocation-free,
// a function of its arguments: (t, the wheelset's motion, the two rails' motion) → (the force and
// moment on the wheelset, the loads on the rails). The vehicle supplies the wheelset's motion
// relative to the track frame at its own position s (docs/model.md §3 axes: x forward, y right,
// z down; roll φ about x, yaw ψ about z) and passes the rails' motion through as plain data
// (it knows no track); the contact model returns the resultant force and moment on the wheelset
// at its centre of gravity in that frame, per-wheel quantities for the output channels, and the
// reaction of each wheel on its rail for the track. Irregularities are the contact model's
// business (it may hold a reference to the excitation).
//
// Implementations: LinearConicalContact (linear_conical_contact.hpp, for tests and checks); the
// profile-based contact (model/contact/) is adapted to this interface.
#include <array>

#include "model/kinematics/motion.hpp"

namespace ttdyn::vehicle {

enum Side : int { kLeft = 0, kRight = 1 };

struct WheelsetMotion {
  int index = 0;      // wheelset number within the train's contact model (0-based)
  double s = 0.0;     // track position of the wheelset centre, m
  double speed = 0.0; // forward speed v, m/s (> 0)
  double curvature = 0.0;  // κ at s, 1/m (the frame's yaw rate is v·κ)
  double cant_angle = 0.0; // φ_se at s, rad
  // Displacement relative to the track frame (from the static state) and its rate: x, y, z,
  // roll, yaw (model/kinematics/motion.hpp).
  kinematics::Pose pose;
  kinematics::Rate rate;
  // Spin: ω_y = −v/r0 + spin_rate_perturbation (rolling forward has ω_y < 0 with y to the right).
  double spin_rate_perturbation = 0.0;  // rad/s
};

// How much of the track irregularity (model/excitation/irregularity.hpp) the wheels see: 1 = as
// given. Only the coupled static solution uses less (model/system/coupled_static.hpp): it raises
// the vertical part from 0 to 1 and holds the lateral part at 0 while the train settles on an
// irregular track.
struct IrregularityScale {
  double vertical = 1.0;
  double lateral = 1.0;
};

// What one wheelset rolls on: each rail's cross-section at its wheel, [kLeft] and [kRight] (y, z,
// roll and their rates about the torsion centre, model/kinematics/motion.hpp, from the static state
// of the unloaded track), and the share of the irregularity laid on top of them. Default: still,
// undeflected rails (a rigid track) with the whole irregularity.
struct WheelsetRails {
  std::array<kinematics::Motion, 2> side{};
  IrregularityScale irregularity{};

  const kinematics::Motion& operator[](int s) const { return side[static_cast<std::size_t>(s)]; }
  kinematics::Motion& operator[](int s) { return side[static_cast<std::size_t>(s)]; }
};

// Load of one wheel on its rail (track frame), for the track model.
struct RailLoad {
  std::array<double, 3> force{};  // N, on the rail
  double torsion_moment = 0.0;    // N·m about +x at the rail's torsion centre
  double x = 0.0;                 // contact point's longitudinal offset from the axle, m
};

struct WheelContact {
  double P = 0.0;        // normal (vertical) wheel–rail force, N, ≥ 0
  double Q = 0.0;        // lateral force of the wheel on the rail, N, > 0 toward the field side
  double creep_x = 0.0;  // longitudinal creep force on the wheel, N (track x)
  double creep_y = 0.0;  // lateral creep force on the wheel, N (track y)
  double spin_moment = 0.0;  // creep spin moment on the wheel about the contact normal, N·m
  double contact_y = 0.0;    // lateral position of the contact point relative to the nominal one
                             // on the wheel tread, m (track y)
  double separation = 0.0;   // > 0 when the wheel has lifted off (gap, m); ≤ 0 in contact
  int patches = 0;           // contact patches carrying load (tread, flange: multi-point contact)
  double flange_force = 0.0; // normal force on the flange patch, N (0 without flange contact)
  // The wheel's reaction on its rail (action = −reaction, docs/model.md §14); zero where the
  // contact model treats the rails as fixed (LinearConicalContact).
  RailLoad on_rail;
};

struct WheelsetContactForces {
  // On the wheelset at its CG, track frame: force (x, y, z) N and moment (x, y, z) N·m.
  std::array<double, 3> force{};
  std::array<double, 3> moment{};
  std::array<WheelContact, 2> wheel{};  // [kLeft], [kRight]
};

class WheelsetContact {
 public:
  virtual ~WheelsetContact() = default;
  // Must not allocate; called once per wheelset per evaluation of the equations of motion.
  // `out` is overwritten and depends on the arguments only (an implementation may count
  // diagnostics, never read them back).
  virtual void evaluate(double t, const WheelsetMotion& m, const WheelsetRails& rails,
                        WheelsetContactForces& out) = 0;
  // Upper bound of the contact's vertical stiffness per wheel (N/m) near the static state, for
  // the time-step stability estimate; 0 if unknown.
  virtual double vertical_stiffness_bound() const = 0;
};

}  // namespace ttdyn::vehicle
