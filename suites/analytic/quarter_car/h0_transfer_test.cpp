// H0: the quarter-vehicle case's steady-state amplitudes vs the closed-form transfer function
// (reference/analytic/quarter_car_transfer.hpp). Exercises the whole harness path: case file,
// parameter set, runner, integrator, post-processing.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/analytic/quarter_car_transfer.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_case.hpp"
#include "suites/support/read_back.hpp"
#include "suites/support/rel_near.hpp"

namespace h0_transfer_test {

using namespace ttdyn::harness;

// Integrator phase error ~1e-6 at ω·dt = 2.6e-3, transient decayed to ≈ 1e-4, amplitude fit < 1e-4.
constexpr double kSteadyStateAmplitude = 2e-3;
// The contact force amplitude is a small difference (the wheel follows the rail).
constexpr double kContactForceAmplitude = 1e-2;
// The mean of the contact load over 11.67 periods of its sine (not whole periods) is the weight.
constexpr double kMeanContactLoad = 1e-3;

struct H0Expected {
  double sprung, unsprung, force;
};

double value(const LoadedCase& c, const char* key) {
  return c.tree.number(key, ttdyn::test::kReadBack);
}

H0Expected closed_form(const LoadedCase& c) {
  const double v = value(c, "run.speed_kmh") / 3.6;
  const double omega = 2.0 * M_PI * v / value(c, "irregularity.wavelength");
  const double A = std::abs(value(c, "irregularity.amplitude"));
  const auto r = ttdyn::reference::quarter_car_transfer(
      value(c, "quarter_car.sprung_mass"), value(c, "quarter_car.unsprung_mass"),
      value(c, "quarter_car.suspension_stiffness"), value(c, "quarter_car.suspension_damping"),
      value(c, "quarter_car.contact_stiffness"), value(c, "quarter_car.contact_damping"), omega);
  return {A * std::abs(r.sprung), A * std::abs(r.unsprung), A * std::abs(r.contact_force)};
}

double metric(const RunOutput& run, const std::string& name) {
  return run.metrics[name].values.at(0);
}

TEST(H0QuarterCar, SteadyStateAmplitudesMatchTheTransferFunction) {
  const auto c = load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/H0-quarter-car.toml");
  const auto run = run_case(c);
  const auto e = closed_form(c);
  // Tolerance 0.2 %: the integrator's phase error at omega*dt = 2.6e-3 is ~1e-6, the sprung
  // transient has decayed to e^-9 ≈ 1e-4 of its start by steady_state_from; the fit over whole
  // and partial periods contributes < 1e-4.
  EXPECT_REL_NEAR(metric(run, "body.z.amplitude"), e.sprung, kSteadyStateAmplitude);
  EXPECT_REL_NEAR(metric(run, "wheel.z.amplitude"), e.unsprung, kSteadyStateAmplitude);
  // The contact force amplitude is a small difference (wheel follows the rail): 1 %.
  EXPECT_REL_NEAR(metric(run, "contact.P.amplitude"), e.force, kContactForceAmplitude);
}

TEST(H0QuarterCar, StaticContactLoadIsTheWeight) {
  const auto c = load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/H0-quarter-car.toml");
  const auto run = run_case(c);
  const double w = (value(c, "quarter_car.sprung_mass") + value(c, "quarter_car.unsprung_mass")) *
                   value(c, "quarter_car.gravity");
  EXPECT_DOUBLE_EQ(metric(run, "contact.P.static"), w);
  // The mean contact load over the steady state equals the weight (a sine has zero mean): 0.1 %.
  const auto& t = run.series["t"].values;
  const auto& P = run.series["contact.P"].values;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 5.0 && t[i] < 7.8) {  // 2.8 s = 11.67 periods at 4.17 Hz; use whole periods below
      sum += P[i];
      ++n;
    }
  EXPECT_REL_NEAR(sum / static_cast<double>(n), w, kMeanContactLoad);
}


TEST(H0QuarterCar, SperlingOfTheSteadyStateIsThatOfItsSinusoid) {
  // The sprung mass's steady-state acceleration is a sinusoid of amplitude ω²·|Z_s|; a 2 s window
  // at 4.1667 Hz holds 8.33 periods, so the spectral form reads lower by its leakage (docs/model.md §9;
  // model/metrics/sperling.hpp: at worst 0.941 of the closed form half-way between lines). The
  // closed form (GB 5599, vertical, 0.5–5.9 Hz branch): W = 3.57·(a³·0.325·f²/f)^{0.1}.
  const auto c = load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/H0-quarter-car.toml");
  const auto run = run_case(c);
  const double f = metric(run, "excitation.frequency");
  const double a = std::pow(2.0 * M_PI * f, 2) * metric(run, "body.z.amplitude");
  const double W_closed = 3.57 * std::pow(a * a * a * 0.325 * f, 0.1);
  const double W = metric(run, "body.az.sperling_vertical");
  EXPECT_LT(W, W_closed * 1.001);
  EXPECT_GT(W, W_closed * 0.94);
}

}  // namespace h0_transfer_test
