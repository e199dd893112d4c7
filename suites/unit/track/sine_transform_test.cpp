// Fast (FFT) vs direct shifted sine transforms (docs/model.md §6): random inputs, any offset, mode counts
// below, at and above the sleeper count (aliasing), N = 250…2000.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "model/track/sine_transform.hpp"

namespace {

using ttdyn::track::ShiftedSineTransform;
using ttdyn::track::TransformMethod;

// Uniform [−1, 1) from the top 53 bits of mt19937_64: the same numbers on every platform.
double uniform_pm1(std::mt19937_64& g) { return (double(g() >> 11) * 0x1.0p-53) * 2.0 - 1.0; }

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

struct Case {
  int points, modes;
};

class TransformAgreement : public ::testing::TestWithParam<Case> {};

TEST_P(TransformAgreement, FastEqualsDirectForRandomInputsAndOffsets) {
  const auto [n, m] = GetParam();
  const double d = 0.6, L = n * d;
  ShiftedSineTransform tr(n, m, L);
  std::mt19937_64 g(12345u + n * 7919u + m);
  std::vector<double> s(m), c(m), r(n), u_fast(n), u_direct(n), f_fast(m), f_direct(m);
  for (int trial = 0; trial < 4; ++trial) {
    for (auto& x : s) x = uniform_pm1(g);
    for (auto& x : c) x = uniform_pm1(g);
    for (auto& x : r) x = uniform_pm1(g);
    // Offsets: 0 (a sleeper on the hinge), just below d, and random in between.
    const double offset = trial == 0 ? 0.0 : trial == 1 ? d * (1.0 - 1e-12) : d * 0.5 * (1.0 + uniform_pm1(g));
    tr.synthesize(s.data(), c.data(), offset, u_fast.data(), TransformMethod::fast);
    tr.synthesize(s.data(), c.data(), offset, u_direct.data(), TransformMethod::direct);
    tr.adjoint(r.data(), offset, f_fast.data(), TransformMethod::fast);
    tr.adjoint(r.data(), offset, f_direct.data(), TransformMethod::direct);
    double eu = 0.0, ef = 0.0;
    for (int i = 0; i < n; ++i) eu = std::max(eu, std::abs(u_fast[i] - u_direct[i]));
    for (int k = 0; k < m; ++k) ef = std::max(ef, std::abs(f_fast[k] - f_direct[k]));
    // Both are sums of ~max(N, M) terms of O(1): rounding ~1e-16·√terms·|max|; 1e-12 relative
    // to the largest output is the tolerance.
    EXPECT_LT(eu / max_abs(u_direct), 1e-12) << "synthesis, offset " << offset;
    EXPECT_LT(ef / max_abs(f_direct), 1e-12) << "adjoint, offset " << offset;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, TransformAgreement,
                         ::testing::Values(Case{700, 250}, Case{700, 500}, Case{700, 1000},
                                           Case{700, 2000}, Case{250, 250}, Case{250, 2000},
                                           Case{2000, 250}, Case{2000, 2000}, Case{1000, 1000},
                                           Case{167, 1000}));

TEST(ShiftedSineTransform, AdjointIsTheTransposeOfSynthesis) {
  // <S c, r> = <c, Sᵀ r> to rounding: the pad reactions are the transposed map of the deflections.
  const int n = 100, m = 333;
  ShiftedSineTransform tr(n, m, n * 0.6);
  std::mt19937_64 g(7);
  std::vector<double> s(m), r(n), u(n), f(m);
  for (auto& x : s) x = uniform_pm1(g);
  for (auto& x : r) x = uniform_pm1(g);
  tr.synthesize(s.data(), nullptr, 0.37, u.data());
  tr.adjoint(r.data(), 0.37, f.data());
  double a = 0.0, b = 0.0;
  for (int i = 0; i < n; ++i) a += u[i] * r[i];
  for (int k = 0; k < m; ++k) b += s[k] * f[k];
  EXPECT_NEAR(a, b, 1e-11 * std::abs(a));
}

TEST(ShiftedSineTransform, SingleModeIsTheSineAtTheSleepers) {
  const int n = 50, m = 120;
  const double L = n * 0.6, eps = 0.21;
  ShiftedSineTransform tr(n, m, L);
  std::vector<double> s(m, 0.0), u(n);
  s[106] = 1.0;  // k = 107 > N: aliased on the grid, still exact
  tr.synthesize(s.data(), nullptr, eps, u.data());
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(u[i], std::sin(107 * M_PI * (eps + i * 0.6) / L), 1e-13);
}

}  // namespace

namespace {

TEST(ShiftedSineTransform, PairedTransformsEqualTwoSingleOnes) {
  // Two real transforms share one complex FFT (Hermitian packing); they must reproduce the
  // direct sums to the same 1e-12 as the single transforms.
  for (auto [n, m] : {std::pair{700, 1000}, std::pair{250, 2000}, std::pair{2000, 250}}) {
    ShiftedSineTransform tr(n, m, n * 0.6);
    std::mt19937_64 g(99u + n + m);
    std::vector<double> s1(m), c1(m), s2(m), c2(m), r1(n), r2(n);
    for (auto* v : {&s1, &c1, &s2, &c2}) for (auto& x : *v) x = uniform_pm1(g);
    for (auto* v : {&r1, &r2}) for (auto& x : *v) x = uniform_pm1(g);
    const double eps = 0.6 * 0.5 * (1.0 + uniform_pm1(g));
    std::vector<double> u1(n), u2(n), d1(n), d2(n), f1(m), f2(m), e1(m), e2(m);
    tr.synthesize_pair(s1.data(), c1.data(), s2.data(), nullptr, eps, u1.data(), u2.data());
    tr.synthesize(s1.data(), c1.data(), eps, d1.data(), TransformMethod::direct);
    tr.synthesize(s2.data(), nullptr, eps, d2.data(), TransformMethod::direct);
    tr.adjoint_pair(r1.data(), r2.data(), eps, f1.data(), f2.data());
    tr.adjoint(r1.data(), eps, e1.data(), TransformMethod::direct);
    tr.adjoint(r2.data(), eps, e2.data(), TransformMethod::direct);
    double a = 0, b = 0, c = 0, d = 0;
    for (int i = 0; i < n; ++i) a = std::max(a, std::abs(u1[i] - d1[i])), b = std::max(b, std::abs(u2[i] - d2[i]));
    for (int k = 0; k < m; ++k) c = std::max(c, std::abs(f1[k] - e1[k])), d = std::max(d, std::abs(f2[k] - e2[k]));
    EXPECT_LT(a / max_abs(d1), 1e-12);
    EXPECT_LT(b / max_abs(d2), 1e-12);
    EXPECT_LT(c / max_abs(e1), 1e-12);
    EXPECT_LT(d / max_abs(e2), 1e-12);
  }
}

}  // namespace
