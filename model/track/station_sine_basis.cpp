#include "model/track/station_sine_basis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "model/parallel/thread_count.hpp"

namespace ttdyn::track {
namespace {

// Below this many stations (two cars) the work of a read or a scatter (≈ 20 k products per
// station at 1000 modes) does not pay for waking a second thread.
constexpr int kMinStationsForThreads = 8;

constexpr int kR = StationSineBasis::kReadColumns;
constexpr int kL = StationSineBasis::kLoadColumns;

// The kernels are also compiled for AVX2 and chosen at load time where the processor has it
// (twice the vector width). Without FMA: every product is rounded before its sum on both paths,
// and the lanes run over the independent outputs, so both give the same bits.
// Not under the sanitizers: their runtime and the load-time choice (an ifunc) are kept apart.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TTDYN_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TTDYN_SANITIZED 1
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(TTDYN_SANITIZED)
#define TTDYN_WIDE_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define TTDYN_WIDE_KERNEL
#endif

// NS stations at once share every panel row they read (register blocking); each accumulator is
// one sum over k in ascending order.
template <int NS>
inline void read_stations(const double* const* b, int modes, const double* panel, double* out) {
  double acc[NS][kR] = {};
  for (int k = 0; k < modes; ++k) {
    const double* g = panel + std::size_t(k) * kR;
    for (int i = 0; i < NS; ++i) {
      const double bk = b[i][k];
      for (int c = 0; c < kR; ++c) acc[i][c] += bk * g[c];
    }
  }
  for (int i = 0; i < NS; ++i)
    for (int c = 0; c < kR; ++c) out[i * kR + c] = acc[i][c];
}

// KB consecutive modes k0 … k0+KB−1 at once; each accumulator is one sum over the stations in
// ascending order.
template <int KB>
inline void scatter_modes(const StationSineBasis& basis, int k0, const double* loads, double* out) {
  double acc[KB][kL] = {};
  for (int s = 0; s < basis.stations(); ++s) {
    const double* b = basis.station(s) + k0;
    const double* p = loads + std::size_t(s) * kL;
    for (int i = 0; i < KB; ++i)
      for (int c = 0; c < kL; ++c) acc[i][c] += b[i] * p[c];
  }
  for (int i = 0; i < KB; ++i)
    for (int c = 0; c < kL; ++c) out[std::size_t(k0 + i) * kL + c] = acc[i][c];
}

// Stations [s0, s1) (pairs, then a lone last one), resp. modes [k0, k1) (blocks of four, then
// single modes): one call per thread, so that the clone is chosen once per part of the work.
TTDYN_WIDE_KERNEL void read_range(const StationSineBasis& basis, int s0, int s1, const double* panel,
                                  double* out) {
  int s = s0;
  for (; s + 1 < s1; s += 2) {
    const double* b[2] = {basis.station(s), basis.station(s + 1)};
    read_stations<2>(b, basis.modes(), panel, out + std::size_t(s) * kR);
  }
  if (s < s1) {
    const double* b[1] = {basis.station(s)};
    read_stations<1>(b, basis.modes(), panel, out + std::size_t(s) * kR);
  }
}
TTDYN_WIDE_KERNEL void scatter_range(const StationSineBasis& basis, int k0, int k1,
                                     const double* loads, double* out) {
  int k = k0;
  for (; k + 4 <= k1; k += 4) scatter_modes<4>(basis, k, loads, out);
  for (; k < k1; ++k) scatter_modes<1>(basis, k, loads, out);
}

#ifdef _OPENMP
int this_thread() { return omp_get_thread_num(); }
int team_size() { return omp_get_num_threads(); }
#else
int this_thread() { return 0; }
int team_size() { return 1; }
#endif

// Part t of n of [0, count) in units of `grain` (whole station pairs, whole blocks of modes).
struct Part {
  int begin, end;
};
Part part(int count, int grain, int t, int n) {
  const int units = (count + grain - 1) / grain;
  const int b = units * t / n, e = units * (t + 1) / n;
  return {std::min(count, b * grain), std::min(count, e * grain)};
}

}  // namespace

void StationSineBasis::reset(int modes, int capacity) {
  if (modes < 0 || capacity < 0) throw std::invalid_argument("StationSineBasis: negative size");
  m_ = modes;
  capacity_ = capacity;
  active_ = 0;
  basis_.assign(std::size_t(modes) * capacity, 0.0);
}

void StationSineBasis::set_station(int s, double xi, double length) {
  if (s < 0 || s >= capacity_) throw std::out_of_range("StationSineBasis: station beyond capacity");
  double* b = basis_.data() + std::size_t(s) * m_;
  // The argument as the direct formula writes it, so the basis is that of std::sin exactly.
  for (int k = 1; k <= m_; ++k) b[k - 1] = std::sin(k * M_PI * xi / length);
  if (s >= active_) active_ = s + 1;
}

void StationSineBasis::read(const double* panel, double* out) const {
  const int threads = parallel::thread_count();
#pragma omp parallel num_threads(threads) if (threads > 1 && active_ >= kMinStationsForThreads)
  {
    const Part p = part(active_, 2, this_thread(), team_size());
    read_range(*this, p.begin, p.end, panel, out);
  }
}

void StationSineBasis::scatter(const double* loads, double* out) const {
  const int threads = parallel::thread_count();
#pragma omp parallel num_threads(threads) if (threads > 1 && active_ >= kMinStationsForThreads)
  {
    const Part p = part(m_, 4, this_thread(), team_size());
    scatter_range(*this, p.begin, p.end, loads, out);
  }
}

}  // namespace ttdyn::track
