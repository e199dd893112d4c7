// The coupled static solution (steps in model/system/coupled_static.hpp).
#include "model/system/coupled_static.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/system/coupled_train_track.hpp"
#include "model/system/train_static.hpp"

namespace ttdyn::system {

using vehicle::kWheelsetsPerCar;

class CoupledStaticSolver {
 public:
  CoupledStaticSolver(CoupledTrainTrack& sys, const CoupledStaticOptions& opt)
      : s_(sys), train_(sys.train_), opt_(opt), x_(Eigen::VectorXd::Zero(sys.size())) {}

  CoupledStaticResult solve();

 private:
  using Vec = Eigen::VectorXd;
  // Steps 1–4 of the header.
  void cars_alone_on_smooth_rails();
  void raise_irregularity();
  void settle_train(const char* step);
  void settle_on_track();
  // Helpers.
  bool irregular_start(int c) const;
  void rails_from_track() { s_.rails_from_track(x_.tail(s_.nt_), Vec::Zero(s_.nt_)); }
  // The track's current rails with the share seen_ of the irregularity on them: what every
  // contact evaluation of the static solve is given.
  vehicle::CarRails seen(const vehicle::CarRails& rails) const;
  std::vector<vehicle::CarRails> seen_rails() const;
  vehicle::StaticResult car_alone(int c, const Vec& start, double bound);
  void heave_cars_with_rails(const std::vector<vehicle::CarRails>& before);
  std::vector<vehicle::BodyResidual> train_residual();  // on the current rails, at x_
  double wheel_load_change();                            // since the last call, of P0
  void fill_result();

  CoupledTrainTrack& s_;
  Train& train_;
  const CoupledStaticOptions& opt_;
  Vec x_;                 // the coupled state [train | track]
  bool irregular_ = false;  // an irregularity lies under some wheel at t = 0
  // The share of the irregularity the static state is solved with: all of it on a track smooth
  // under the wheels; otherwise raised by step 2, the lateral part held at 0 (header).
  vehicle::IrregularityScale seen_{};
  double bound_ = 0.0;    // the bound that applies to the current rails
  std::vector<double> loads_prev_;
  std::string worst_wheel_;
  double p0_ = 0.0;  // N, the lightest car's mean wheel load  // of the last wheel_load_change()
  CoupledStaticResult r_;
};

vehicle::CarRails CoupledStaticSolver::seen(const vehicle::CarRails& rails) const {
  vehicle::CarRails out = rails;
  for (vehicle::WheelsetRails& w : out) w.irregularity = seen_;
  return out;
}

std::vector<vehicle::CarRails> CoupledStaticSolver::seen_rails() const {
  std::vector<vehicle::CarRails> out;
  out.reserve(s_.rails_.size());
  for (const vehicle::CarRails& r : s_.rails_) out.push_back(seen(r));
  return out;
}

bool CoupledStaticSolver::irregular_start(int c) const {
  const vehicle::Car& car = train_.car(c);
  for (int k = 0; k < kWheelsetsPerCar; ++k) {
    const auto e =
        s_.contact_.irregularity().at(car.body_track_position(vehicle::Car::wheelset(k), opt_.t));
    for (const auto* r : {&e.left, &e.right})
      if (r->vertical != 0.0 || r->lateral != 0.0) return true;
  }
  return false;
}

vehicle::StaticResult CoupledStaticSolver::car_alone(int c, const Vec& start, double bound) {
  vehicle::Car& car = train_.car(c);
  car.external_load(vehicle::Car::kCarBody).clear();  // alone: no connection loads
  vehicle::StaticOptions so;
  so.newton = opt_.newton;
  so.newton.relative_bound = bound;
  so.t = opt_.t;
  so.start = start;
  so.rails = seen(s_.rails_[c]);
  try {
    return vehicle::solve_static_equilibrium(car, so);
  } catch (const vehicle::StaticNotConverged& e) {
    throw vehicle::StaticNotConverged("coupled static equilibrium, steps 1–2 (each car alone): car " +
                                          std::to_string(c + 1),
                                      e.result());
  }
}

void CoupledStaticSolver::cars_alone_on_smooth_rails() {
  rails_from_track();  // the track's zero state: undeflected
  if (irregular_) seen_ = {0.0, 0.0};
  for (int c = 0; c < train_.cars(); ++c)
    x_.segment(train_.offset(c), train_.car(c).size()) =
        car_alone(c, Vec(), opt_.newton.relative_bound).x;
}

void CoupledStaticSolver::raise_irregularity() {
  bound_ = std::max(opt_.newton.relative_bound, opt_.deflected_rail_bound);
  // Each car alone (no connection loads: the cars are independent here), the share raised by an
  // adaptive continuation: a step that Newton does not converge in is halved and retried from the
  // last solved share, a converged one doubles the next (up to max_irregularity_step). Fixed
  // steps of 1/32 cost 32 Newton solves per car, with Kik–Piotrowski a minute for 8 cars.
  const double finest = 1.0 / opt_.irregularity_steps;
  for (int c = 0; c < train_.cars(); ++c) {
    if (!irregular_start(c)) continue;
    auto seg = x_.segment(train_.offset(c), train_.car(c).size());
    double share = 0.0, step = opt_.max_irregularity_step;
    while (share < 1.0) {
      const double next = std::min(1.0, share + step);
      seen_ = {next, 0.0};
      try {
        seg = car_alone(c, seg, bound_).x;
        share = next;
        step = std::min(2.0 * step, opt_.max_irregularity_step);
      } catch (const vehicle::StaticNotConverged&) {
        if (step <= finest) throw;  // names the car and carries Newton's report
        step = std::max(0.5 * step, finest);
      }
    }
  }
  seen_ = {1.0, 0.0};
}

void CoupledStaticSolver::settle_train(const char* step) {
  TrainStaticOptions to;
  to.newton = opt_.newton;
  to.newton.relative_bound = bound_;
  to.t = opt_.t;
  to.start = x_.head(s_.nc_);
  to.rails = seen_rails();
  try {
    const TrainStaticResult tr = solve_train_static(train_, to);
    x_.head(s_.nc_) = tr.x;
    r_.newton_iterations += tr.iterations;
  } catch (const vehicle::StaticNotConverged& e) {
    throw vehicle::StaticNotConverged(std::string("coupled static equilibrium, ") + step + ": the " +
                                          std::to_string(train_.cars()) + "-car train",
                                      e.result());
  }
}

std::vector<vehicle::BodyResidual> CoupledStaticSolver::train_residual() {
  const vehicle::StaticProblem p = train_static_problem(train_, opt_.t, seen_rails());
  Vec r(s_.nc_);
  p.residual(x_.head(s_.nc_), r);
  return vehicle::body_residuals(p, r);
}

double CoupledStaticSolver::wheel_load_change() {
  double change = 0.0, p0 = std::numeric_limits<double>::infinity();
  loads_prev_.resize(static_cast<std::size_t>(8 * train_.cars()), 0.0);
  for (int c = 0; c < train_.cars(); ++c) {
    p0 = std::min(p0, train_.car(c).weight() / 8.0);  // the lightest car's mean wheel load
    for (int k = 0; k < kWheelsetsPerCar; ++k)
      for (int side = 0; side < 2; ++side) {
        double& prev = loads_prev_[static_cast<std::size_t>(8 * c + 2 * k + side)];
        const double P = train_.car(c).contact(k).wheel[side].P;
        if (std::abs(P - prev) > change) {
          change = std::abs(P - prev);
          worst_wheel_ = "car" + std::to_string(c + 1) + " ws" + std::to_string(k + 1) +
                         (side == vehicle::kLeft ? " left" : " right");
        }
        prev = P;
      }
  }
  p0_ = p0;
  return change / p0;
}

void CoupledStaticSolver::heave_cars_with_rails(const std::vector<vehicle::CarRails>& before) {
  for (int c = 0; c < train_.cars(); ++c) {
    double dz = 0.0;
    for (int k = 0; k < kWheelsetsPerCar; ++k)
      for (int side = 0; side < 2; ++side)
        dz += (s_.rails_[c][k][side].pose.z - before[c][k][side].pose.z) / 8.0;
    for (int b = 0; b < vehicle::Car::kBodies; ++b)
      x_[train_.offset(c) + vehicle::Car::dof(b, vehicle::kZ)] += dz;
  }
}

void CoupledStaticSolver::settle_on_track() {
  bound_ = std::max(opt_.newton.relative_bound, opt_.deflected_rail_bound);
  // The train's solver leaves the contact outputs at its solution: its rail loads go to the track.
  wheel_load_change();
  for (int it = 1; it <= opt_.max_iterations; ++it) {
    r_.iterations = it;
    s_.push_loads();
    const auto before = s_.rails_;
    r_.track = s_.track_.static_equilibrium(opt_.t, x_.tail(s_.nt_));
    rails_from_track();
    r_.last_deflection_change = 0.0;
    for (int w = 0; w < s_.wheelsets(); ++w)
      for (int side = 0; side < 2; ++side) {
        const int c = CoupledTrainTrack::car_of(w), k = CoupledTrainTrack::in_car(w);
        const auto& a = s_.rails_[c][k][side];
        const auto& b = before[c][k][side];
        r_.last_deflection_change =  // roll weighted by a 0.1 m lever
            std::max({r_.last_deflection_change, std::abs(a.pose.z - b.pose.z),
                      std::abs(a.pose.y - b.pose.y), 0.1 * std::abs(a.pose.roll - b.pose.roll)});
      }
    heave_cars_with_rails(before);
    settle_train("step 4 (the train on the deflected rails)");
    // The train is now static on the track's rails; the track is static under the loads it was
    // solved for, so its residual under the train's loads is their change since.
    r_.last_load_change = wheel_load_change();
    if (r_.last_load_change <= opt_.track_load_tolerance) return;
  }
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "coupled static equilibrium: no convergence in %d track/train alternations: the "
                "track's residual, the last wheel-load change, is %.3e of P0 = %.3e N at %s "
                "(tolerance %.3e); last rail change %.3e m; the train on the last rails: ",
                opt_.max_iterations, r_.last_load_change, r_.last_load_change * p0_,
                worst_wheel_.c_str(), opt_.track_load_tolerance, r_.last_deflection_change);
  throw std::runtime_error(buf + vehicle::residual_report(train_residual(), bound_));
}

CoupledStaticResult CoupledStaticSolver::solve() {
  for (int c = 0; c < train_.cars(); ++c) irregular_ = irregular_ || irregular_start(c);
  bound_ = opt_.newton.relative_bound;
  cars_alone_on_smooth_rails();
  if (irregular_) raise_irregularity();
  settle_train("step 3 (the train with its connections)");
  if (s_.nt_ > 0) settle_on_track();
  fill_result();
  return r_;
}

void CoupledStaticSolver::fill_result() {
  const int ncars = train_.cars();
  rails_from_track();
  // The final evaluation: the contact outputs and the connection buffers belong to x_.
  const vehicle::StaticProblem p = train_static_problem(train_, opt_.t, seen_rails());
  Vec r(s_.nc_);
  p.residual(x_.head(s_.nc_), r);
  r_.bodies = vehicle::body_residuals(p, r);
  s_.push_loads();
  r_.x = x_;
  r_.converged = true;
  r_.bound = bound_;
  for (const auto& b : r_.bodies)
    r_.car_relative_residual = std::max(r_.car_relative_residual, b.relative);
  double lightest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < ncars; ++c) {
    vehicle::Car& car = train_.car(c);
    const Eigen::Index o = train_.offset(c), n = car.size();
    r_.cars.push_back(vehicle::summarize_car(car, x_.segment(o, n), r.segment(o, n), bound_));
    r_.cars.back().iterations = r_.newton_iterations;
    lightest = std::min(lightest, car.weight());
  }
  r_.max_connection_force = max_connection_force(train_);
  r_.max_connection_force_relative = r_.max_connection_force / lightest;
  for (int c = 0; c < ncars; ++c) {
    r_.wheel_loads.push_back(r_.cars[c].wheel_loads);
    r_.rails.push_back(seen(s_.rails_[c]));
  }
}

CoupledStaticResult CoupledTrainTrack::static_equilibrium(const CoupledStaticOptions& opt) {
  return CoupledStaticSolver(*this, opt).solve();
}

}  // namespace ttdyn::system
