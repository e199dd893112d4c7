// The recorder's cost per solver step (model/system/channel_recorder.hpp): every step's row goes
// into the anti-aliasing filter's history, and one row in `every` is filtered. Channels: ≈ 280 for
// one car on the flexible track (V1v-quick), ≈ 2300 for the 8-car train with its rails and
// connections (TTM-P1). every = 71: the paper's 1.4e-5 s step recorded at 1 kHz.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "model/system/channel_recorder.hpp"

namespace {

void BM_RecorderStep(benchmark::State& state) {
  const auto channels = static_cast<std::size_t>(state.range(0));
  const long every = state.range(1);
  ttdyn::system::ChannelRecorder rec(every);
  for (std::size_t c = 0; c < channels; ++c) rec.add(std::to_string(c), "1");
  std::vector<double> row(channels);
  for (std::size_t c = 0; c < channels; ++c) row[c] = std::sin(0.1 * static_cast<double>(c));
  const long steps = 1L << 22;
  rec.start(row.data(), steps);
  long n = 0;
  for (auto _ : state) {
    row[0] = static_cast<double>(++n);
    rec.push(row.data());
    if (n >= steps) state.SkipWithError("more steps than reserved");
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["channels"] = static_cast<double>(channels);
}
BENCHMARK(BM_RecorderStep)->Args({280, 71})->Args({2300, 71})->Args({280, 7})->Args({2300, 7});

}  // namespace
