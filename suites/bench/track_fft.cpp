// The rail transform's FFT alone (docs/model.md §13): Eigen's kissfft vs the Stockham mixed-radix FFT of
// model/track/mixed_radix_fft.hpp, at the track's 2N = 1400 (= 2³·5²·7, 700 sleepers), at
// 2N = 1440 (no prime above 5) and at 2N = 2800 (1400 sleepers).
#include <benchmark/benchmark.h>

#include <complex>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "model/track/mixed_radix_fft.hpp"

namespace {

using Complex = std::complex<double>;

std::vector<Complex> input(int n) {
  std::vector<Complex> x(n);
  for (int i = 0; i < n; ++i) x[i] = Complex(0.001 * i - 0.3, 0.5 - 0.0007 * i);
  return x;
}

void BM_EigenFft(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Complex> x = input(n), y(n);
  Eigen::FFT<double> fft;
  fft.fwd(y.data(), x.data(), n);
  for (auto _ : state) {
    fft.fwd(y.data(), x.data(), n);
    benchmark::DoNotOptimize(y.data());
  }
}

void BM_MixedRadixFft(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Complex> x = input(n), y(n);
  ttdyn::track::MixedRadixFft fft(n);
  for (auto _ : state) {
    fft.fwd(y.data(), x.data());
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["stages"] = static_cast<double>(fft.radices().size());
}

BENCHMARK(BM_EigenFft)->Arg(1400)->Arg(1440)->Arg(2800)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MixedRadixFft)->Arg(1400)->Arg(1440)->Arg(2800)->Unit(benchmark::kMicrosecond);

}  // namespace
