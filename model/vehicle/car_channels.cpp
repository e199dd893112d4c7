#include "model/vehicle/car_channels.hpp"

namespace ttdyn::vehicle {
namespace {

const char* kDofName[6] = {"x", "y", "z", "roll", "pitch", "yaw"};

}  // namespace

CarChannels::CarChannels(const Car& car, std::string prefix, double floor_height)
    : floor_dz_(car.parameters().carbody_cg_height - floor_height) {
  for (const auto& b : car.bodies()) {
    for (int d = 0; d < kDofPerBody; ++d) {
      // The wheelset's pitch DOF is the spin perturbation (angle relative to rolling at v/r0).
      const std::string dn = (b.spins && d == kPitch) ? "spin" : kDofName[d];
      const bool rot = d >= 3;
      specs_.push_back({prefix + "." + b.name + "." + dn, rot ? "rad" : "m"});
      specs_.push_back({prefix + "." + b.name + ".v" + dn, rot ? "rad/s" : "m/s"});
      specs_.push_back({prefix + "." + b.name + ".a" + dn, rot ? "rad/s2" : "m/s2"});
    }
  }
  for (int k = 1; k <= 2; ++k)
    for (const char* ax : {"ax", "ay", "az"})
      specs_.push_back({prefix + ".body.floor" + std::to_string(k) + "." + ax, "m/s2"});
  for (int k = 1; k <= 4; ++k)
    for (const char* side : {"L", "R"}) {
      const std::string w = prefix + ".ws" + std::to_string(k) + "." + side + ".";
      specs_.push_back({w + "P", "N"});
      specs_.push_back({w + "Q", "N"});
      specs_.push_back({w + "Fx", "N"});
      specs_.push_back({w + "Fy", "N"});
      specs_.push_back({w + "Mz", "N*m"});
      specs_.push_back({w + "contact_y", "m"});
      specs_.push_back({w + "separation", "m"});
      specs_.push_back({w + "patches", "1", true});    // loaded contact patches (multi-point contact)
      specs_.push_back({w + "flange_N", "N"});   // normal force on the flange patch
    }
  // Elements: three axes for the springs (air spring, primary), one for the single-axis ones.
  for (const auto& s : car.springs()) {
    for (int d = 0; d < 3; ++d)
      if (s.k[d] != 0.0 || s.c[d] != 0.0 || s.preload[d] != 0.0)
        specs_.push_back({prefix + "." + s.name + ".F" + kDofName[d], "N"});
  }
  for (const auto& s : car.dampers()) specs_.push_back({prefix + "." + s.name + ".F", "N"});
  for (const auto& s : car.bump_stops()) specs_.push_back({prefix + "." + s.name + ".F", "N"});
  for (const auto& s : car.anti_roll_bars()) specs_.push_back({prefix + "." + s.name + ".M", "N*m"});
}

void CarChannels::values(const Car& car, Eigen::Ref<const Eigen::VectorXd> x,
                         Eigen::Ref<const Eigen::VectorXd> v, Eigen::Ref<const Eigen::VectorXd> a,
                         Eigen::Ref<const Eigen::VectorXd> x_static, double* out) const {
  std::size_t i = 0;
  for (int b = 0; b < Car::kBodies; ++b)
    for (int d = 0; d < kDofPerBody; ++d) {
      const int j = Car::dof(b, d);
      out[i++] = x[j] - x_static[j];
      out[i++] = v[j];
      out[i++] = a[j];
    }
  const double lb = car.parameters().half_bogie_distance;
  for (double xb : {lb, -lb}) {
    const Vec3 af = Car::point_acceleration(a, Car::kCarBody, Vec3(xb, 0.0, floor_dz_));
    for (int d = 0; d < 3; ++d) out[i++] = af[d];
  }
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      const WheelContact& w = car.contact(k).wheel[s];
      out[i++] = w.P;
      out[i++] = w.Q;
      out[i++] = w.creep_x;
      out[i++] = w.creep_y;
      out[i++] = w.spin_moment;
      out[i++] = w.contact_y;
      out[i++] = w.separation;
      out[i++] = w.patches;
      out[i++] = w.flange_force;
    }
  const auto& ef = car.element_forces();
  std::size_t e = 0;
  for (const auto& s : car.springs()) {
    for (int d = 0; d < 3; ++d)
      if (s.k[d] != 0.0 || s.c[d] != 0.0 || s.preload[d] != 0.0) out[i++] = ef[e].value[d];
    ++e;
  }
  for (const auto& s : car.dampers()) out[i++] = ef[e++].value[s.axis];
  for (const auto& s : car.bump_stops()) out[i++] = ef[e++].value[s.axis];
  for (std::size_t k = 0; k < car.anti_roll_bars().size(); ++k) out[i++] = ef[e++].value[0];
}

}  // namespace ttdyn::vehicle
