#pragma once
// Output channels of one car (docs/model.md §3 naming; issue 4): every body's displacements (from the
// static state), velocities and accelerations; the car-body acceleration at the floor above each
// bogie centre; every wheel's P, Q, creep forces, contact position, separation, number of contact
// patches and flange normal force; every suspension element's force. The names, units and getters
// are fixed when the car is built; the values are written into a caller's buffer without
// allocating (call after the integrator step, so that the car's diagnostics belong to the current
// state).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/vehicle/car.hpp"

namespace ttdyn::vehicle {

struct ChannelSpec {
  std::string name;  // "car1.body.az"
  std::string unit;  // "m/s2"
  bool count = false;  // an integer count (contact patches): recorded by point sampling, not filtered
};

class CarChannels {
 public:
  // What a channel reads after a step: the car (its contact and element diagnostics), the
  // integrator's state and accelerations, the static state, and the floor accelerations.
  struct State {
    const Car& car;
    Eigen::Ref<const Eigen::VectorXd> x, v, a, x_static;
    std::array<Vec3, 2> floor;  // car-body acceleration at the floor above bogie 1, bogie 2
  };
  using Getter = std::function<double(const State&)>;

  // prefix: "car1"; floor_height: height of the car-body floor above rail top (m) at which the
  // floor accelerations above the bogie centres are taken.
  CarChannels(const Car& car, std::string prefix, double floor_height);
  const std::vector<ChannelSpec>& specs() const { return specs_; }
  std::size_t size() const { return specs_.size(); }
  // Writes size() values to out: x, v, a are the integrator's state and accelerations, x_static
  // the static state (displacements are reported relative to it).
  void values(const Car& car, Eigen::Ref<const Eigen::VectorXd> x,
              Eigen::Ref<const Eigen::VectorXd> v, Eigen::Ref<const Eigen::VectorXd> a,
              Eigen::Ref<const Eigen::VectorXd> x_static, double* out) const;

 private:
  // One table: each channel's name, unit and value are declared on the same line.
  void add(std::string name, std::string unit, Getter get, bool count = false);
  void add_bodies(const Car& car, const std::string& prefix);
  void add_wheels(const std::string& prefix);
  void add_elements(const Car& car, const std::string& prefix);

  std::vector<ChannelSpec> specs_;
  std::vector<Getter> getters_;  // getters_[i] gives the value of specs_[i]
  double floor_dz_;  // z offset of the floor from the car-body CG (z down)
};

}  // namespace ttdyn::vehicle
