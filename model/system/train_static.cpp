#include "model/system/train_static.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

namespace ttdyn::system {

double max_connection_force(const Train& train) {
  double m = 0.0;
  for (int k = 0; k < train.connections(); ++k) {
    const auto& L = train.connection_loads(k);
    m = std::max(m, std::abs(L.coupler.force));
    for (const auto& d : L.damper) m = std::max(m, std::abs(d.force));
    m = std::max(m, L.diaphragm.force.norm());
    m = std::max(m, L.diaphragm.moment.norm() / 1.0);  // per 1 m
  }
  return m;
}

vehicle::StaticProblem train_static_problem(Train& train, double t,
                                            const std::vector<vehicle::CarRails>& rails) {
  vehicle::StaticProblem p;
  const Eigen::Index n = train.size();
  for (int c = 0; c < train.cars(); ++c)
    vehicle::add_car(train.car(c), train.offset(c), "car" + std::to_string(c + 1) + " ", c, p);
  p.reach = 1;  // the connections join neighbours only
  p.start = Eigen::VectorXd::Zero(n);
  // Scratch shared by the hook's copies (std::function copies its target).
  auto scratch = std::make_shared<std::pair<Eigen::VectorXd, Eigen::VectorXd>>(
      Eigen::VectorXd::Zero(n), Eigen::VectorXd(n));
  auto under = std::make_shared<const std::vector<vehicle::CarRails>>(rails);
  p.residual = [&train, t, scratch, under](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    auto& [v, a] = *scratch;
    train.accelerations(t, x, v, a, *under);
    r = train.inertia().cwiseProduct(a);
  };
  return p;
}

namespace {

// Step 1 without a start state: each car alone (external loads cleared) from its zero state.
Eigen::VectorXd cars_alone(Train& train, const TrainStaticOptions& opt) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(train.size());
  for (int c = 0; c < train.cars(); ++c) {
    vehicle::Car& car = train.car(c);
    car.external_load(vehicle::Car::kCarBody).clear();
    vehicle::StaticOptions so;
    so.newton = opt.newton;
    so.t = opt.t;
    if (!opt.rails.empty()) so.rails = opt.rails[c];
    x.segment(train.offset(c), car.size()) = vehicle::solve_static_equilibrium(car, so).x;
  }
  return x;
}

}  // namespace

TrainStaticResult solve_train_static(Train& train, const TrainStaticOptions& opt) {
  vehicle::StaticProblem p = train_static_problem(train, opt.t, opt.rails);
  p.start = opt.start.size() == train.size() ? opt.start : cars_alone(train, opt);
  vehicle::NewtonResult nr = vehicle::solve_static(p, opt.newton);
  if (!nr.converged)
    throw vehicle::StaticNotConverged(
        "static equilibrium of the " + std::to_string(train.cars()) + "-car train", std::move(nr));
  // The last evaluation was at the solution: connection buffers and contact outputs belong to it.
  TrainStaticResult res;
  res.x = nr.x;
  res.converged = true;
  res.iterations = nr.iterations;
  res.bodies = nr.bodies;
  res.max_relative_residual = nr.max_relative;
  double lightest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < train.cars(); ++c) {
    vehicle::Car& car = train.car(c);
    const Eigen::Index o = train.offset(c), n = car.size();
    res.cars.push_back(vehicle::summarize_car(car, nr.x.segment(o, n), nr.r.segment(o, n),
                                              opt.newton.relative_bound));
    res.cars.back().iterations = nr.iterations;
    lightest = std::min(lightest, car.weight());
  }
  res.max_connection_force = max_connection_force(train);
  res.max_connection_force_relative = res.max_connection_force / lightest;
  return res;
}

}  // namespace ttdyn::system
