#pragma once
// Complex forward DFT  X_k = Σ_n x_n·e^{−2πi·kn/L}  (the convention of Eigen::FFT::fwd) of a fixed
// length L: a self-sorting (Stockham) mixed-radix FFT with hand-written butterflies for the
// radices 4, 2, 3, 5, 7 and a generic one for any other prime.
//
// Why: kissfft (Eigen's default backend, BSD — docs/model.md §2) has dedicated butterflies only for the
// radices 2, 3, 4 and 5; any other prime goes through its generic O(p²) butterfly with a modulo per
// term, which makes the track's 2N = 1400 = 2³·5²·7 transform about 2.5× slower than a 1440-point
// one (suites/bench/track_fft.cpp), and its recursion reads the twiddles with a stride.
// One stage of radix P on a sub-transform of length n = P·m (decimation in frequency, e.g. Van Loan,
// Computational Frameworks for the FFT, §1.7 "the Stockham framework"): for p < m and the s
// interleaved sub-transforms q < s of this stage,
//     b_t = Σ_{r<P} x[q + s·(p + r·m)]·e^{−2πi·rt/P},   y[q + s·(P·p + t)] = b_t·e^{−2πi·pt/n},
// then the next stage works on length m with stride s·P; after the last stage the output is in
// natural order (no bit reversal). Odd radices use the symmetry x_j ± x_{P−j}: about (P−1)²/4
// complex-by-real products per butterfly instead of P².
//
// Twiddles are exact sincos values per stage (no recurrence); nothing allocates after
// construction.
#include <complex>
#include <cstddef>
#include <vector>

namespace ttdyn::track {

class MixedRadixFft {
 public:
  using Complex = std::complex<double>;

  MixedRadixFft() = default;
  explicit MixedRadixFft(int length);

  int length() const { return length_; }
  // The radix of every stage in order (4s first, then 2, then odd primes ascending); empty for
  // L = 1.
  const std::vector<int>& radices() const { return radix_; }

  // dst = DFT(src), both of length(); dst and src must not overlap.
  void fwd(Complex* dst, const Complex* src);

 private:
  void stage2(int n, int s, const Complex* x, Complex* y, const Complex* tw) const;
  void stage4(int n, int s, const Complex* x, Complex* y, const Complex* tw) const;
  template <int P>
  void stage_odd(int n, int s, const Complex* x, Complex* y, const Complex* tw,
                 const double* c, const double* sn) const;
  void stage_generic(int P, int n, int s, const Complex* x, Complex* y, const Complex* tw,
                     const double* c, const double* sn);

  int length_ = 0;
  std::vector<int> radix_;
  std::vector<std::size_t> twiddle_at_, root_at_;  // per stage: offsets into twiddle_, cos_/sin_
  std::vector<Complex> twiddle_;                   // stage i: [p·(P−1) + t − 1] = e^{−2πi·pt/n_i}
  std::vector<double> cos_, sin_;                  // stage i: [j] = cos, sin of 2πj/P
  std::vector<Complex> work_, scratch_;
};

}  // namespace ttdyn::track
