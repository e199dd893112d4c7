#pragma once
// One car of the paper's vehicle model (§2.1, docs/model.md §4): car body, two bogie frames, four
// wheelsets, 6 DOF each = 42 DOF, plus one internal state per Maxwell damper. Equations of motion
// (paper Eqs. (1)–(3), erratum docs/model.md §14: the wheelset roll equation uses the contact roll moment
// M_wrx) are Newton–Euler for small rotations about each CG, each body in the track frame at its
// own position s = s0 + v·t + s_offset, measured from the body's chord reference c(s) (a car
// body rests on the chord between its bogies, a bogie on the chord between its wheelsets:
// track_frame_pose.hpp), with the frame loads of curves:
//   lateral  M·(g·sin φ_se − v²κ·cos φ_se) − M·h_cg·φ̈_se,   vertical M·(g·cos φ_se + v²κ·sin φ_se),
//   roll     −I_x·φ̈_se,   yaw −I_z·v²·dκ/ds,   and −M·v²·c'' (the reference's own acceleration),
// and for the wheelsets the gyroscopic terms of the spin ω_y = −v/r0 + β̇ (axisymmetric wheelset,
// I_x = I_z, axle frame rotating with roll and yaw):
//   I_x·φ̈ = M_x + I_y·ω_y·(ψ̇ + v·κ),   I_z·ψ̈ = M_z − I_y·ω_y·(φ̇ + v·dφ_se/ds).
// Static preloads make the zero state an equilibrium on tangent track: air springs carry Mc·g/4
// each, primary springs (Mc/2 + Mb)·g/4 each, and the contact model carries the rest (its zero
// state must load each wheel with P0 = total weight/8, as LinearConicalContact does when its
// static_load is P0).
//
// State layout: body i (0 car body, 1–2 bogies front/rear, 3–6 wheelsets front to rear) owns
// x[6i + Dof]; Maxwell damper states follow at 42 + k. The class satisfies the System concept of
// model/integrator/zhai_explicit.hpp and does not allocate in accelerations().
#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "model/line/alignment.hpp"
#include "model/vehicle/force_element.hpp"
#include "model/vehicle/rigid_body.hpp"
#include "model/vehicle/track_frame_pose.hpp"
#include "model/vehicle/vehicle_parameters.hpp"
#include "model/vehicle/wheelset_contact.hpp"

namespace ttdyn::vehicle {

// The rails under a car's four wheelsets, [k = 0..3 front to rear][kLeft/kRight]: data from the
// coupled system, which knows the track (model/vehicle/wheelset_contact.hpp, WheelsetRails).
inline constexpr int kWheelsetsPerCar = 4;  // two bogies of two wheelsets (paper §2.1)
using CarRails = std::array<WheelsetRails, kWheelsetsPerCar>;
inline constexpr CarRails kStillRails{};  // a rigid, undeflected track

struct CarRunning {
  double speed = 0.0;           // m/s, constant (paper: M_TB = 0)
  double s0 = 0.0;              // track position of the car centre at t = 0, m
  int first_wheelset_index = 0; // WheelsetMotion::index of this car's wheelset 1
};

class Car {
 public:
  using Vec = Eigen::VectorXd;
  static constexpr int kBodies = 7;
  static constexpr int kBodyDofs = kBodies * kDofPerBody;  // 42
  static constexpr int kCarBody = 0;
  static int bogie(int k) { return 1 + k; }      // k = 0 front, 1 rear
  static int wheelset(int k) { return 3 + k; }   // k = 0..3 front to rear
  static int dof(int body, int d) { return body * kDofPerBody + d; }

  // The alignment and contact must outlive the car.
  Car(const VehicleParameters& p, const line::Alignment& line, WheelsetContact& contact,
      CarRunning run);
  // The car keeps a reference to the alignment: a temporary would dangle.
  Car(const VehicleParameters&, line::Alignment&&, WheelsetContact&, CarRunning) = delete;

  Eigen::Index size() const { return kBodyDofs + static_cast<Eigen::Index>(maxwell_.size()); }
  // The seven bodies' equations of motion: [Ling Eq. 1] [Ling Eq. 2] [Ling Eq. 3], with the
  // wheelsets' contact on `rails` (passed to the contact as they are).
  // x, v, a may be segments of a larger (train) state: Eigen::Ref binds to them without copying.
  void accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                     Eigen::Ref<Vec> a, const CarRails& rails);
  // On still rails (kStillRails): the System concept of model/integrator/zhai_explicit.hpp.
  void accelerations(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                     Eigen::Ref<Vec> a) {
    accelerations(t, x, v, a, kStillRails);
  }

  // Loads from outside the car (couplers, inter-car dampers, wind, …) on a body, in its track
  // frame at its CG, added in the next accelerations() calls until changed. A train assembly sets
  // them before each call; they start at zero.
  BodyLoad& external_load(int body) { return external_[body]; }

  // Generalised inertia of every state entry (mass, inertia; c1/K_s for Maxwell states, so that
  // inertia·a is a force for bodies and the damper's velocity mismatch for Maxwell states).
  const Vec& inertia() const { return inertia_; }
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  const VehicleParameters& parameters() const { return p_; }
  const CarRunning& running() const { return run_; }
  double body_track_position(int body, double t) const {
    return run_.s0 + run_.speed * t + bodies_[body].s_offset;
  }
  double weight() const { return p_.total_mass() * p_.gravity; }

  // The track frames of the bodies at time t: each body's frame state, the exact pose of each
  // connected pair's frames (car body–bogie, bogie–wheelset) and the chord references. Called by
  // accelerations(); public so that a train can read the car body's reference before it.
  // Allocation-free; repeated calls at the same t reuse the last result.
  void update_frames(double t);
  const ChordOffset& chord_reference(int body) const { return chord_[body]; }
  const line::AlignmentState& frame(int body) const { return frame_[body]; }
  // Pose of body_b's frame in body_a's for a connected pair (last update_frames()).
  const FramePair& frame_pair(int body_a, int body_b) const {
    return pairs_[pair_index_[body_a][body_b]];
  }

  // Linear ramp only: applies the frames' cant-rate jumps crossed between t0 and t1 as velocity
  // changes of every body (roll rate −v·Δφ'_se, lateral rate −h_cg·v·Δφ'_se: the bodies keep their
  // absolute motion while their frames change rotation rate). Call after each integrator step
  // with the integrator's v (x_mut/v_mut). No-op for the half-cosine ramp.
  void apply_frame_velocity_jumps(double t0, double t1, Eigen::Ref<Vec> v) const;

  // Acceleration (track frame of the body) of a point at offset rho from a body's CG, from a state
  // acceleration vector a (e.g. the car-body floor above a bogie centre:
  // body kCarBody, rho = (±half_bogie_distance, 0, cg_height − floor_height)).
  static Vec3 point_acceleration(Eigen::Ref<const Vec> a, int body, const Vec3& rho) {
    const int o = dof(body, 0);
    return vehicle::point_acceleration(Vec3(a[o], a[o + 1], a[o + 2]),
                                       Vec3(a[o + 3], a[o + 4], a[o + 5]), rho);
  }

  // Diagnostics of the last accelerations() call (for channels).
  struct ElementForce {
    std::string name;
    // Force on body A in A's frame (N), including the static preload; single-axis elements fill
    // their axis only; the anti-roll bar gives its roll moment (N·m) in value[0].
    Vec3 value = Vec3::Zero();
  };
  const std::vector<ElementForce>& element_forces() const { return element_out_; }
  // What the contact returned for wheelset k (0–3), the loads on its rails included.
  const WheelsetContactForces& contact(int k) const { return contact_out_[k]; }
  const BodyLoad& body_load(int body) const { return loads_[body]; }

  // Counts of the element kinds (for tests and reports).
  const std::vector<SpringDamper>& springs() const { return springs_; }
  const std::vector<BilinearDamper>& dampers() const { return dampers_; }
  const std::vector<BumpStop>& bump_stops() const { return stops_; }
  const std::vector<AntiRollBar>& anti_roll_bars() const { return bars_; }
  // The fastest Maxwell relaxation rate K_s/C2 (1/s), for the stability estimate.
  double fastest_maxwell_rate() const;
  // Largest stable Zhai Δt (docs/model.md §8): the linearised car at state (x, v) at time t (exact
  // amplification matrix, model/vehicle/linearization.hpp), and — because a linearisation about
  // rest sees the bilinear dampers on their stiff C1 branch — also each Maxwell element on its
  // C2 branch, a critically damped double pole at K_s/C2. The smaller limit wins.
  struct StepLimit {
    double dt_limit = 0.0;
    double omega_max = 0.0, zeta = 0.0;  // highest pole of the linearisation
    double maxwell_rate = 0.0, maxwell_dt_limit = 0.0;
    std::string governed_by;  // "linearised car" or the Maxwell element's name
    // The linearised car's fastest-growing pole (TimeStepEstimate): rate 1/s, |Im λ| rad/s and
    // the state entry dominating its mode (−1 unless growth > kUnstableGrowthRate).
    double growth = 0.0, growth_omega = 0.0;
    Eigen::Index growing_dof = -1;
  };
  StepLimit step_limit(double t, const Vec& x, const Vec& v, const CarRails& rails = kStillRails);
  // What the contact sees of wheelset k (0–3) at (t, x, v): its motion in its track frame.
  WheelsetMotion wheelset_motion(int k, double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v);

 private:
  // Construction, in order: the seven bodies, then per bogie its secondary suspension and its two
  // wheelsets' primary suspensions, the connected pairs, the Maxwell states, the mass matrix.
  void build();
  void add_bodies();
  void add_secondary_suspension(int kb);
  void add_primary_suspension(int kb, int kw);
  void connect_pairs();
  void add_maxwell_states();
  void fill_inertia();
  // The steps of accelerations().
  void gather_kinematics(Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v);
  void apply_suspension(Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a);
  void apply_contact(double t, Eigen::Ref<const Vec> x, Eigen::Ref<const Vec> v,
                     const CarRails& rails);
  void newton_euler(Eigen::Ref<const Vec> v, Eigen::Ref<Vec> a) const;

  VehicleParameters p_;
  const line::Alignment& line_;
  WheelsetContact& contact_;
  CarRunning run_;
  std::vector<RigidBody> bodies_;
  std::vector<SpringDamper> springs_;
  std::vector<BilinearDamper> dampers_;
  std::vector<int> maxwell_;  // indices into dampers_ of the Maxwell elements
  std::vector<BumpStop> stops_;
  std::vector<AntiRollBar> bars_;
  Vec inertia_;
  // Work space (sized in the constructor).
  std::array<BodyKinematics, kBodies> kin_{};
  std::array<BodyLoad, kBodies> loads_{};
  std::array<BodyLoad, kBodies> external_{};
  std::array<line::AlignmentState, kBodies> frame_{};
  // The six connected pairs (car body–bogie k, bogie k–its wheelsets) and their frame poses.
  static constexpr int kPairs = 6;
  std::array<std::array<int, 2>, kPairs> pair_bodies_{};
  std::array<std::array<int, kBodies>, kBodies> pair_index_{};
  std::array<FramePair, kPairs> pairs_{};
  std::array<ChordOffset, kBodies> chord_{};
  double frames_time_ = std::numeric_limits<double>::quiet_NaN();
  std::array<WheelsetContactForces, kWheelsetsPerCar> contact_out_{};
  std::vector<ElementForce> element_out_;
};

}  // namespace ttdyn::vehicle
