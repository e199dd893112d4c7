#pragma once
// Vestibule diaphragm (docs/model.md §5): a linear 6-DOF spring between the facing car-body ends —
// translation x, y, z with one stiffness per axis and rotation roll, pitch, yaw with one per axis.
// Deflections are measured from the nominal (possibly curved) configuration, so the diaphragm
// carries no load when both bodies sit at rest in their own track frames.
#include <Eigen/Core>

#include "model/coupling/intercar_parameters.hpp"

namespace ttdyn::coupling {

struct DiaphragmLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // on the front body (its side of the gap)
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // pure couple on the front body
};

// delta: displacement of the rear body's diaphragm point relative to the front body's, from the
// nominal configuration; rotation: rear body's rotation relative to the front body's (both in
// one common frame). The front body is pulled toward the rear one (f = +K·δ, m = +K_r·Δθ); the
// rear body gets the reaction.
inline DiaphragmLoad diaphragm_load(const Eigen::Vector3d& delta, const Eigen::Vector3d& rotation,
                                    const DiaphragmParameters& p) {
  DiaphragmLoad L;
  L.force = p.translational_stiffness * delta;
  L.moment = p.rotational_stiffness * rotation;
  return L;
}

// Its elastic energy ½K|δ|² + ½K_r|Δθ|² (J), for the connection's energy balance.
inline double diaphragm_energy(const Eigen::Vector3d& delta, const Eigen::Vector3d& rotation,
                               const DiaphragmParameters& p) {
  return 0.5 * p.translational_stiffness * delta.squaredNorm() +
         0.5 * p.rotational_stiffness * rotation.squaredNorm();
}

}  // namespace ttdyn::coupling
