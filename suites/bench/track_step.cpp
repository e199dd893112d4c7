// One time step of the flexible track (docs/model.md §13): 420 m window (700 sleepers), 250/500/1000/2000
// modes per rail family, fast (FFT) vs direct transforms; two loaded wheels, 350 km/h.
#include <benchmark/benchmark.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/track/flexible_track.hpp"

namespace {

using namespace ttdyn::track;

void track_step(benchmark::State& state, TransformMethod method) {
  TrackParameters p;
  TrackDiscretization d;
  d.window_length = 420.0;
  d.modes_lateral = d.modes_vertical = d.modes_torsion = static_cast<int>(state.range(0));
  FlexibleTrackOptions o;
  o.speed = 350.0 / 3.6;
  o.transform = method;
  FlexibleTrack t(p, d, o);
  t.set_load_points({{Rail::left, 200.0}, {Rail::right, 200.0}});
  t.set_load(0, {64.7e3, 1e3, 0.0});
  t.set_load(1, {64.7e3, -1e3, 0.0});
  const double dt = 1.4e-5;
  ttdyn::integrator::ZhaiExplicit integ(t.dofs(), dt);
  integ.initialize(t, 0.0, Vec::Zero(t.dofs()), Vec::Zero(t.dofs()));
  for (auto _ : state) {
    integ.step(t);
    t.after_step(integ.time(), integ.x_mut(), integ.v_mut());
    benchmark::DoNotOptimize(integ.x().data());
  }
  state.counters["dofs"] = static_cast<double>(t.dofs());
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  // Real-time factor of the track alone at the paper's Δt: simulated time / wall time.
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * dt, benchmark::Counter::kIsRate);
}

void BM_TrackStepFast(benchmark::State& s) { track_step(s, TransformMethod::fast); }
void BM_TrackStepDirect(benchmark::State& s) { track_step(s, TransformMethod::direct); }

BENCHMARK(BM_TrackStepFast)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackStepDirect)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);

}  // namespace
