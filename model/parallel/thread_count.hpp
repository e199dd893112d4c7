#pragma once
// Thread count of the model's parallel loops (OpenMP): the train's car and connection loops
// (model/system/train.cpp) and the rail reads and load scatters of the wheel points
// (model/track/station_sine_basis.cpp). Results are bit-identical for any count (the threads split
// the outputs, never a sum); the count only changes speed. The default is 1, whatever OpenMP's own default or OMP_NUM_THREADS say: the
// caller asks for more (the harness from run.threads or OMP_NUM_THREADS, docs/model.md §13).
namespace ttdyn::parallel {

// Sets the number of threads of those loops (n ≥ 1). Without OpenMP: no effect.
void set_thread_count(int n);
// The count the next parallel loop will use (1 without OpenMP, 1 until set).
int thread_count();

}  // namespace ttdyn::parallel
