#pragma once
// One spelling for the motion of a body or a rail cross-section, shared by the track, the contact
// and the vehicle (docs/model.md §1): a displacement from the reference state and its time
// derivative, in the track frame of docs/model.md §3 (x forward, y right, z down; small rotations,
// roll about x, yaw about z). What uses which entries:
//  * a rail cross-section at a point (its torsion centre): y, z, roll; x and yaw stay 0;
//  * a wheelset (its centre, relative to its moving track frame): all five;
//  * a track irregularity at a wheel (the rail's design position moved): y, z.
// No dependencies: the parts that exchange motion all include it.
namespace ttdyn::kinematics {

// Displacement [m, rad].
struct Pose {
  double x = 0.0, y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0;
};

// Its rate [m/s, rad/s].
struct Rate {
  double x = 0.0, y = 0.0, z = 0.0, roll = 0.0, yaw = 0.0;
};

struct Motion {
  Pose pose;
  Rate rate;
};

}  // namespace ttdyn::kinematics
