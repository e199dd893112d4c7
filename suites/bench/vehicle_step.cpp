// Cost of one evaluation of the 42-DOF car's equations of motion (7 bodies, 30 force elements,
// 14 Maxwell states, 4 linearised contacts) and of one Zhai step with it. Never part of the gate.
#include <benchmark/benchmark.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

void BM_CarAccelerations(benchmark::State& st) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  const line::Alignment line({{line::SegmentKind::tangent, 100.0},
                               {line::SegmentKind::transition, 200.0},
                               {line::SegmentKind::circle, 500.0, 9000.0, 0.125}});
  Car car(p, line, contact, {300.0 / 3.6, 150.0, 0});
  Eigen::VectorXd x = Eigen::VectorXd::Constant(car.size(), 1e-4), v = x, a(car.size());
  double t = 0.0;
  for (auto _ : st) {
    car.accelerations(t, x, v, a);
    t += 1.4e-5;
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_CarAccelerations);

void BM_CarZhaiStep(benchmark::State& st) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  integrator::ZhaiExplicit z(car.size(), 1.4e-5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(car.size()), v = x;
  x[Car::dof(Car::kCarBody, kY)] = 1e-3;
  z.initialize(car, 0.0, x, v);
  for (auto _ : st) z.step(car);
  st.counters["steps/s"] = benchmark::Counter(static_cast<double>(st.iterations()),
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarZhaiStep);

}  // namespace
