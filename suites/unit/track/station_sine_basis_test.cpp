// The wheel points' batched kernels (model/track/station_sine_basis.hpp, docs/model.md §13): the
// reads and the load scatter against the direct formula Σ sin(kπξ/l_r)·(…) summed independently
// in long double; their fixed summation order (the plain ascending loop, bit for bit, for any
// thread count); and the flexible track's batched rail reads and point loads against the per-point
// direct formula with std::sin.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "model/parallel/thread_count.hpp"
#include "model/track/flexible_track.hpp"
#include "model/track/station_sine_basis.hpp"
#include "suites/support/rel_near.hpp"

namespace station_sine_basis_test {

using ttdyn::track::StationSineBasis;
constexpr int kR = StationSineBasis::kReadColumns;
constexpr int kL = StationSineBasis::kLoadColumns;

// Uniform [−1, 1) from the top 53 bits of mt19937_64: the same numbers on every platform.
double uniform_pm1(std::mt19937_64& g) { return (double(g() >> 11) * 0x1.0p-53) * 2.0 - 1.0; }

// A recursive sum of n products in double is within γ_n·Σ|terms| of the exact sum, γ_n ≈ n·u
// (u = DBL_EPSILON/2, Higham, Accuracy and Stability, §4.2); the products add one u each. The long
// double reference is exact to far below that.
double summation_bound(int n, double abs_sum) { return (n + 1) * 0.5 * DBL_EPSILON * abs_sum; }

struct Sizes {
  int modes, stations;
};

class Kernels : public ::testing::TestWithParam<Sizes> {};

TEST_P(Kernels, ReadAndScatterMatchTheDirectFormulaAndTheirAscendingSums) {
  const auto [m, n] = GetParam();
  const double L = 420.0;
  std::mt19937_64 g(777u + 31u * m + n);
  StationSineBasis basis;
  basis.reset(m, n);
  std::vector<double> xi(n), panel(std::size_t(m) * kR), loads(std::size_t(n) * kL);
  for (int s = 0; s < n; ++s) {
    xi[s] = L * 0.5 * (1.0 + uniform_pm1(g));
    basis.set_station(s, xi[s], L);
  }
  for (double& p : panel) p = uniform_pm1(g);
  for (double& p : loads) p = uniform_pm1(g);
  std::vector<double> read(std::size_t(n) * kR), scattered(std::size_t(m) * kL);
  basis.read(panel.data(), read.data());
  basis.scatter(loads.data(), scattered.data());
  for (int s = 0; s < n; ++s)
    for (int c = 0; c < kR; ++c) {
      long double exact = 0.0L, abs_sum = 0.0L;
      double ascending = 0.0;
      for (int k = 0; k < m; ++k) {
        const long double t = std::sin((k + 1) * M_PI * xi[s] / L) * (long double)panel[k * kR + c];
        exact += t;
        abs_sum += std::abs(t);
        ascending += basis.station(s)[k] * panel[k * kR + c];
      }
      EXPECT_NEAR(read[s * kR + c], double(exact), summation_bound(m, double(abs_sum)));
      EXPECT_EQ(read[s * kR + c], ascending) << "station " << s << " column " << c;
    }
  for (int k = 0; k < m; ++k)
    for (int c = 0; c < kL; ++c) {
      long double exact = 0.0L, abs_sum = 0.0L;
      double ascending = 0.0;
      for (int s = 0; s < n; ++s) {
        const long double t = std::sin((k + 1) * M_PI * xi[s] / L) * (long double)loads[s * kL + c];
        exact += t;
        abs_sum += std::abs(t);
        ascending += basis.station(s)[k] * loads[s * kL + c];
      }
      EXPECT_NEAR(scattered[k * kL + c], double(exact), summation_bound(n, double(abs_sum)));
      EXPECT_EQ(scattered[k * kL + c], ascending) << "mode " << k + 1 << " column " << c;
    }
}

// Odd and even counts (the kernels' station pairs and blocks of four modes, and their tails),
// one car (4 stations), eight cars (32), and mode counts up to 2000.
INSTANTIATE_TEST_SUITE_P(Sizes, Kernels,
                         ::testing::Values(Sizes{1, 1}, Sizes{7, 3}, Sizes{250, 4}, Sizes{1001, 9},
                                           Sizes{1000, 32}, Sizes{2000, 33}),
                         [](const ::testing::TestParamInfo<Sizes>& i) {
                           return "modes" + std::to_string(i.param.modes) + "_stations" +
                                  std::to_string(i.param.stations);
                         });

TEST(StationSineBasis, OneAndTwoThreadsGiveTheSameBits) {
  const int m = 1000, n = 32;
  std::mt19937_64 g(4242u);
  StationSineBasis basis;
  basis.reset(m, n);
  for (int s = 0; s < n; ++s) basis.set_station(s, 200.0 * (1.0 + uniform_pm1(g)), 420.0);
  std::vector<double> panel(std::size_t(m) * kR), loads(std::size_t(n) * kL);
  for (double& p : panel) p = uniform_pm1(g);
  for (double& p : loads) p = uniform_pm1(g);
  std::vector<double> r1(n * kR), r2(n * kR), s1(m * kL), s2(m * kL);
  ttdyn::parallel::set_thread_count(1);
  basis.read(panel.data(), r1.data());
  basis.scatter(loads.data(), s1.data());
  ttdyn::parallel::set_thread_count(2);
  basis.read(panel.data(), r2.data());
  basis.scatter(loads.data(), s2.data());
  ttdyn::parallel::set_thread_count(1);
  EXPECT_EQ(r1, r2);
  EXPECT_EQ(s1, s2);
}

using namespace ttdyn::track;

// A flexible track of unequal mode counts with wheelsets (two points, one station) and a lone point.
struct LoadedTrack {
  FlexibleTrack t;
  Vec x, v;
  LoadedTrack() : t(TrackParameters{}, discretization()) {
    t.set_load_points({{Rail::left, 30.1}, {Rail::right, 30.1}, {Rail::left, 32.6},
                       {Rail::right, 32.6}, {Rail::right, 41.3}});
    std::mt19937_64 g(99u);
    x.resize(t.dofs());
    v.resize(t.dofs());
    for (Eigen::Index i = 0; i < t.dofs(); ++i) {
      x[i] = 1e-4 * uniform_pm1(g);
      v[i] = 1e-2 * uniform_pm1(g);
    }
  }
  static TrackDiscretization discretization() {
    TrackDiscretization d;
    d.window_length = 60.0;
    d.modes_lateral = 143;
    d.modes_vertical = 160;
    d.modes_torsion = 101;
    return d;
  }
};

// Family f's data at a point: where its coordinates start, its mode count and amplitude, the
// PointLoad's component it takes.
struct Family {
  Eigen::Index base;
  int modes;
  double amp;
  double PointLoad::*load;
};
std::vector<Family> families(const FlexibleTrack& t, Rail r) {
  return {{t.lateral_q(r), t.lateral_bending().modes(), t.lateral_bending().shape_amplitude(), &PointLoad::Fy},
          {t.vertical_q(r), t.vertical_bending().modes(), t.vertical_bending().shape_amplitude(), &PointLoad::Fz},
          {t.torsion_q(r), t.torsion().modes(), t.torsion().shape_amplitude(), &PointLoad::Mx}};
}

// Σ_k |amp·sin(kπξ/l_r)·q_k|: the scale of one read's round-off.
double abs_terms(const Family& f, double xi, double L, const Vec& q) {
  double s = 0.0;
  for (int k = 1; k <= f.modes; ++k) s += std::abs(f.amp * std::sin(k * M_PI * xi / L) * q[f.base + k - 1]);
  return s;
}

TEST(FlexibleTrackWheelPoints, BatchedReadsAreThePerPointReadsAndTheDirectFormula) {
  LoadedTrack lt;
  std::vector<ttdyn::kinematics::Motion> all(lt.t.load_point_count());
  lt.t.rail_motions(lt.x, lt.v, all.data());
  for (int j = 0; j < lt.t.load_point_count(); ++j) {
    const auto one = lt.t.rail_motion(j, lt.x, lt.v);
    EXPECT_EQ(all[j].pose.y, one.pose.y);
    EXPECT_EQ(all[j].pose.z, one.pose.z);
    EXPECT_EQ(all[j].pose.roll, one.pose.roll);
    EXPECT_EQ(all[j].rate.y, one.rate.y);
    EXPECT_EQ(all[j].rate.z, one.rate.z);
    EXPECT_EQ(all[j].rate.roll, one.rate.roll);
  }
  // Point 4 (right rail, 41.3 m, a station of its own) against the direct synthesis with std::sin
  // (rail_motion_at): both are recursive sums of the same terms, the amplitude applied once or
  // per term, so each is within summation_bound of the exact value.
  const double L = lt.t.window().length(), xi = 41.3;
  const auto direct = lt.t.rail_motion_at(Rail::right, xi, lt.x, lt.v);
  const auto f = families(lt.t, Rail::right);
  auto tol = [&](int fam, const Vec& q) {
    return 2.0 * summation_bound(f[fam].modes + 1, abs_terms(f[fam], xi, L, q));
  };
  EXPECT_NEAR(all[4].pose.y, direct.pose.y, tol(0, lt.x));
  EXPECT_NEAR(all[4].rate.y, direct.rate.y, tol(0, lt.v));
  EXPECT_NEAR(all[4].pose.z, direct.pose.z, tol(1, lt.x));
  EXPECT_NEAR(all[4].rate.z, direct.rate.z, tol(1, lt.v));
  EXPECT_NEAR(all[4].pose.roll, direct.pose.roll, tol(2, lt.x));
  EXPECT_NEAR(all[4].rate.roll, direct.rate.roll, tol(2, lt.v));
}

TEST(FlexibleTrackWheelPoints, PointLoadsGiveTheDirectModalForces) {
  LoadedTrack lt;
  FlexibleTrack& t = lt.t;
  const PointLoad loads[5] = {{64.7e3, 8e3, 200.0}, {64.7e3, -5e3, -100.0}, {50e3, 1e3, 0.0},
                              {52e3, -2e3, 40.0}, {30e3, 0.0, -70.0}};
  const Rail rails[5] = {Rail::left, Rail::right, Rail::left, Rail::right, Rail::right};
  const double xi[5] = {30.1, 30.1, 32.6, 32.6, 41.3};
  for (int j = 0; j < 5; ++j) t.set_load(j, loads[j]);
  Vec with(t.dofs()), without(t.dofs());
  t.generalized_forces(0.0, lt.x, lt.v, 0.0, true, with);
  t.generalized_forces(0.0, lt.x, lt.v, 0.0, false, without);
  const double L = t.window().length();
  for (Rail r : {Rail::left, Rail::right})
    for (const Family& f : families(t, r))
      for (int k = 1; k <= f.modes; ++k) {
        double direct = 0.0, scale = 0.0;
        for (int j = 0; j < 5; ++j) {
          if (rails[j] != r) continue;
          const double term = loads[j].*f.load * f.amp * std::sin(k * M_PI * xi[j] / L);
          direct += term;
          scale += std::abs(term);
        }
        // The loads' part is read back as a difference next to the track's own forces on the
        // mode: their round-off (one u each) enters, besides the loads' sums over ≤ 3 points.
        const Eigen::Index i = f.base + k - 1;
        const double tol = 2.0 * summation_bound(3, scale) +
                           2.0 * DBL_EPSILON * (std::abs(with[i]) + std::abs(without[i]));
        EXPECT_NEAR(with[i] - without[i], direct, tol) << "mode " << k;
      }
}

}  // namespace station_sine_basis_test
