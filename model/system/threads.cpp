#include "model/system/threads.hpp"

#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ttdyn::system {

void set_thread_count(int n) {
  if (n < 1) throw std::invalid_argument("threads: the thread count must be >= 1");
#ifdef _OPENMP
  omp_set_num_threads(n);
#endif
}

int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace ttdyn::system
