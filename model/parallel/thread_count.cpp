#include "model/parallel/thread_count.hpp"

#include <atomic>
#include <stdexcept>

namespace ttdyn::parallel {

namespace {
// One thread unless asked: OpenMP's own default is one thread per core, which oversubscribes a
// machine that runs several processes (CTest -j2, a sweep's --jobs) and leaves the idle threads
// spinning in libgomp between the per-step parallel loops. The loops pass this count explicitly
// (num_threads), so OpenMP's global setting and OMP_NUM_THREADS do not reach them.
std::atomic<int> g_thread_count{1};
}  // namespace

void set_thread_count(int n) {
  if (n < 1) throw std::invalid_argument("threads: the thread count must be >= 1");
  g_thread_count.store(n, std::memory_order_relaxed);
}

int thread_count() {
#ifdef _OPENMP
  return g_thread_count.load(std::memory_order_relaxed);
#else
  return 1;
#endif
}

}  // namespace ttdyn::parallel
