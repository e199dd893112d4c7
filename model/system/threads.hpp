#pragma once
// Thread count of the train's parallel car and connection loops (OpenMP, model/system/train.cpp).
// Results are bit-identical for any count (each car writes only its own data); the count only
// changes speed. The default is 1, whatever OpenMP's own default or OMP_NUM_THREADS say: the
// caller asks for more (the harness from run.threads or OMP_NUM_THREADS, docs/model.md §13).
namespace ttdyn::system {

// Sets the number of threads of the car and connection loops (n ≥ 1). Without OpenMP: no effect.
void set_thread_count(int n);
// The count the next parallel loop will use (1 without OpenMP, 1 until set).
int thread_count();

}  // namespace ttdyn::system
