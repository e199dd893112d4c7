// Cost of the post-processing metrics on run-sized records (docs/model.md §13: benchmarks never gate).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "model/metrics/low_pass.hpp"
#include "model/metrics/sperling.hpp"
#include "model/metrics/spectrum.hpp"

namespace {

std::vector<double> noise(std::size_t n) {
  std::mt19937_64 gen(1);
  std::normal_distribution<double> d(0.0, 1.0);
  std::vector<double> x(n);
  for (auto& v : x) v = d(gen);
  return x;
}

// V2-like: 20 s of car-body acceleration at 71.4 kHz (Δt = 1.4e-5 s), 4 s segments.
void BM_WelchPsd(benchmark::State& state) {
  const double dt = 1.4e-5;
  const auto x = noise(static_cast<std::size_t>(20.0 / dt));
  const auto L = ttdyn::metrics::segment_samples_for(4.0, dt, x.size());
  for (auto _ : state) benchmark::DoNotOptimize(ttdyn::metrics::welch_psd(x, dt, {L, 0.5}));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(x.size()));
}
BENCHMARK(BM_WelchPsd)->Unit(benchmark::kMillisecond);

// V3-like: 180 s at 500 Hz, 5 s windows.
void BM_Sperling(benchmark::State& state) {
  const auto x = noise(90000);
  for (auto _ : state)
    benchmark::DoNotOptimize(ttdyn::metrics::sperling_index(x, 0.002, ttdyn::metrics::RideDirection::lateral));
}
BENCHMARK(BM_Sperling)->Unit(benchmark::kMillisecond);

// V4-like: one wheel force over 20 s at Δt = 1.4e-5 s, 20 Hz zero-phase filter.
void BM_ZeroPhase20Hz(benchmark::State& state) {
  const auto x = noise(static_cast<std::size_t>(20.0 / 1.4e-5));
  for (auto _ : state) benchmark::DoNotOptimize(ttdyn::metrics::zero_phase_low_pass(x, 1.4e-5, 20.0, 4));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(x.size()));
}
BENCHMARK(BM_ZeroPhase20Hz)->Unit(benchmark::kMillisecond);

}  // namespace
