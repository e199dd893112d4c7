#include "model/system/runaway_guard.hpp"

#include "model/system/dof_names.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ttdyn::system {

using vehicle::kWheelsetsPerCar;
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void RunAwayBounds::validate() const {
  if (!(force_factor > 1.0) || !std::isfinite(force_factor))
    throw std::invalid_argument("run-away bounds: force_factor must be a finite number > 1 (× P0)");
  if (!(max_penetration > 0.0) || !std::isfinite(max_penetration))
    throw std::invalid_argument("run-away bounds: max_penetration must be a finite number > 0 (m)");
}

std::string RunAway::message() const {
  return "t = " + number(t) + " s: " + where + ": " + what;
}

RunAwayGuard::RunAwayGuard(const CoupledTrainTrack& system, const RunAwayBounds& bounds)
    : sys_(system), bounds_(bounds) {
  bounds_.validate();
}

std::string RunAwayGuard::describe(Eigen::Index i) const {
  const Train& train = sys_.train();
  if (i >= sys_.train_size())
    return "track coordinate " + std::to_string(i - sys_.train_size()) + " of " +
           std::to_string(sys_.track_size());
  int c = train.cars() - 1;
  while (c > 0 && train.offset(c) > i) --c;
  return "car" + std::to_string(c + 1) + " " + car_dof_name(train.car(c), i - train.offset(c));
}

bool RunAwayGuard::check(double t, const Vec& x, const Vec& v) {
  return check_finite(t, x, v) || check_contacts(t);
}

bool RunAwayGuard::check_finite(double t, const Vec& x, const Vec& v) {
  if (x.allFinite() && v.allFinite()) return false;
  // The train first (a car's blow-up reaches the track through the contact in the same step).
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const bool bad_x = !std::isfinite(x[i]);
    if (!bad_x && std::isfinite(v[i])) continue;
    report_.detected = true;
    report_.t = t;
    report_.where = describe(i);
    report_.what = std::string(bad_x ? "displacement" : "velocity") + " not finite (" +
                   number(bad_x ? x[i] : v[i]) + ")";
    return true;
  }
  return false;
}

bool RunAwayGuard::check_contacts(double t) {
  const Train& train = sys_.train();
  for (int c = 0; c < train.cars(); ++c) {
    const vehicle::Car& car = train.car(c);
    const double p0 = car.parameters().static_wheel_load();
    const double f_max = bounds_.force_factor * p0;
    for (int k = 0; k < kWheelsetsPerCar; ++k)
      for (int s = 0; s < 2; ++s) {
        const vehicle::WheelContact& w = car.contact(k).wheel[s];
        const bool big_p = !(w.P <= f_max), big_q = !(std::abs(w.Q) <= f_max);
        const bool deep = !(-w.separation <= bounds_.max_penetration);
        if (!big_p && !big_q && !deep) continue;
        const int body = vehicle::Car::wheelset(k);
        const int d = big_q && !big_p ? vehicle::kY : vehicle::kZ;
        report_.detected = true;
        report_.t = t;
        report_.where = describe(train.offset(c) + vehicle::Car::dof(body, d));
        const std::string wheel = std::string("wheel ") + (s == vehicle::kLeft ? "L" : "R");
        const std::string bound = number(bounds_.force_factor) + "·P0 = " + number(f_max) + " N";
        if (big_p)
          report_.what = wheel + " normal force P = " + number(w.P) + " N beyond " + bound;
        else if (big_q)
          report_.what = wheel + " lateral force Q = " + number(w.Q) + " N beyond " + bound;
        else
          report_.what = wheel + " penetration " + number(-w.separation) + " m beyond " +
                         number(bounds_.max_penetration) + " m";
        return true;
      }
  }
  return false;
}

}  // namespace ttdyn::system
