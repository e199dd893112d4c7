#include "model/contact/kalker.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ttdyn::contact {
namespace {

// docs/model.md §7.2, transcribed row by row (19 nodes each).
using Row = std::array<double, 19>;
constexpr Row c11_025{3.31, 3.37, 3.44, 3.53, 3.62, 3.72, 3.81, 3.91, 4.01, 4.12,
                      4.22, 4.36, 4.54, 4.78, 5.10, 5.57, 6.34, 7.78, 11.7};
constexpr Row c11_050{4.85, 4.81, 4.80, 4.82, 4.83, 4.91, 4.97, 5.05, 5.12, 5.20,
                      5.30, 5.42, 5.58, 5.80, 6.11, 6.57, 7.34, 8.82, 12.9};
constexpr Row c22_025{2.52, 2.63, 2.75, 2.88, 3.01, 3.14, 3.28, 3.41, 3.54, 3.67,
                      3.81, 3.99, 4.21, 4.50, 4.90, 5.48, 6.40, 8.14, 12.8};
constexpr Row c22_050{2.53, 2.66, 2.81, 2.98, 3.14, 3.31, 3.48, 3.65, 3.82, 3.98,
                      4.16, 4.39, 4.67, 5.04, 5.56, 6.31, 7.51, 9.79, 16.0};
constexpr Row c23_025{0.473, 0.603, 0.715, 0.823, 0.929, 1.03, 1.14, 1.25, 1.36, 1.47,
                      1.59,  1.75,  1.95,  2.23,  2.62,  3.24, 4.32, 6.63, 14.6};
constexpr Row c23_050{0.731, 0.809, 0.889, 0.977, 1.07, 1.18, 1.29, 1.40, 1.51, 1.63,
                      1.77,  1.94,  2.18,  2.50,  2.96, 3.70, 5.01, 7.89, 18.0};
constexpr Row c33_025{8.28, 4.27, 2.96, 2.32,  1.93,  1.68,  1.50,  1.37,  1.27, 1.19,
                      1.11, 1.04, 0.965, 0.892, 0.819, 0.747, 0.674, 0.601, 0.526};
constexpr Row c33_050{11.7, 5.66,  3.72,  2.77,  2.22,  1.86,  1.60,  1.42,  1.27, 1.16,
                      1.06, 0.954, 0.852, 0.751, 0.650, 0.549, 0.446, 0.341, 0.228};

}  // namespace

KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio) {
  if (!(a_over_b > 0.0) || !std::isfinite(a_over_b))
    throw std::invalid_argument("kalker: a/b must be positive");
  if (!(poisson_ratio >= 0.25 && poisson_ratio <= 0.5))
    throw std::invalid_argument("kalker: nu must be within the table's [0.25, 0.5]");
  // Table coordinate t ∈ [0, 18]: node i is a/b = 0.1(i + 1) for i ≤ 9 and b/a = 1 − 0.1(i − 9) for
  // i ≥ 9.
  double t;
  if (a_over_b <= 1.0) t = std::clamp(a_over_b, 0.1, 1.0) * 10.0 - 1.0;
  else t = 9.0 + (1.0 - std::clamp(1.0 / a_over_b, 0.1, 1.0)) * 10.0;
  const auto i = std::min(static_cast<std::size_t>(t), std::size_t{17});
  const double f = t - static_cast<double>(i);
  const double w = (poisson_ratio - 0.25) / 0.25;  // 0 at ν = 0.25, 1 at ν = 0.5
  auto at = [&](const Row& lo, const Row& hi) {
    const double v025 = lo[i] + f * (lo[i + 1] - lo[i]);
    const double v050 = hi[i] + f * (hi[i + 1] - hi[i]);
    return v025 + w * (v050 - v025);
  };
  return {at(c11_025, c11_050), at(c22_025, c22_050), at(c23_025, c23_050), at(c33_025, c33_050)};
}

}  // namespace ttdyn::contact
