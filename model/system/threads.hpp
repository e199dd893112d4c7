#pragma once
// Thread count of the train's parallel car loop (OpenMP, model/system/train.cpp). Results are
// bit-identical for any count (each car writes only its own data); the count only changes speed.
namespace ttdyn::system {

// Sets the number of threads of the car and connection loops (n ≥ 1). Without OpenMP: no-op.
void set_thread_count(int n);
// The count the next parallel loop will use (1 without OpenMP).
int thread_count();

}  // namespace ttdyn::system
