#pragma once
// Continuity scans of the contact's normal force over lateral shifts (issue 15's bound: no step
// larger than 1 % of the static wheel load per 0.01 mm), shared by the multi-point and the
// Kik–Piotrowski tests.
#include <algorithm>
#include <cmath>
#include <functional>

#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"

namespace ttdyn::contact::scan {

// Static wheel load of the vehicle cases (CRH380A-type car, reference/data/params), ≈ 64.7 kN.
inline constexpr double kP0 = 64.7e3;
// The continuity bound: no step of the normal-force sum larger than 1 % of P0.
inline constexpr double kMaxStep = 0.01 * kP0;
inline constexpr double kShiftStep = 1e-5;  // [m] the 0.01 mm of lateral shift

// The vehicle cases' mounting of the same profiles (docs/model.md §7.1, §4.1).
inline Mounting vehicle_mounting() {
  Mounting m = fixtures::benchmark_mounting();
  m.flange_back_distance = 1.353;
  m.nominal_radius = 0.43;
  return m;
}

struct RightWheel {
  RightWheel() : RightWheel(fixtures::benchmark_mounting()) {}
  explicit RightWheel(const Mounting& m) : mounting(m) {}
  RightWheel(const Mounting& m, const ContactMaterial& mat) : mounting(m), material(mat) {}
  Mounting mounting;
  ContactMaterial material{};
  GeometrySearchOptions search{};
  WheelRailPair pair{fixtures::s1002(), fixtures::uic60(), mounting, Side::right, material, search};
};

// The right wheel at lateral shift y (roll 0, at rest: no creepage), pressed down until its vertical
// load is P0 (bisection on z from touching; 100 halvings of 1 mm reach round-off).
inline WheelRailContactResult loaded_at(const WheelRailPair& pair, double y, double* z = nullptr) {
  WheelOnRailKinematics k;
  k.wheelset.pose.y = y;
  WheelRailContactResult r;
  pair.evaluate(k, r);
  const double touch = r.geometry.separation;  // Δz falls one-for-one with z (z down)
  double lo = touch, hi = touch + 1e-3;
  for (int i = 0; i < 100; ++i) {
    k.wheelset.pose.z = 0.5 * (lo + hi);
    pair.evaluate(k, r);
    (r.P < kP0 ? lo : hi) = k.wheelset.pose.z;
  }
  if (z) *z = k.wheelset.pose.z;
  return r;
}

// The right wheel at lateral shift y and yaw, pressed `press` below first touch (the pose then
// moves continuously with y, so a step of the force is the contact model's own); `z` gets its
// height.
inline WheelRailContactResult pressed_at(const WheelRailPair& pair, double y, double press,
                                         double yaw = 0.0, double* z = nullptr) {
  WheelOnRailKinematics k;
  k.wheelset.pose.y = y;
  k.wheelset.pose.yaw = yaw;
  WheelRailContactResult r;
  pair.evaluate(k, r);
  k.wheelset.pose.z = r.geometry.separation + press;
  pair.evaluate(k, r);
  if (z) *z = k.wheelset.pose.z;
  return r;
}

// A discontinuity of f stays in one half of a bracket while the continuous part shrinks with it:
// follow the half with the larger step `levels` times and return the step left. For f continuous
// (slope below ~1e3 N/µm here) 20 halvings of 0.01 mm leave ~0.01 N; a jump J leaves ≥ J.
inline double step_left(const std::function<double(double)>& f, double a, double b, int levels = 20) {
  double fa = f(a), fb = f(b);
  for (int i = 0; i < levels; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if (std::abs(fm - fa) >= std::abs(fb - fm)) {
      b = m;
      fb = fm;
    } else {
      a = m;
      fa = fm;
    }
  }
  return std::abs(fb - fa);
}

// Worst step of f over [y0, y1] sampled every 0.01 mm, each step above the bound refined as above.
inline double worst_step(const std::function<double(double)>& f, double y0, double y1) {
  double worst = 0.0, prev = f(y0);
  for (double y = y0 + kShiftStep; y <= y1 + 0.5 * kShiftStep; y += kShiftStep) {
    const double cur = f(y);
    double step = std::abs(cur - prev);
    if (step > kMaxStep) step = step_left(f, y - kShiftStep, y);
    worst = std::max(worst, step);
    prev = cur;
  }
  return worst;
}

}  // namespace ttdyn::contact::scan
