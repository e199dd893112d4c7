#pragma once
// Complex forward DFT  X_k = Σ_n x_n·e^{−2πi·kn/L}  (the convention of Eigen::FFT::fwd) of a fixed
// length L, with one Cooley–Tukey level peeled off by hand when L has a prime factor p > 5.
//
// Why: kissfft (Eigen's default backend, BSD — DESIGN §2) has dedicated butterflies only for the
// radices 2, 3, 4 and 5; any other prime goes through its generic O(p²) butterfly with a modulo per
// term, which makes the track's 2N = 1400 = 2³·5²·7 transform about 2.5× slower than a 1440-point
// one (suites/bench/track_step.cpp). Decimation in time with L = p·m, n = p·n₁ + n₂, k = k₁ + m·k₂:
//     X_{k₁+m·k₂} = Σ_{n₂<p} e^{−2πi·n₂k₂/p} · [ e^{−2πi·n₂k₁/L} · Y_{n₂}(k₁) ],
//     Y_{n₂} = length-m DFT of the stride-p subsequence x_{p·n₁+n₂}
// (e.g. Oppenheim & Schafer, Discrete-Time Signal Processing, §9.5 "FFTs for composite N"): p Eigen
// FFTs of the smooth length m, then m hand-written p-point DFTs that use the symmetry
// x_j ± x_{p−j} (about (p−1)²/4 complex-by-real products each instead of p²).
// Only one prime factor is peeled (the largest one above 5); the rest is left to kissfft.
//
// Twiddles are exact sincos values (no recurrence); nothing allocates after construction.
#include <complex>
#include <vector>

#include <unsupported/Eigen/FFT>

namespace ttdyn::track {

class MixedRadixFft {
 public:
  using Complex = std::complex<double>;

  MixedRadixFft() = default;
  explicit MixedRadixFft(int length);

  int length() const { return length_; }
  // The factor p handled by hand (1 when L has no prime factor above 5: plain kissfft).
  int peeled_radix() const { return p_; }

  // dst = DFT(src), both of length(); dst and src must not overlap.
  void fwd(Complex* dst, const Complex* src);

 private:
  template <int P>
  void butterflies(Complex* dst);
  void butterflies_generic(Complex* dst);

  int length_ = 0, p_ = 1, m_ = 0;
  std::vector<Complex> twiddle_;   // [n₂·m + k₁] = e^{−2πi·n₂k₁/L}
  std::vector<double> cos_, sin_;  // [j] = cos, sin of 2πj/p
  std::vector<Complex> sub_in_, sub_out_, scratch_;
  Eigen::FFT<double> fft_;
};

}  // namespace ttdyn::track
