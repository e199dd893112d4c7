#include "model/vehicle/car_channels.hpp"

#include <utility>

namespace ttdyn::vehicle {
namespace {

const char* kDofName[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
const char* kFloorAxis[3] = {"ax", "ay", "az"};

}  // namespace

CarChannels::CarChannels(const Car& car, std::string prefix, double floor_height)
    : floor_dz_(car.parameters().carbody_cg_height - floor_height) {
  add_bodies(car, prefix);
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < 3; ++d)
      add(prefix + ".body.floor" + std::to_string(k + 1) + "." + kFloorAxis[d], "m/s2",
          [k, d](const State& s) { return s.floor[k][d]; });
  add_wheels(prefix);
  add_elements(car, prefix);
}

void CarChannels::add(std::string name, std::string unit, Getter get, bool count) {
  specs_.push_back({std::move(name), std::move(unit), count});
  getters_.push_back(std::move(get));
}

// Every body's displacement (from the static state), velocity and acceleration per DOF.
void CarChannels::add_bodies(const Car& car, const std::string& prefix) {
  for (int b = 0; b < Car::kBodies; ++b) {
    const RigidBody& body = car.bodies()[b];
    for (int d = 0; d < kDofPerBody; ++d) {
      // The wheelset's pitch DOF is the spin perturbation (angle relative to rolling at v/r0).
      const std::string dn = (body.spins && d == kPitch) ? "spin" : kDofName[d];
      const bool rot = d >= 3;
      const int j = Car::dof(b, d);
      const std::string p = prefix + "." + body.name + ".";
      add(p + dn, rot ? "rad" : "m", [j](const State& s) { return s.x[j] - s.x_static[j]; });
      add(p + "v" + dn, rot ? "rad/s" : "m/s", [j](const State& s) { return s.v[j]; });
      add(p + "a" + dn, rot ? "rad/s2" : "m/s2", [j](const State& s) { return s.a[j]; });
    }
  }
}

// Every wheel's contact diagnostics.
void CarChannels::add_wheels(const std::string& prefix) {
  for (int k = 0; k < 4; ++k)
    for (int side = 0; side < 2; ++side) {
      const std::string w = prefix + ".ws" + std::to_string(k + 1) + "." + (side ? "R" : "L") + ".";
      auto wheel = [k, side](const State& s) -> const WheelContact& {
        return s.car.contact(k).wheel[side];
      };
      add(w + "P", "N", [wheel](const State& s) { return wheel(s).P; });
      add(w + "Q", "N", [wheel](const State& s) { return wheel(s).Q; });
      add(w + "Fx", "N", [wheel](const State& s) { return wheel(s).creep_x; });
      add(w + "Fy", "N", [wheel](const State& s) { return wheel(s).creep_y; });
      add(w + "Mz", "N*m", [wheel](const State& s) { return wheel(s).spin_moment; });
      add(w + "contact_y", "m", [wheel](const State& s) { return wheel(s).contact_y; });
      add(w + "separation", "m", [wheel](const State& s) { return wheel(s).separation; });
      // Loaded contact patches (multi-point contact): a count, point-sampled.
      add(w + "patches", "1", [wheel](const State& s) { return double(wheel(s).patches); }, true);
      add(w + "flange_N", "N", [wheel](const State& s) { return wheel(s).flange_force; });
    }
}

// Element forces, in the car's element order: three axes for the springs that act in them (air
// spring, primary), one for the single-axis elements, the moment of the anti-roll bars.
void CarChannels::add_elements(const Car& car, const std::string& prefix) {
  std::size_t e = 0;
  auto force = [](std::size_t e, int d) {
    return [e, d](const State& s) { return s.car.element_forces()[e].value[d]; };
  };
  for (const auto& s : car.springs()) {
    for (int d = 0; d < 3; ++d)
      if (s.k[d] != 0.0 || s.c[d] != 0.0 || s.preload[d] != 0.0)
        add(prefix + "." + s.name + ".F" + kDofName[d], "N", force(e, d));
    ++e;
  }
  for (const auto& s : car.dampers()) add(prefix + "." + s.name + ".F", "N", force(e++, s.axis));
  for (const auto& s : car.bump_stops()) add(prefix + "." + s.name + ".F", "N", force(e++, s.axis));
  for (const auto& s : car.anti_roll_bars()) add(prefix + "." + s.name + ".M", "N*m", force(e++, 0));
}

void CarChannels::values(const Car& car, Eigen::Ref<const Eigen::VectorXd> x,
                         Eigen::Ref<const Eigen::VectorXd> v, Eigen::Ref<const Eigen::VectorXd> a,
                         Eigen::Ref<const Eigen::VectorXd> x_static, double* out) const {
  const double lb = car.parameters().half_bogie_distance;
  const State s{car, x, v, a, x_static,
                {Car::point_acceleration(a, Car::kCarBody, Vec3(lb, 0.0, floor_dz_)),
                 Car::point_acceleration(a, Car::kCarBody, Vec3(-lb, 0.0, floor_dz_))}};
  for (std::size_t i = 0; i < getters_.size(); ++i) out[i] = getters_[i](s);
}

}  // namespace ttdyn::vehicle
