#pragma once
// The connection set between two adjacent car bodies (docs/model.md §5, paper §2.2): the tight-lock
// coupler (axial, Eq. (8) corrected), the left and right inter-vehicle dampers (axial, Eq. (9)
// corrected) and the vestibule diaphragm (linear 6-DOF spring).
//
// Frames: each car body's coordinates are relative to the track frame at its own position s,
// measured from its chord reference (it rests on the chord between its bogies,
// model/vehicle/track_frame_pose.hpp). The two bodies sit 25 m apart, so on a curve their frames
// differ by a yaw of 25·κ (42 mrad on R = 600 m), an offset and the cant difference. All
// attachment points are carried into ONE frame, the front body's track frame, with the exact pose
// of the rear frame in it (R_AB = Rx(φ_A)ᵀ·Rz(ψ_B − ψ_A)·Rx(φ_B) and the origin), and every
// element's deflection is measured from its free geometry on straight, level track, where the
// two frames differ by a translation along x only. So a curve does load the connection: the
// diaphragm in yaw by 25·κ, the inter-car dampers' end stops by the ≈ ±50 mm their length changes
// on R = 600 m (a real stroke: the stop sits at a fixed stroke from the straight-track length),
// the coupler by the pivots' geometric length change beyond its slack. Only each body's
// symmetric chord offset is a choice of coordinates and is kept out (through the references).
// The element rates include the frame rates (v·dR/ds, v·dO/ds, the references' rates).
//
// Attachment points (docs/model.md §5 and the crh380a-intercar set): coupler pivots `pivot_inset`
// inside each body end at `pivot_height`; dampers at the body ends (x = ±body_length/2),
// y = ±lateral_offset, at `damper.height`; the diaphragm at the middle of the gap (half the car
// spacing from each centre: on a circle the two bodies' tangents meet there, so its two points
// coincide to O(κ³) in the nominal state) at `diaphragm_height` (a geometric choice of this
// code, default the car-body CG height; the parameter set does not give one).
#include <Eigen/Core>
#include <array>

#include "model/coupling/axial_element.hpp"
#include "model/coupling/diaphragm.hpp"
#include "model/coupling/intercar_parameters.hpp"
#include "model/line/alignment.hpp"
#include "model/vehicle/track_frame_pose.hpp"

namespace ttdyn::coupling {

// Motion of one car body in its own track frame, about its CG (small rotations).
struct CarBodyMotion {
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), theta = Eigen::Vector3d::Zero();
  Eigen::Vector3d du = Eigen::Vector3d::Zero(), dtheta = Eigen::Vector3d::Zero();
};

// The rear body's track frame seen from the front body's track frame, with its time rates and
// the two bodies' chord references (each in its own frame).
struct ConnectionFrame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // rear-frame vector → front-frame vector
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // rear frame's origin in the front frame
  double separation = 0.0;  // s_rear − s_front (< 0): the origin on straight track is (separation, 0, 0)
  Eigen::Matrix3d dR_dt = Eigen::Matrix3d::Zero();
  Eigen::Vector3d dorigin_dt = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();  // small rotation vector of R
  Eigen::Vector3d rotation_rate = Eigen::Vector3d::Zero();  // its time rate
  Eigen::Vector3d front_reference = Eigen::Vector3d::Zero(), front_reference_rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d rear_reference = Eigen::Vector3d::Zero(), rear_reference_rate = Eigen::Vector3d::Zero();
};
// From the exact pose of the frames at s_front and s_rear (speed: the common speed along the
// line; references: the bodies' chord offsets, zero for bodies on their track points).
ConnectionFrame connection_frame(const vehicle::TrackFramePose& pose, double s_front, double s_rear,
                                 double speed, const vehicle::ChordOffset& front_reference,
                                 const vehicle::ChordOffset& rear_reference);
// Convenience for tests and tools: bodies at rest on their track points.
ConnectionFrame connection_frame(const line::Alignment& line, double s_front, double s_rear);

struct AxialElementState {
  double length = 0.0;      // current, m
  double nominal = 0.0;     // free length: on straight, level track with both bodies at rest, m
  double elongation = 0.0;  // ΔX = length − nominal, m (> 0 apart)
  double rate = 0.0;        // ΔV, m/s
  double force = 0.0;       // N, > 0 tension
  // Angles of the element to each body (rad): lateral (in the body's x–y plane, > 0 toward +y
  // of that body at the far end) and vertical (> 0 toward +z, i.e. down), measured from the
  // body's own longitudinal axis pointing at the other car.
  double lateral_angle_front = 0.0, vertical_angle_front = 0.0;
  double lateral_angle_rear = 0.0, vertical_angle_rear = 0.0;
};

// Power flows of one connection at one evaluation (W), for its energy balance (docs/model.md §5).
// The bodies' powers are those of the loads the connection applies (force·u̇ + moment·θ̇, each in
// that body's frame); the elements' rates are those of their own relative kinematics, which on a
// curve include the frames' relative motion: the share of the element forces' power that goes into
// that frame motion is `frame` (exactly zero on tangent track). Per evaluation
//   front + rear + frame + stored_rate + dissipation() = 0
// to round-off, and every damper's dissipation is ≥ 0 (a passive element).
struct ConnectionPower {
  double front = 0.0, rear = 0.0;  // delivered to the front and to the rear car body
  double frame = 0.0;              // delivered to the frames' relative motion
  double stored_rate = 0.0;        // dE/dt of the springs: coupler, damper end stops, diaphragm
  std::array<double, 2> damper_dissipation{};  // [left, right]: F_damp·ΔV ≥ 0
  double stored_energy = 0.0;      // E, J (closed forms of the spring laws)
  double diaphragm_energy = 0.0;   // its share of E, J
  double dissipation() const { return damper_dissipation[0] + damper_dissipation[1]; }
  double residual() const { return front + rear + frame + stored_rate + dissipation(); }
};

struct ConnectionLoads {
  // Loads about each body's CG, each in that body's own track frame.
  BodyLoad front, rear;
  AxialElementState coupler;
  std::array<AxialElementState, 2> damper{};  // [0] left (y < 0), [1] right
  Eigen::Vector3d diaphragm_deflection = Eigen::Vector3d::Zero();  // front frame, m, from straight
  Eigen::Vector3d diaphragm_rotation = Eigen::Vector3d::Zero();    // rad
  DiaphragmLoad diaphragm;  // on the front body, front frame
  ConnectionPower power;
};

class InterCarConnection {
 public:
  // cg heights: car-body CG heights above rail of the front and rear car (m).
  InterCarConnection(const InterCarParameters& p, double front_cg_height, double rear_cg_height);
  InterCarConnection(const InterCarParameters& p, double front_cg_height, double rear_cg_height,
                     double diaphragm_height);

  // Allocation-free. Leaves the previous contents of `out` overwritten completely.
  void evaluate(const ConnectionFrame& frame, const CarBodyMotion& front, const CarBodyMotion& rear,
                ConnectionLoads& out) const;

  const InterCarParameters& parameters() const { return p_; }
  // Attachment offsets from the CGs, in each body's frame (for tests and reports).
  const Eigen::Vector3d& coupler_front() const { return coupler_[0]; }
  const Eigen::Vector3d& coupler_rear() const { return coupler_[1]; }
  const Eigen::Vector3d& damper_front(int side) const { return damper_[side][0]; }
  const Eigen::Vector3d& damper_rear(int side) const { return damper_[side][1]; }
  const Eigen::Vector3d& diaphragm_front() const { return diaphragm_[0]; }
  const Eigen::Vector3d& diaphragm_rear() const { return diaphragm_[1]; }

 private:
  InterCarParameters p_;
  double h_front_, h_rear_;  // CG heights above rail
  std::array<Eigen::Vector3d, 2> coupler_;                 // [front, rear] offsets from the CG
  std::array<std::array<Eigen::Vector3d, 2>, 2> damper_;   // [side][front, rear]
  std::array<Eigen::Vector3d, 2> diaphragm_;
};

}  // namespace ttdyn::coupling
