#pragma once
// Rail deflections at all sleepers and the modal forces of all pad reactions (docs/model.md §6).
//
// The sleepers sit on a uniform grid ξ_n = ε + n·d, n = 0…N−1, with l_r = N·d, so with
// θ_kn = kπξ_n/l_r = kπε/l_r + πkn/N:
//   synthesis  u_n = Σ_{k=1..M} [s_k·sin θ_kn + c_k·cos θ_kn] = Re Σ_k (c_k − i·s_k)·e^{ikπε/l_r}·e^{iπkn/N}
//   adjoint    F_k = Σ_n R_n·sin θ_kn = Im( e^{ikπε/l_r} · Σ_n R_n·e^{iπkn/N} )
// e^{iπkn/N} is 2N-periodic in k, so modes above the sleeper count alias on the grid; a complex
// FFT of length 2N with the twiddle e^{ikπε/l_r} handles any M exactly: the synthesis folds the
// twiddled coefficients k ↦ k mod 2N before one transform (a length-2N sine transform would be
// wrong for M > N), the adjoint reads R̂_{k mod 2N}. The transform length 2N together with
// folding is equivalent to the zero-padded length ≥ 2·max(M, N) of docs/model.md §6 and cheaper for M > N.
// A direct O(N·M) summation with std::sin/std::cos is kept for tests and the benchmark.
//
// Twiddles come from a rotation recurrence re-seeded with exact sincos every 64 modes, so their
// error stays below ~1e-14. Nothing allocates after construction. The FFT is mixed_radix_fft.hpp
// (a Stockham mixed-radix FFT with hand-written butterflies, ≈ 3.5× kissfft at 2N = 1400).
#include <complex>
#include <vector>

#include "model/track/mixed_radix_fft.hpp"

namespace ttdyn::track {

enum class TransformMethod { fast, direct };

class ShiftedSineTransform {
 public:
  ShiftedSineTransform() = default;
  // points N (sleepers), modes M, window length l_r.
  ShiftedSineTransform(int points, int modes, double length);

  int points() const { return n_; }
  int modes() const { return m_; }

  // u[n] = Σ_k s[k−1]·sin θ_kn + c[k−1]·cos θ_kn; `c` may be nullptr (pure sine synthesis).
  void synthesize(const double* s, const double* c, double offset, double* u,
                  TransformMethod method = TransformMethod::fast);
  // f[k−1] = Σ_n r[n]·sin θ_kn (overwrites f).
  void adjoint(const double* r, double offset, double* f,
               TransformMethod method = TransformMethod::fast);

  // Two real transforms with the same offset in one complex FFT: the inputs are made Hermitian
  // (x_j + conj(x_{−j}))/2 so that each synthesis comes out real, and the second rides on the
  // imaginary part; the adjoint separates the spectra of two real inputs by the same symmetry.
  void synthesize_pair(const double* s1, const double* c1, const double* s2, const double* c2,
                       double offset, double* u1, double* u2,
                       TransformMethod method = TransformMethod::fast);
  void adjoint_pair(const double* r1, const double* r2, double offset, double* f1, double* f2,
                    TransformMethod method = TransformMethod::fast);

 private:
  void compute_twiddles(double offset);
  // buf[j] = conj(Σ_{k ≡ j mod 2N} (c_k − i·s_k)·e^{ikπε/l_r}) (twiddles already computed).
  void fold(const double* s, const double* c, std::vector<std::complex<double>>& buf) const;
  double twiddle_offset_ = -1.0;
  int n_ = 0, m_ = 0;
  double length_ = 0.0;
  std::vector<std::complex<double>> twiddle_, buf_in_, buf_out_;
  MixedRadixFft fft_;  // length 2N
};

}  // namespace ttdyn::track
