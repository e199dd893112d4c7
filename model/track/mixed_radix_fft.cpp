#include "model/track/mixed_radix_fft.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ttdyn::track {
namespace {

using Complex = MixedRadixFft::Complex;

// Written out so that no NaN-checking library multiply (__muldc3) is involved.
inline Complex mul(Complex a, Complex b) {
  return Complex(a.real() * b.real() - a.imag() * b.imag(),
                 a.real() * b.imag() + a.imag() * b.real());
}

}  // namespace

MixedRadixFft::MixedRadixFft(int length) : length_(length) {
  if (length < 1) throw std::invalid_argument("MixedRadixFft: length must be >= 1");
  int rest = length;
  while (rest % 4 == 0) radix_.push_back(4), rest /= 4;
  while (rest % 2 == 0) radix_.push_back(2), rest /= 2;
  for (int f = 3; rest > 1; f += 2)
    while (rest % f == 0) radix_.push_back(f), rest /= f;
  int n = length;
  int largest = 1;
  for (int P : radix_) {
    const int m = n / P;
    twiddle_at_.push_back(twiddle_.size());
    for (int p = 0; p < m; ++p)
      for (int t = 1; t < P; ++t) {
        // Exponent reduced mod n first so the angle stays in [0, 2π): exact to rounding.
        const long e = (static_cast<long>(p) * t) % n;
        const double a = -2.0 * M_PI * static_cast<double>(e) / n;
        twiddle_.emplace_back(std::cos(a), std::sin(a));
      }
    root_at_.push_back(cos_.size());
    for (int j = 0; j < P; ++j) {
      cos_.push_back(std::cos(2.0 * M_PI * j / P));
      sin_.push_back(std::sin(2.0 * M_PI * j / P));
    }
    largest = std::max(largest, P);
    n = m;
  }
  work_.assign(length, Complex(0.0, 0.0));
  scratch_.assign(3 * largest, Complex(0.0, 0.0));
}

void MixedRadixFft::fwd(Complex* dst, const Complex* src) {
  const int stages = static_cast<int>(radix_.size());
  if (stages == 0) {
    dst[0] = src[0];
    return;
  }
  // Ping-pong between dst and work_, starting so that the last stage writes dst.
  const Complex* in = src;
  int n = length_, s = 1;
  for (int i = 0; i < stages; ++i) {
    Complex* out = (stages - 1 - i) % 2 == 0 ? dst : work_.data();
    const Complex* tw = twiddle_.data() + twiddle_at_[i];
    const double* c = cos_.data() + root_at_[i];
    const double* sn = sin_.data() + root_at_[i];
    switch (radix_[i]) {
      case 2: stage2(n, s, in, out, tw); break;
      case 4: stage4(n, s, in, out, tw); break;
      case 3: stage_odd<3>(n, s, in, out, tw, c, sn); break;
      case 5: stage_odd<5>(n, s, in, out, tw, c, sn); break;
      case 7: stage_odd<7>(n, s, in, out, tw, c, sn); break;
      default: stage_generic(radix_[i], n, s, in, out, tw, c, sn); break;
    }
    in = out;
    s *= radix_[i];
    n /= radix_[i];
  }
}

void MixedRadixFft::stage2(int n, int s, const Complex* x, Complex* y, const Complex* tw) const {
  const int m = n / 2;
  for (int p = 0; p < m; ++p) {
    const Complex w = tw[p];
    for (int q = 0; q < s; ++q) {
      const Complex a = x[q + s * p], b = x[q + s * (p + m)];
      y[q + s * (2 * p)] = a + b;
      y[q + s * (2 * p + 1)] = mul(a - b, w);
    }
  }
}

void MixedRadixFft::stage4(int n, int s, const Complex* x, Complex* y, const Complex* tw) const {
  const int m = n / 4;
  for (int p = 0; p < m; ++p) {
    const Complex w1 = tw[3 * p], w2 = tw[3 * p + 1], w3 = tw[3 * p + 2];
    for (int q = 0; q < s; ++q) {
      const Complex a0 = x[q + s * p], a1 = x[q + s * (p + m)], a2 = x[q + s * (p + 2 * m)],
                    a3 = x[q + s * (p + 3 * m)];
      const Complex e0 = a0 + a2, e1 = a0 - a2, o0 = a1 + a3, o1 = a1 - a3;
      const Complex mi_o1(o1.imag(), -o1.real());  // −i·o1 (e^{−2πi/4} = −i)
      Complex* o = y + q + s * (4 * p);
      o[0] = e0 + o0;
      o[s] = mul(e1 + mi_o1, w1);
      o[2 * s] = mul(e0 - o0, w2);
      o[3 * s] = mul(e1 - mi_o1, w3);
    }
  }
}

// Odd radix P: with a_j + a_{P−j} = σ_j and a_j − a_{P−j} = δ_j (j = 1…(P−1)/2),
//   b_0 = a_0 + Σ σ_j,   b_k, b_{P−k} = a_0 + Σ_j σ_j·cos(2πjk/P) ∓ i·Σ_j δ_j·sin(2πjk/P).
template <int P>
void MixedRadixFft::stage_odd(int n, int s, const Complex* x, Complex* y, const Complex* tw,
                              const double* c, const double* sn) const {
  constexpr int H = (P - 1) / 2;
  const int m = n / P;
  for (int p = 0; p < m; ++p) {
    const Complex* w = tw + p * (P - 1);
    for (int q = 0; q < s; ++q) {
      Complex a[P];
      for (int r = 0; r < P; ++r) a[r] = x[q + s * (p + r * m)];
      Complex sum[H + 1], dif[H + 1];
      Complex b0 = a[0];
      for (int j = 1; j <= H; ++j) {
        sum[j] = a[j] + a[P - j];
        dif[j] = a[j] - a[P - j];
        b0 += sum[j];
      }
      Complex* o = y + q + s * (P * p);
      o[0] = b0;
      for (int k = 1; k <= H; ++k) {
        Complex re = a[0], im(0.0, 0.0);
        for (int j = 1; j <= H; ++j) {
          const int jk = (j * k) % P;
          re += c[jk] * sum[j];
          im += sn[jk] * dif[j];
        }
        const Complex rot(im.imag(), -im.real());  // −i·im
        o[k * s] = mul(re + rot, w[k - 1]);
        o[(P - k) * s] = mul(re - rot, w[P - k - 1]);
      }
    }
  }
}

void MixedRadixFft::stage_generic(int P, int n, int s, const Complex* x, Complex* y,
                                  const Complex* tw, const double* c, const double* sn) {
  // The same butterfly as stage_odd with P known only at run time (scratch preallocated).
  const int H = (P - 1) / 2;
  const int m = n / P;
  Complex* a = scratch_.data();
  Complex* sum = scratch_.data() + P;
  Complex* dif = scratch_.data() + 2 * P;
  for (int p = 0; p < m; ++p) {
    const Complex* w = tw + p * (P - 1);
    for (int q = 0; q < s; ++q) {
      for (int r = 0; r < P; ++r) a[r] = x[q + s * (p + r * m)];
      Complex b0 = a[0];
      for (int j = 1; j <= H; ++j) {
        sum[j] = a[j] + a[P - j];
        dif[j] = a[j] - a[P - j];
        b0 += sum[j];
      }
      Complex* o = y + q + s * (P * p);
      o[0] = b0;
      for (int k = 1; k <= H; ++k) {
        Complex re = a[0], im(0.0, 0.0);
        for (int j = 1; j <= H; ++j) {
          const int jk = (j * k) % P;
          re += c[jk] * sum[j];
          im += sn[jk] * dif[j];
        }
        const Complex rot(im.imag(), -im.real());
        o[k * s] = mul(re + rot, w[k - 1]);
        o[(P - k) * s] = mul(re - rot, w[P - k - 1]);
      }
    }
  }
}

}  // namespace ttdyn::track
