#pragma once
// Random phases that are the same on every machine (docs/model.md §8): std::mt19937_64 is fully
// specified by the standard, std::uniform_real_distribution is not, so the raw 64-bit output is
// mapped to [0, 1) by hand: the top 53 bits times 2^-53 (exact in a double).
#include <cmath>
#include <cstdint>
#include <random>

namespace ttdyn::excitation {

class SeededPhases {
 public:
  explicit SeededPhases(std::uint64_t seed) : gen_(seed) {}
  // Uniform in [0, 1), exactly k·2^-53 for integer k.
  double next_unit() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  // Uniform phase in [0, 2π).
  double next_phase() { return 2.0 * M_PI * next_unit(); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace ttdyn::excitation
