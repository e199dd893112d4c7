#include "model/track/mixed_radix_fft.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::track {
namespace {

// Largest prime factor of n above 5, or 1 when n = 2^a·3^b·5^c.
int awkward_prime_factor(int n) {
  for (int f : {2, 3, 5})
    while (n % f == 0) n /= f;
  int largest = 1;
  for (int f = 7; f <= n; f += 2) {
    while (n % f == 0) {
      largest = f;
      n /= f;
    }
  }
  return largest;
}

}  // namespace

MixedRadixFft::MixedRadixFft(int length) : length_(length) {
  if (length < 1) throw std::invalid_argument("MixedRadixFft: length must be >= 1");
  p_ = awkward_prime_factor(length);
  m_ = length / p_;
  if (p_ > 1) {
    twiddle_.resize(length);
    for (int n2 = 0; n2 < p_; ++n2)
      for (int k1 = 0; k1 < m_; ++k1) {
        // Reduce the exponent mod L first so the angle stays in [0, 2π): exact to rounding.
        const long e = (static_cast<long>(n2) * k1) % length;
        const double a = -2.0 * M_PI * static_cast<double>(e) / length;
        twiddle_[n2 * m_ + k1] = Complex(std::cos(a), std::sin(a));
      }
    cos_.resize(p_);
    sin_.resize(p_);
    for (int j = 0; j < p_; ++j) {
      cos_[j] = std::cos(2.0 * M_PI * j / p_);
      sin_[j] = std::sin(2.0 * M_PI * j / p_);
    }
    sub_in_.assign(length, Complex(0.0, 0.0));
    sub_out_.assign(length, Complex(0.0, 0.0));
    scratch_.assign(2 * p_, Complex(0.0, 0.0));
  } else {
    sub_in_.assign(length, Complex(0.0, 0.0));
    sub_out_.assign(length, Complex(0.0, 0.0));
  }
  // Build kissfft's plan (and its scratch buffer) now so that fwd() never allocates. A length-1
  // DFT is the identity and is done without kissfft.
  if (m_ > 1) fft_.fwd(sub_out_.data(), sub_in_.data(), m_);
}

void MixedRadixFft::fwd(Complex* dst, const Complex* src) {
  if (p_ == 1) {
    if (m_ == 1) dst[0] = src[0];
    else fft_.fwd(dst, src, m_);
    return;
  }
  // Stride-p subsequences, one contiguous block of m per residue n₂, then their DFTs.
  for (int n2 = 0; n2 < p_; ++n2) {
    Complex* block = sub_in_.data() + n2 * m_;
    for (int n1 = 0; n1 < m_; ++n1) block[n1] = src[n1 * p_ + n2];
  }
  if (m_ > 1) {
    for (int n2 = 0; n2 < p_; ++n2)
      fft_.fwd(sub_out_.data() + n2 * m_, sub_in_.data() + n2 * m_, m_);
  } else {
    std::copy(sub_in_.begin(), sub_in_.end(), sub_out_.begin());
  }
  switch (p_) {
    case 7: butterflies<7>(dst); break;
    case 11: butterflies<11>(dst); break;
    case 13: butterflies<13>(dst); break;
    default: butterflies_generic(dst); break;
  }
}

// The p-point DFT of the twiddled t_j = e^{−2πi·j·k₁/L}·Y_j(k₁) for every k₁: with
// a_j = t_j + t_{p−j} and b_j = t_j − t_{p−j} (j = 1…(p−1)/2),
//   X_0 = t_0 + Σ a_j,   X_k, X_{p−k} = t_0 + Σ_j a_j·cos(2πjk/p) ∓ i·Σ_j b_j·sin(2πjk/p).
template <int P>
void MixedRadixFft::butterflies(Complex* dst) {
  constexpr int H = (P - 1) / 2;
  double c[P], s[P];
  for (int j = 0; j < P; ++j) {
    c[j] = cos_[j];
    s[j] = sin_[j];
  }
  const Complex* y = sub_out_.data();
  const Complex* w = twiddle_.data();
  for (int k1 = 0; k1 < m_; ++k1) {
    Complex t[P];
    t[0] = y[k1];
    for (int j = 1; j < P; ++j) t[j] = y[j * m_ + k1] * w[j * m_ + k1];
    Complex a[H + 1], b[H + 1];
    Complex x0 = t[0];
    for (int j = 1; j <= H; ++j) {
      a[j] = t[j] + t[P - j];
      b[j] = t[j] - t[P - j];
      x0 += a[j];
    }
    dst[k1] = x0;
    for (int k = 1; k <= H; ++k) {
      Complex re = t[0], im(0.0, 0.0);
      for (int j = 1; j <= H; ++j) {
        const int jk = (j * k) % P;
        re += c[jk] * a[j];
        im += s[jk] * b[j];
      }
      // −i·im = (im.imag, −im.real).
      const Complex rot(im.imag(), -im.real());
      dst[k1 + k * m_] = re + rot;
      dst[k1 + (P - k) * m_] = re - rot;
    }
  }
}

void MixedRadixFft::butterflies_generic(Complex* dst) {
  const int P = p_, H = (P - 1) / 2;
  Complex* a = scratch_.data();
  Complex* b = scratch_.data() + P;
  const Complex* y = sub_out_.data();
  const Complex* w = twiddle_.data();
  for (int k1 = 0; k1 < m_; ++k1) {
    const Complex t0 = y[k1];
    Complex x0 = t0;
    for (int j = 1; j <= H; ++j) {
      const Complex tj = y[j * m_ + k1] * w[j * m_ + k1];
      const Complex tpj = y[(P - j) * m_ + k1] * w[(P - j) * m_ + k1];
      a[j] = tj + tpj;
      b[j] = tj - tpj;
      x0 += a[j];
    }
    dst[k1] = x0;
    for (int k = 1; k <= H; ++k) {
      Complex re = t0, im(0.0, 0.0);
      for (int j = 1; j <= H; ++j) {
        const int jk = (j * k) % P;
        re += cos_[jk] * a[j];
        im += sin_[jk] * b[j];
      }
      const Complex rot(im.imag(), -im.real());
      dst[k1 + k * m_] = re + rot;
      dst[k1 + (P - k) * m_] = re - rot;
    }
  }
}

}  // namespace ttdyn::track
