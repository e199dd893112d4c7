// The wheel points' rail reads and load scatters per evaluation (docs/model.md §13): the batched
// kernels of model/track/station_sine_basis.hpp (one sine basis per wheelset, all points in one
// pass over the modes) against per-point Eigen products on per-family shape columns (the layout
// they replace), for one car (8 points, 4 wheelsets) and 8 cars (64, 32) at 250…2000 modes.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "model/parallel/thread_count.hpp"
#include "model/track/station_sine_basis.hpp"

namespace {

using ttdyn::track::StationSineBasis;
constexpr double kWindow = 420.0;  // m

double station_xi(int s) { return 60.0 + 2.5 * s; }

void BM_StationKernels(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), stations = static_cast<int>(state.range(1));
  ttdyn::parallel::set_thread_count(static_cast<int>(state.range(2)));
  StationSineBasis basis;
  basis.reset(m, stations);
  for (int s = 0; s < stations; ++s) basis.set_station(s, station_xi(s), kWindow);
  std::vector<double> panel(std::size_t(m) * StationSineBasis::kReadColumns, 1e-4);
  std::vector<double> read(std::size_t(stations) * StationSineBasis::kReadColumns);
  std::vector<double> loads(std::size_t(stations) * StationSineBasis::kLoadColumns, 6e4);
  std::vector<double> modal(std::size_t(m) * StationSineBasis::kLoadColumns);
  for (auto _ : state) {
    basis.read(panel.data(), read.data());
    basis.scatter(loads.data(), modal.data());
    benchmark::DoNotOptimize(read.data());
    benchmark::DoNotOptimize(modal.data());
  }
  state.counters["points"] = 2.0 * stations;
  ttdyn::parallel::set_thread_count(1);
}

// Per point: six dot products with its three shape columns, three scaled additions.
void BM_PerPointColumns(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), points = 2 * static_cast<int>(state.range(1));
  Eigen::MatrixXd shape[3];
  for (auto& s : shape) {
    s.resize(m, points);
    for (int j = 0; j < points; ++j)
      for (int k = 0; k < m; ++k) s(k, j) = std::sin((k + 1) * M_PI * station_xi(j / 2) / kWindow);
  }
  Eigen::VectorXd x = Eigen::VectorXd::Constant(10 * m, 1e-4), f = Eigen::VectorXd::Zero(10 * m);
  for (auto _ : state) {
    double acc = 0.0;
    for (int j = 0; j < points; ++j) {
      const Eigen::Index rail = (j % 2) * 5 * m;
      for (int fam = 0; fam < 3; ++fam) {
        acc += shape[fam].col(j).dot(x.segment(rail + 2 * fam * m, m));
        acc += shape[fam].col(j).dot(x.segment(rail + (2 * fam + 1) * m, m));
      }
    }
    for (int j = 0; j < points; ++j)
      for (int fam = 0; fam < 3; ++fam)
        f.segment((j % 2) * 5 * m + 2 * fam * m, m) += 6e4 * shape[fam].col(j);
    benchmark::DoNotOptimize(acc);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["points"] = static_cast<double>(points);
}

// Arguments: modes, wheelsets (stations), threads (the kernels only).
void sizes(benchmark::internal::Benchmark* b, bool threads) {
  for (int stations : {4, 32})
    for (int m : {250, 500, 1000, 2000}) {
      b->Args({m, stations, 1});
      if (threads && stations > 4) b->Args({m, stations, 2});
    }
}

BENCHMARK(BM_StationKernels)
    ->Apply([](benchmark::internal::Benchmark* b) { sizes(b, true); })
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerPointColumns)
    ->Apply([](benchmark::internal::Benchmark* b) { sizes(b, false); })
    ->Unit(benchmark::kMicrosecond);

}  // namespace
