#pragma once
// The wheel–rail contact as the rail sees it (docs/model.md §8, the time-step guard): its
// stiffness and damping on the rail's (y, z, φ) at one wheel, linearised about a state, and the
// largest explicit step for that contact acting on the rail's point inverse mass
// (track::TrackModel::point_inverse_mass). The wheelset is held (≈ 1.8 t against a rail-head
// point of a few kg with 1000 modes): what bounds Δt is the lateral creep force acting as a
// damper f22/v, and the Hertz spring, on the rail point.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/system/profile_wheelset_contact.hpp"
#include "model/vehicle/wheelset_contact.hpp"

namespace ttdyn::system {

// K = −∂F/∂q, C = −∂F/∂q̇ with F = (F_y, F_z, M_x) the load on the rail (track axes, moment about
// the torsion centre) and q = (y, z, φ) the rail's motion at the wheel (kinematics::Motion).
struct ContactOnRail {
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();  // N/m, N, N·m/rad …
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();    // N·s/m …
};

// By central differences of ProfileWheelsetContact::evaluate in the rail motion of wheel `side`
// of wheelset m.index, the wheelset at motion m on `rails` (steps: 1e-8 m or rad in position,
// 1e-6·v in rate, inside the creep law's linear range). The contact's diagnostics (last results,
// counters) see these evaluations.
ContactOnRail linearise_contact_on_rail(ProfileWheelsetContact& contact, double t,
                                        const vehicle::WheelsetMotion& m,
                                        const vehicle::WheelsetRails& rails, int side);

struct ContactOnRailLimit {
  double dt_limit = 0.0;     // s, kContactGuardMargin × model_limit; +∞ when no rail moves
  double model_limit = 0.0;  // s, the linear model's own limit
  std::string dominant;      // "lateral creep damping 8.6e+05 N·s/m at the rail head … 12.7 kg …"
  int dominant_wheel = 0;    // index into the wheels passed in
};

// What the linear model leaves out — the rail's modal stiffness and shear branches, the pads, the
// sleepers, the other rail, the wheelsets' own motion — lowered the measured limit of a low-speed
// lateral case (V1l-quick at 40 km/h: model 1.39e-5 s, runs chatter above 1.35e-5 s) by 3 %
// (docs/model.md §8): the guard keeps a 10 % margin below the model.
inline constexpr double kContactGuardMargin = 0.9;

// Largest stable Δt of Zhai's method for ẍ = −W·K·x − W·C·ẋ: n wheels on one rail (a car's
// four), each with its own contact matrices (block-diagonal K, C), on the rail's point and
// transfer inverse masses W (3n×3n, blocks TrackModel::point_inverse_mass(j_i, j_l)), by
// vehicle::time_step_estimate (the same spectral-radius bisection that bounds the linearised car).
// `dominant` names, for the wheel whose own point (its diagonal block alone) gives the smallest
// limit, the smaller of two one-term limits: the lateral creep damping on the rail head's point
// mass, 2/((1+2φ)·c/m), or the Hertz spring on the vertical point mass, 2/√(k/m).
ContactOnRailLimit contact_on_rail_limit(const std::vector<ContactOnRail>& wheels,
                                         const Eigen::MatrixXd& inverse_mass);

}  // namespace ttdyn::system
