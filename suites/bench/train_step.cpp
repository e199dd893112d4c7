// Cost of one Zhai step of the N-car train (1, 2, 4, 8, 16 cars) on rigid track with the
// linearised conical contact, tangent and curved line (docs/model.md §13: work per step linear in the
// number of cars). The counter "per_car_us" is the wall time per step divided by N; its ratio
// between N cars and one car is the cost-per-car ratio. Never part of the gate.
#include <benchmark/benchmark.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train.hpp"
#include "suites/unit/system/train_fixture.hpp"

namespace {

using namespace ttdyn;

void train_step(benchmark::State& st, const line::Alignment& line, double s0) {
  const int n = static_cast<int>(st.range(0));
  system::ttest::Formation f(n);
  system::Train train(f.cars(), line, f.pointers, system::ttest::crh380a_intercar(),
                      {350.0 / 3.6, s0});
  integrator::ZhaiExplicit z(train.size(), 1.4e-5);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(train.size()), v = x;
  x[vehicle::Car::dof(vehicle::Car::kCarBody, vehicle::kY)] = 1e-3;  // something to move
  z.initialize(train, 0.0, x, v);
  for (auto _ : st) z.step(train);
  st.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["per_car_us"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * n * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_TrainStepTangent(benchmark::State& st) {
  const line::Alignment line;
  train_step(st, line, 1000.0);
}
BENCHMARK(BM_TrainStepTangent)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16);

void BM_TrainStepCurve(benchmark::State& st) {
  // Whole train inside a 2 km circle (R 9000 m, 125 mm cant) after a transition: the curved
  // frames and the alignment's relative frame per connection are exercised.
  const line::Alignment line({{line::SegmentKind::tangent, 100.0},
                               {line::SegmentKind::transition, 200.0},
                               {line::SegmentKind::circle, 2000.0, 9000.0, 0.125}});
  train_step(st, line, 1200.0);
}
BENCHMARK(BM_TrainStepCurve)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16);

}  // namespace
