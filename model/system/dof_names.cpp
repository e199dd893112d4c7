#include "model/system/dof_names.hpp"

namespace ttdyn::system {

std::string car_dof_name(const vehicle::Car& car, Eigen::Index local) {
  if (local >= 0 && local < vehicle::Car::kBodyDofs) {
    const auto& body = car.bodies()[static_cast<std::size_t>(local / vehicle::kDofPerBody)];
    switch (static_cast<int>(local % vehicle::kDofPerBody)) {
      case vehicle::kX: return body.name + " x";
      case vehicle::kY: return body.name + " y";
      case vehicle::kZ: return body.name + " z";
      case vehicle::kRoll: return body.name + " roll";
      case vehicle::kPitch: return body.name + (body.spins ? " spin" : " pitch");
      default: return body.name + " yaw";
    }
  }
  for (const auto& d : car.dampers())
    if (d.state == local) return d.name + " Maxwell state";
  return "internal state " + std::to_string(local);
}

}  // namespace ttdyn::system
