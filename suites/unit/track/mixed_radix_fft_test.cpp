// The Stockham mixed-radix FFT (model/track/mixed_radix_fft.hpp) against a direct DFT summed in
// long double and against Eigen's FFT, for lengths with the factor 7 (the track's 2N = 1400), with
// 11, 13, 17 (the generic butterfly), with 3 and without odd primes, and degenerate ones (1, 7, 7²).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "model/track/mixed_radix_fft.hpp"

namespace {

using ttdyn::track::MixedRadixFft;
using Complex = std::complex<double>;

double uniform(std::mt19937_64& g) { return (double(g() >> 11) * 0x1.0p-53) * 2.0 - 1.0; }

// X_k = Σ x_n e^{−2πi kn/L}, exponent reduced mod L and summed in long double: its own error is
// ~1e-18·|X|, far below the 1e-12 checked.
std::vector<Complex> direct_dft(const std::vector<Complex>& x) {
  const long L = static_cast<long>(x.size());
  std::vector<long double> c(L), s(L);  // the L roots of unity, e^{−2πi e/L} = c_e + i·s_e
  for (long e = 0; e < L; ++e) {
    const long double a = -2.0L * 3.14159265358979323846264338327950288L *
                          static_cast<long double>(e) / static_cast<long double>(L);
    c[e] = std::cos(a);
    s[e] = std::sin(a);
  }
  std::vector<Complex> out(x.size());
  for (long k = 0; k < L; ++k) {
    long double re = 0.0L, im = 0.0L;
    for (long n = 0; n < L; ++n) {
      const long e = (k * n) % L;
      re += x[n].real() * c[e] - x[n].imag() * s[e];
      im += x[n].real() * s[e] + x[n].imag() * c[e];
    }
    out[k] = Complex(static_cast<double>(re), static_cast<double>(im));
  }
  return out;
}

double relative_max_error(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  double err = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    err = std::max(err, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return err / scale;
}

struct LengthCase {
  int length;
  std::vector<int> radices;  // expected stages: 4s, then 2, then odd primes ascending
};

class MixedRadixAgreement : public ::testing::TestWithParam<LengthCase> {};

TEST_P(MixedRadixAgreement, EqualsDirectDftToRoundOff) {
  const int L = GetParam().length;
  MixedRadixFft fft(L);
  EXPECT_EQ(fft.length(), L);
  EXPECT_EQ(fft.radices(), GetParam().radices);
  std::mt19937_64 g(777u + L);
  std::vector<Complex> x(L), y(L);
  for (int trial = 0; trial < 2; ++trial) {
    for (auto& v : x) v = Complex(uniform(g), uniform(g));
    fft.fwd(y.data(), x.data());
    // An FFT in double has an error growing like ε·log L (~1e-15 here); 1e-12 leaves room for the
    // twiddle products yet catches a wrong twiddle, root or index (an O(1) error).
    EXPECT_LT(relative_max_error(y, direct_dft(x)), 1e-12) << "L = " << L;
  }
}

INSTANTIATE_TEST_SUITE_P(Lengths, MixedRadixAgreement,
                         ::testing::Values(LengthCase{1400, {4, 2, 5, 5, 7}},
                                           LengthCase{700, {4, 5, 5, 7}},
                                           LengthCase{1200, {4, 4, 3, 5, 5}},
                                           LengthCase{1100, {4, 5, 5, 11}},
                                           LengthCase{182, {2, 7, 13}},
                                           LengthCase{170, {2, 5, 17}}, LengthCase{7, {7}},
                                           LengthCase{49, {7, 7}}, LengthCase{1, {}}));

TEST(MixedRadixFft, MatchesEigenFftForTheTrackLength) {
  // The track transform (2N = 1400) must be interchangeable with Eigen's: same sign and scaling.
  const int L = 1400;
  MixedRadixFft fft(L);
  Eigen::FFT<double> ref;
  std::mt19937_64 g(99u);
  std::vector<Complex> x(L), y(L), z(L);
  for (auto& v : x) v = Complex(uniform(g), uniform(g));
  fft.fwd(y.data(), x.data());
  ref.fwd(z.data(), x.data(), L);
  EXPECT_LT(relative_max_error(y, z), 1e-13);  // both ~1e-15 from the exact DFT
}

TEST(MixedRadixFft, IsDeterministic) {
  // Same input → the same bits (house rule); the work buffer carries no state between calls.
  const int L = 1400;
  MixedRadixFft fft(L);
  std::mt19937_64 g(5u);
  std::vector<Complex> x(L), a(L), b(L), other(L);
  for (auto& v : x) v = Complex(uniform(g), uniform(g));
  for (auto& v : other) v = Complex(uniform(g), uniform(g));
  fft.fwd(a.data(), x.data());
  fft.fwd(b.data(), other.data());
  fft.fwd(b.data(), x.data());
  for (int i = 0; i < L; ++i) {
    EXPECT_EQ(a[i].real(), b[i].real());
    EXPECT_EQ(a[i].imag(), b[i].imag());
  }
}

TEST(MixedRadixFft, RejectsNonPositiveLength) {
  EXPECT_THROW(MixedRadixFft(0), std::invalid_argument);
}

}  // namespace
