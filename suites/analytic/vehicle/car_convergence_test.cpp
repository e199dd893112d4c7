// Integrator order on the full car (docs/model.md §10.10, issue 4): the 42-DOF car (with its 14 Maxwell
// states) at 300 km/h over a single-period vertical sine defect (20 m, 5 mm, both rails; docs/model.md §8)
// on rigid track, integrated by Zhai's method at three Δt; errors against a run at Δt/4 of the
// finest fall by ≈ 4 per halving.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

// z = A·(1 − cos(2π(s − s0)/L))/2 on s0 ≤ s ≤ s0 + L on both rails (positive = dip), zero
// elsewhere, or the single-period sine A·sin(…) when `sine`.
struct Defect final : RailIrregularity {
  bool sine = false;
  double s0 = 15.0, L = 20.0, A = 5e-3;
  void at(double s, Rails& r) const override {
    if (s < s0 || s > s0 + L) return;
    const double k = 2.0 * M_PI / L;
    for (int j = 0; j < 2; ++j) {
      r.z[j] = sine ? A * std::sin(k * (s - s0)) : 0.5 * A * (1.0 - std::cos(k * (s - s0)));
      r.dz_ds[j] = sine ? A * k * std::cos(k * (s - s0)) : 0.5 * A * k * std::sin(k * (s - s0));
    }
  }
};

// Samples every 1 ms of: wheelset 1 vertical displacement, car-body vertical displacement, wheel
// load of ws1 left.
struct Samples {
  std::vector<double> ws_z, body_z, P;
  double P_min = 1e300;
};

Samples run(double dt, bool sine, double amplitude) {
  const auto p = vtest::crh380a();
  Defect defect;
  defect.sine = sine;
  defect.A = amplitude;
  LinearConicalContact contact(vtest::conical_contact(p), &defect);
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  integrator::ZhaiExplicit z(car.size(), dt);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(car.size());
  z.initialize(car, 0.0, zero, zero);
  const long every = std::lround(1e-3 / dt), n = std::lround(0.5 / dt);
  Samples s;
  for (long i = 1; i <= n; ++i) {
    z.step(car);
    if (i % every) continue;
    s.ws_z.push_back(z.x()[Car::dof(Car::wheelset(0), kZ)]);
    s.body_z.push_back(z.x()[Car::dof(Car::kCarBody, kZ)]);
    s.P.push_back(car.contact(0).wheel[kLeft].P);
    for (int k = 0; k < 4; ++k)
      s.P_min = std::min(s.P_min, std::min(car.contact(k).wheel[0].P, car.contact(k).wheel[1].P));
  }
  return s;
}

double max_error(const std::vector<double>& a, const std::vector<double>& ref) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - ref[i]));
  return e;
}

void check_second_order(bool sine, double amplitude) {
  // The finest steps resolve the Hertz contact mode (ω ≈ 1.15e3 rad/s: ω·Δt = 0.12 … 0.03),
  // where the method is in its asymptotic range; the reference uses Δt/4 of the finest.
  const double dts[3] = {1e-4, 5e-5, 2.5e-5};
  const Samples ref = run(dts[2] / 4.0, sine, amplitude);
  std::printf("%s %.0f mm: min wheel load %.1f N\n", sine ? "sine" : "versine", amplitude * 1e3,
              ref.P_min);
  // Second order needs smooth dynamics: a wheel that lifts off (P = 0) makes the force
  // non-smooth and the order drops (the 5 mm sine does that at its entry kink, docs/model.md §8).
  ASSERT_GT(ref.P_min, 0.0);
  double e[3][3];
  for (int i = 0; i < 3; ++i) {
    const Samples s = run(dts[i], sine, amplitude);
    e[i][0] = max_error(s.ws_z, ref.ws_z);
    e[i][1] = max_error(s.body_z, ref.body_z);
    e[i][2] = max_error(s.P, ref.P);
    std::printf("dt = %.2e: max error ws1 z %.3e m, body z %.3e m, ws1 P_L %.3e N\n", dts[i],
                e[i][0], e[i][1], e[i][2]);
  }
  for (int c = 0; c < 3; ++c) {
    // Richardson: with the reference at Δt/4 of the finest, the finest error is biased low by
    // (1/16)/(1 − 1/16) ≈ 7 %; ratios 4 ± 0.6 cover that and the O(Δt³) remainder.
    EXPECT_NEAR(e[0][c] / e[1][c], 4.0, 0.6) << "channel " << c;
    EXPECT_NEAR(e[1][c] / e[2][c], 4.0, 0.6) << "channel " << c;
  }
}

TEST(CarConvergence, SecondOrderInTimeStepOnAVersineDefect) { check_second_order(false, 5e-3); }

TEST(CarConvergence, SecondOrderInTimeStepOnASmallSineDefect) {
  // The single-period sine's slope kinks (2πA/L) keep the force continuous as long as no wheel
  // lifts: 1 mm gives a 0.026 m/s step at 300 km/h.
  check_second_order(true, 1e-3);
}

}  // namespace
