// Derailment coefficient Q/P and wheel-load reduction ΔP/P̄ (docs/model.md §9) on synthetic force histories
// whose maxima are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "model/metrics/wheel_rail_safety.hpp"

namespace {

using namespace ttdyn::metrics;

constexpr double P0 = 70e3;  // static wheel load [N]

struct Record {
  std::vector<double> t;
  std::vector<WheelsetForceHistory> ws;
};

// n samples at dt; every wheel starts at P0 and Q = 0.
Record quiet(std::size_t wheelsets, std::size_t n, double dt) {
  Record r;
  r.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.t[i] = static_cast<double>(i) * dt;
  WheelForceHistory w{std::vector<double>(n, 0.0), std::vector<double>(n, P0)};
  r.ws.assign(wheelsets, WheelsetForceHistory{w, w});
  return r;
}

// Smooth bump of height h centred at sample c with width s samples (Gaussian).
void add_bump(std::vector<double>& v, std::size_t c, double s, double h) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double d = (static_cast<double>(i) - static_cast<double>(c)) / s;
    v[i] += h * std::exp(-0.5 * d * d);
  }
}

// Wheelset 3 right wheel flanges: Q up to 30 kN while its P rises to 90 kN → Q/P = 1/3 exactly at
// the bump centre (both Gaussian with the same centre; Q/P is maximal there because Q's relative
// rise dominates). Loads: P_R = 90 kN, P_L = 70 kN → ΔP/P̄ = 20/160 = 0.125 on that wheelset.
TEST(WheelRailSafety, KnownMaximaUnfiltered) {
  auto r = quiet(4, 2000, 1e-3);
  add_bump(r.ws[2].right.Q, 1200, 30.0, 30e3);
  add_bump(r.ws[2].right.P, 1200, 30.0, 20e3);
  const auto res = evaluate_wheel_rail_safety(r.t, r.ws, {});
  EXPECT_NEAR(res.unfiltered.q_over_p.value, 30e3 / 90e3, 1e-12);
  EXPECT_EQ(res.unfiltered.q_over_p.wheelset, 2u);
  EXPECT_EQ(res.unfiltered.q_over_p.side, Side::right);
  EXPECT_EQ(res.unfiltered.q_over_p.sample, 1200u);
  EXPECT_NEAR(res.unfiltered.dp_over_p.value, 20e3 / 160e3, 1e-12);
  EXPECT_EQ(res.unfiltered.dp_over_p.wheelset, 2u);
  EXPECT_FALSE(res.filter_applied);
  EXPECT_EQ(res.filtered.q_over_p.value, res.unfiltered.q_over_p.value);
}

// A wheel that lifts: P_L → 0 on wheelset 1 gives ΔP/P̄ = 1 exactly, and its Q/P samples are left
// out (not divided by zero); the other wheel's Q/P is still seen.
TEST(WheelRailSafety, LiftingWheelGivesUnitLoadReduction) {
  auto r = quiet(2, 1000, 1e-3);
  for (std::size_t i = 400; i < 450; ++i) {
    r.ws[0].left.P[i] = 0.0;
    r.ws[0].left.Q[i] = 0.0;
    r.ws[0].right.P[i] = 2.0 * P0;  // the load moves to the other wheel
  }
  r.ws[0].right.Q[420] = 0.5 * 2.0 * P0;  // Q/P = 0.5 on the loaded wheel
  const auto res = evaluate_wheel_rail_safety(r.t, r.ws, {});
  EXPECT_DOUBLE_EQ(res.unfiltered.dp_over_p.value, 1.0);
  EXPECT_EQ(res.unfiltered.dp_over_p.wheelset, 0u);
  EXPECT_EQ(res.unfiltered.dp_over_p.sample, 400u);
  EXPECT_NEAR(res.unfiltered.q_over_p.value, 0.5, 1e-12);
  EXPECT_EQ(res.unfiltered.q_over_p.excluded_samples, 50u);
  const auto qp = derailment_coefficient(r.ws[0].left, 1e3);
  EXPECT_TRUE(std::isnan(qp[410]));
  EXPECT_DOUBLE_EQ(wheel_load_reduction(r.ws[0])[410], 1.0);
}

// The lead-in is ignored: a large event before evaluation_start does not count, the later one does.
TEST(WheelRailSafety, LeadInIgnored) {
  auto r = quiet(1, 3000, 1e-3);
  add_bump(r.ws[0].left.Q, 300, 20.0, 60e3);   // Q/P = 0.857 at t = 0.3 s (lead-in)
  add_bump(r.ws[0].left.Q, 2000, 20.0, 21e3);  // Q/P = 0.3 at t = 2.0 s
  SafetyOptions opt;
  opt.evaluation_start = 1.0;
  const auto res = evaluate_wheel_rail_safety(r.t, r.ws, opt);
  EXPECT_NEAR(res.unfiltered.q_over_p.value, 0.3, 1e-12);
  EXPECT_EQ(res.unfiltered.q_over_p.sample, 2000u);
  EXPECT_EQ(res.section_samples, 2000u);
}

// Filtering: a 2 ms spike (far above 20 Hz) is removed almost entirely by the 20 Hz zero-phase
// filter while a 0.2 s quasi-static rise (far below) passes; the filtered maximum then reflects the
// slow event and stays at its sample. Tolerances: the slow Gaussian (σ = 0.1 s, spectrum width
// 1.6 Hz) passes |H|² ≥ 0.99999 → 0.1 %; the spike's energy above 20 Hz is removed, leaving ≈ 10 %
// of its height.
TEST(WheelRailSafety, FilteredAndUnfilteredSideBySide) {
  const double dt = 1e-4;
  auto r = quiet(1, 20000, dt);
  add_bump(r.ws[0].left.Q, 6000, 1000.0, 14e3);  // slow: Q/P = 0.2
  add_bump(r.ws[0].left.Q, 14000, 10.0, 42e3);   // spike σ = 1 ms: Q/P = 0.6 unfiltered
  SafetyOptions opt;
  opt.cutoff_hz = 20.0;
  const auto res = evaluate_wheel_rail_safety(r.t, r.ws, opt);
  EXPECT_TRUE(res.filter_applied);
  EXPECT_NEAR(res.unfiltered.q_over_p.value, 0.6, 1e-12);
  EXPECT_EQ(res.unfiltered.q_over_p.sample, 14000u);
  EXPECT_NEAR(res.filtered.q_over_p.value, 0.2, 0.2 * 1e-3);
  EXPECT_EQ(res.filtered.q_over_p.sample, 6000u);
}

TEST(WheelRailSafety, RejectsBadInput) {
  auto r = quiet(1, 100, 1e-3);
  auto bad = r;
  bad.ws[0].right.P.pop_back();
  EXPECT_THROW(evaluate_wheel_rail_safety(bad.t, bad.ws, {}), std::invalid_argument);
  SafetyOptions opt;
  opt.evaluation_start = 5.0;  // after the record
  EXPECT_THROW(evaluate_wheel_rail_safety(r.t, r.ws, opt), std::invalid_argument);
  auto uneven = r;
  uneven.t[50] += 3e-4;
  SafetyOptions f;
  f.cutoff_hz = 20.0;
  EXPECT_THROW(evaluate_wheel_rail_safety(uneven.t, uneven.ws, f), std::invalid_argument);
  EXPECT_THROW(evaluate_wheel_rail_safety(r.t, {}, {}), std::invalid_argument);
}

}  // namespace
