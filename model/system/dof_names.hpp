#pragma once
// Names of a car's state entries for messages (run-away reports, stability diagnostics): the
// body ("body", "bogie1", "ws3", …) and its degree of freedom (x, y, z, roll, pitch — "spin" for
// a wheelset, whose pitch coordinate is the spin perturbation — yaw), or the Maxwell damper whose
// internal state it is.
#include <Eigen/Core>
#include <string>

#include "model/vehicle/car.hpp"

namespace ttdyn::system {

// `local` indexes the car's own state (0 … car.size() − 1).
std::string car_dof_name(const vehicle::Car& car, Eigen::Index local);

}  // namespace ttdyn::system
