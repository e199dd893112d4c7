#include "model/track/sine_transform.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::track {

ShiftedSineTransform::ShiftedSineTransform(int points, int modes, double length)
    : n_(points), m_(modes), length_(length), twiddle_(modes), buf_in_(2 * points),
      buf_out_(2 * points) {
  if (points < 1 || modes < 1 || !(length > 0.0))
    throw std::invalid_argument("ShiftedSineTransform: points, modes and length must be positive");
  fft_ = MixedRadixFft(2 * n_);  // plans and scratch now, so the first step does not allocate
}

void ShiftedSineTransform::compute_twiddles(double offset) {
  if (offset == twiddle_offset_) return;  // the same window offset for all transforms of a step
  twiddle_offset_ = offset;
  const double phi = M_PI * offset / length_;
  const std::complex<double> step(std::cos(phi), std::sin(phi));
  std::complex<double> z;
  for (int k = 1; k <= m_; ++k) {
    if ((k - 1) % 64 == 0) {
      z = std::complex<double>(std::cos(k * phi), std::sin(k * phi));
    } else {
      z *= step;
    }
    twiddle_[k - 1] = z;
  }
}

void ShiftedSineTransform::synthesize(const double* s, const double* c, double offset, double* u,
                                      TransformMethod method) {
  if (method == TransformMethod::direct) {
    for (int n = 0; n < n_; ++n) {
      const double xi = offset + n * (length_ / n_);
      double acc = 0.0;
      for (int k = 1; k <= m_; ++k) {
        const double th = k * M_PI * xi / length_;
        acc += s[k - 1] * std::sin(th);
        if (c) acc += c[k - 1] * std::cos(th);
      }
      u[n] = acc;
    }
    return;
  }
  compute_twiddles(offset);
  fold(s, c, buf_in_);
  fft_.fwd(buf_out_.data(), buf_in_.data());
  for (int n = 0; n < n_; ++n) u[n] = buf_out_[n].real();
}

void ShiftedSineTransform::fold(const double* s, const double* c,
                                std::vector<std::complex<double>>& buf) const {
  const int L = 2 * n_;
  std::fill(buf.begin(), buf.end(), std::complex<double>(0.0, 0.0));
  for (int k = 1; k <= m_; ++k) {
    const std::complex<double> coef(c ? c[k - 1] : 0.0, -s[k - 1]);
    // Fold: e^{iπkn/N} = e^{2πi(k mod 2N)n/(2N)}. Eigen's fwd uses e^{−2πi jn/L}; conjugating the
    // input and taking the real part of the output gives the + sign without a scaled inverse.
    buf[k % L] += std::conj(coef * twiddle_[k - 1]);
  }
}

void ShiftedSineTransform::synthesize_pair(const double* s1, const double* c1, const double* s2,
                                           const double* c2, double offset, double* u1,
                                           double* u2, TransformMethod method) {
  if (method == TransformMethod::direct) {
    synthesize(s1, c1, offset, u1, method);
    synthesize(s2, c2, offset, u2, method);
    return;
  }
  compute_twiddles(offset);
  const int L = 2 * n_;
  // Hermitian parts: Re(fwd(x))_n = fwd(h)_n with h_j = (x_j + conj(x_{L−j}))/2, a real output;
  // h1 + i·h2 then transforms to u1 + i·u2. The folded coefficient x_j of mode k (j = k mod L)
  // enters h at j as x_j/2 and at L − j as conj(x_j)/2, so both inputs are folded straight into
  // one buffer (no separate fold and symmetrization passes).
  std::fill(buf_out_.begin(), buf_out_.end(), std::complex<double>(0.0, 0.0));
  for (int k = 1; k <= m_; ++k) {
    const int j = k % L, jm = j == 0 ? 0 : L - j;
    const double tr = twiddle_[k - 1].real(), ti = twiddle_[k - 1].imag();
    // x = conj((c − i·s)·τ)/2 for each input, as in fold().
    const double ca = c1 ? c1[k - 1] : 0.0, cb = c2 ? c2[k - 1] : 0.0;
    const double a1 = 0.5 * (ca * tr + s1[k - 1] * ti), b1 = 0.5 * (s1[k - 1] * tr - ca * ti);
    const double a2 = 0.5 * (cb * tr + s2[k - 1] * ti), b2 = 0.5 * (s2[k - 1] * tr - cb * ti);
    buf_out_[j] += std::complex<double>(a1 - b2, b1 + a2);    // x1 + i·x2
    buf_out_[jm] += std::complex<double>(a1 + b2, a2 - b1);   // conj(x1) + i·conj(x2)
  }
  fft_.fwd(buf_in_.data(), buf_out_.data());
  for (int n = 0; n < n_; ++n) {
    u1[n] = buf_in_[n].real();
    u2[n] = buf_in_[n].imag();
  }
}

void ShiftedSineTransform::adjoint_pair(const double* r1, const double* r2, double offset,
                                        double* f1, double* f2, TransformMethod method) {
  if (method == TransformMethod::direct) {
    adjoint(r1, offset, f1, method);
    adjoint(r2, offset, f2, method);
    return;
  }
  compute_twiddles(offset);
  const int L = 2 * n_;
  for (int n = 0; n < n_; ++n) buf_in_[n] = std::complex<double>(r1[n], r2[n]);
  for (int n = n_; n < L; ++n) buf_in_[n] = std::complex<double>(0.0, 0.0);
  fft_.fwd(buf_out_.data(), buf_in_.data());
  // Z = R1 + i·R2 with R1, R2 spectra of real inputs: R1_j = (Z_j + conj Z_{−j})/2,
  // R2_j = (Z_j − conj Z_{−j})/(2i).
  // In real arithmetic with z = Z_j, w = Z_{−j}: R1 = ((z_r + w_r) + i(z_i − w_i))/2,
  // R2 = ((z_i + w_i) + i(w_r − z_r))/2, and Im(τ·conj(R)) = τ_i·R_r − τ_r·R_i.
  for (int k = 1; k <= m_; ++k) {
    const int j = k % L;
    const std::complex<double> z = buf_out_[j], w = buf_out_[j == 0 ? 0 : L - j];
    const double tr = twiddle_[k - 1].real(), ti = twiddle_[k - 1].imag();
    f1[k - 1] = 0.5 * (ti * (z.real() + w.real()) - tr * (z.imag() - w.imag()));
    f2[k - 1] = 0.5 * (ti * (z.imag() + w.imag()) - tr * (w.real() - z.real()));
  }
}

void ShiftedSineTransform::adjoint(const double* r, double offset, double* f,
                                   TransformMethod method) {
  if (method == TransformMethod::direct) {
    for (int k = 1; k <= m_; ++k) {
      double acc = 0.0;
      for (int n = 0; n < n_; ++n) {
        const double xi = offset + n * (length_ / n_);
        acc += r[n] * std::sin(k * M_PI * xi / length_);
      }
      f[k - 1] = acc;
    }
    return;
  }
  compute_twiddles(offset);
  const int L = 2 * n_;
  for (int n = 0; n < n_; ++n) buf_in_[n] = std::complex<double>(r[n], 0.0);
  for (int n = n_; n < L; ++n) buf_in_[n] = std::complex<double>(0.0, 0.0);
  fft_.fwd(buf_out_.data(), buf_in_.data());
  // fwd gives Σ_n r_n e^{−2πi jn/L}; its conjugate is Σ_n r_n e^{+iπjn/N}.
  for (int k = 1; k <= m_; ++k)
    f[k - 1] = (twiddle_[k - 1] * std::conj(buf_out_[k % L])).imag();
}

}  // namespace ttdyn::track
