// Kik–Piotrowski normal contact (model/contact/kik_piotrowski.hpp) against closed forms: the strip
// influence integral against direct quadrature and its far field, the quadratic gap against the
// closed-form ellipse (reference/analytic/kik_piotrowski_ellipse.hpp) and, for the circle, against
// Hertz (reference/analytic/hertz_elliptic.hpp) times √(2ε); and continuity when two maxima swap.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/elliptic.hpp"
#include "model/contact/kik_piotrowski.hpp"
#include "reference/analytic/hertz_elliptic.hpp"
#include "reference/analytic/kik_piotrowski_ellipse.hpp"
#include "suites/support/rel_near.hpp"

namespace kik_piotrowski_test {
using namespace ttdyn::contact;

constexpr double kE = 2.1e11, kNu = 0.28, kEpsilon = 0.55;
// Strips across the rigid overlap in the tests below; the midpoint rule's error on the virtual
// ellipse's √-edges is O((h/b)^{3/2}) ≈ 1e-3 at 64 strips, the centre strip's closed form O(h/a).
constexpr std::size_t kStrips = 64;
constexpr double kQuadratureTol = 5e-3;
// b_v from the strips' second moment, a_v = area/(π·b_v): the errors of two quadratures add.
constexpr double kEquivalentAxesTol = 2 * kQuadratureTol;
// 20 000 midpoints in θ (x = a·sin θ takes out the edge singularity) against the closed form.
constexpr double kInfluenceQuadrature = 1e-6;
// The half-ellipse's area π·a²/2 seen from y = 1000·a: the next term is (a/y)²/8 ≈ 1.3e-7.
constexpr double kInfluenceFarField = 1e-6;
// AGM and Carlson's R_D are each good to ~1e-15; R_D's Taylor tail over six decades of y/a ≈ 1e-14.
constexpr double kCarlsonRd = 1e-12;

double influence_by_quadrature(double a, double y) {
  // x = a·sin θ removes the edge singularity; 20 000 midpoints.
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = -0.5 * std::numbers::pi + (i + 0.5) * std::numbers::pi / n;
    const double x = a * std::sin(th), c = a * std::cos(th);
    sum += c * c / std::sqrt(x * x + y * y);
  }
  return sum * std::numbers::pi / n;
}

TEST(KikPiotrowski, StripInfluenceMatchesQuadratureAndItsFarField) {
  for (const double y : {1e-4, 1e-3, 5e-3, 2e-2}) {
    const double a = 4e-3;
    EXPECT_REL_NEAR(kik_piotrowski_strip_influence(a, y), influence_by_quadrature(a, y),
                    kInfluenceQuadrature)
        << "y = " << y;
  }
  // |y| ≫ a: the half-ellipse's area π a²/2 seen from distance y.
  const double a = 1e-3, y = 1.0;
  EXPECT_REL_NEAR(kik_piotrowski_strip_influence(a, y), 0.5 * std::numbers::pi * a * a / y,
                  kInfluenceFarField);
}

// J is computed as 2c·(K − E) by the arithmetic–geometric mean; Carlson's duplication for R_D
// (elliptic.hpp, Carlson 1995) is an independent algorithm for the same integral, J = (2/3)·a²·c²·
// R_D(0, y², c²). Both are good to ~1e-15; 1e-12 leaves room for R_D's Taylor tail (1e-3 spread
// ⇒ ~1e-14) over six decades of y/a, down to the near-singular strip (y/a = 1e-6, k' → 0).
TEST(KikPiotrowski, StripInfluenceAgreesWithCarlsonsRD) {
  const double a = 3e-3;
  for (double ratio = 1e-6; ratio < 2e3; ratio *= 3.7) {
    const double y = ratio * a, c2 = a * a + y * y;
    const double carlson = (2.0 / 3.0) * a * a * c2 * carlson_rd(0.0, y * y, c2);
    EXPECT_REL_NEAR(kik_piotrowski_strip_influence(a, y), carlson, kCarlsonRd) << "y/a = " << ratio;
    EXPECT_EQ(kik_piotrowski_strip_influence(a, -y), kik_piotrowski_strip_influence(a, y));
  }
}

struct QuadraticGap {
  double A, B, delta0;
  std::vector<KikPiotrowskiStrip> strips;
  std::vector<double> loads;
  double h;
  QuadraticGap(double A_, double B_, double d) : A(A_), B(B_), delta0(d) {
    const double half = std::sqrt(delta0 / B);  // the rigid overlap, |s| < √(δ₀/B)
    h = 2.0 * half / kStrips;
    for (std::size_t i = 0; i < kStrips; ++i) {
      const double s = -half + (i + 0.5) * h;
      strips.push_back({s, delta0 - B * s * s, 2.0 * A});  // x_f² = 2g/κ = g/A
    }
    // The centre strip at s = 0 exactly (the compatibility point): shift by half a strip.
    for (auto& st : strips) st.s += 0.5 * h, st.penetration = delta0 - B * st.s * st.s;
    loads.assign(strips.size(), 0.0);
  }
  KikPiotrowskiResult solve() { return kik_piotrowski(strips, h, kE, kNu, kEpsilon, loads); }
};

TEST(KikPiotrowski, QuadraticGapMatchesTheClosedFormEllipse) {
  // A: wheel rolling curvature 1/(2·0.46 m); B/A from flange-like 0.1 to tread-like 10.
  const double A = 0.5 / 0.46;
  for (const double ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
    QuadraticGap q(A, ratio * A, 5e-5);
    const KikPiotrowskiResult r = q.solve();
    const auto ref = ttdyn::reference::kik_piotrowski_ellipse(A, ratio * A, 5e-5, kEpsilon, kE, kNu);
    EXPECT_REL_NEAR(r.normal_force, ref.normal_force, kQuadratureTol) << "B/A = " << ratio;
    EXPECT_REL_NEAR(r.area, ref.area, kQuadratureTol) << "B/A = " << ratio;
    // The equivalent ellipse of an elliptical region is that ellipse.
    EXPECT_REL_NEAR(r.equivalent_b, ref.b_v, kEquivalentAxesTol) << "B/A = " << ratio;
    EXPECT_REL_NEAR(r.equivalent_a, ref.a_v, kEquivalentAxesTol) << "B/A = " << ratio;
    EXPECT_NEAR(r.centroid_s, 0.0, 1e-3 * ref.b_v);
  }
}

TEST(KikPiotrowski, CircleIsHertzTimesRootTwoEpsilon) {
  // Sphere of radius R on a plane: A = B = 1/(2R); Hertz's approach at load P fixes δ₀.
  const double R = 0.46, P = 6.47e4;
  const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
  const auto hz = ttdyn::reference::hertz_sphere_on_plane(P, R, e_star);
  QuadraticGap q(0.5 / R, 0.5 / R, hz.approach);
  const KikPiotrowskiResult r = q.solve();
  EXPECT_NEAR(r.normal_force / P, std::sqrt(2.0 * kEpsilon), kQuadratureTol * std::sqrt(2.0 * kEpsilon));
}

// Two bumps of different widths whose heights cross: the paper's single compatibility point would
// jump from one to the other; the prominence-weighted one must not. Bound: the force may change by
// no more than it does for the same height change away from the crossing (×3), so no step.
TEST(KikPiotrowski, TwoMaximaSwappingOrderGiveAContinuousForce) {
  const double A = 0.5 / 0.46, w1 = 4e-3, w2 = 1.5e-3, base = 4e-5;
  auto force = [&](double second_height) {
    const std::size_t n = 256;
    const double lo = -8e-3, hi = 8e-3, h = (hi - lo) / n;
    std::vector<KikPiotrowskiStrip> strips;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = lo + (i + 0.5) * h;
      const double p1 = base * (1.0 - std::pow((s + 3e-3) / w1, 2));
      const double p2 = second_height * (1.0 - std::pow((s - 3e-3) / w2, 2));
      strips.push_back({s, std::max(p1, p2), 2.0 * A});
    }
    std::vector<double> loads(n);
    return kik_piotrowski(strips, h, kE, kNu, kEpsilon, loads).normal_force;
  };
  const double dh = 1e-9;  // 0.0025 % of the height
  const double reference_step = std::abs(force(0.8 * base + dh) - force(0.8 * base));
  double worst = 0.0;
  for (double f = 0.99; f < 1.01; f += 0.0005)
    worst = std::max(worst, std::abs(force(f * base + dh) - force(f * base)));
  EXPECT_LT(worst, 3.0 * reference_step + 1e-9 * force(base)) << "reference " << reference_step;
}

TEST(KikPiotrowski, RejectsBadInput) {
  std::vector<KikPiotrowskiStrip> strips{{0.0, 1e-5, 1.0}};
  std::vector<double> loads(1);
  EXPECT_THROW(kik_piotrowski(strips, 1e-4, kE, kNu, 0.0, loads), std::invalid_argument);
  std::vector<double> wrong(2);
  EXPECT_THROW(kik_piotrowski(strips, 1e-4, kE, kNu, kEpsilon, wrong), std::invalid_argument);
  strips[0].rolling_curvature = 0.0;
  EXPECT_THROW(kik_piotrowski(strips, 1e-4, kE, kNu, kEpsilon, loads), std::invalid_argument);
}

}  // namespace kik_piotrowski_test
