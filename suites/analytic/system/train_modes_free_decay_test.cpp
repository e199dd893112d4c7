// The train's modes (model/system/train_modes.hpp, `ttdyn modes CASE --vehicle`) against the time
// domain (issue 16): the train is started in the shape of one mode — x = x_s + ε·Re ψ,
// v = ε·Re(λψ), the state of the mode's solution Re(ε·ψ·e^{λt}) at t = 0 — and integrated by the
// same Zhai scheme as every run, with the full nonlinear equations; the frequency and damping of
// the free decay are read off the mode's dominant coordinate by a two-pole Prony fit (the least-
// squares recurrence y_{n+1} = a1·y_n + a2·y_{n−1}, exact for one damped sinusoid), which shares
// nothing with the eigen-solver. They agree within the 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train_modes.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"

namespace {

using namespace ttdyn;

constexpr double kTolerance = 0.02;  // the bound on frequency and damping ratio
// Amplitude of the dominant coordinate: 0.1 mm (or mrad) keeps every damper far below its knee
// (the yaw damper's is 4 mm/s) and the creep in its linear range, so the decay is the linear one.
constexpr double kAmplitude = 1e-4;
constexpr double kSampleSpacing = 0.01;  // s, ≥ 30 samples per period below 3 Hz

struct Decay {
  double frequency_hz = 0.0, damping_ratio = 0.0;
};

// Two-pole Prony fit of samples y at spacing h: z = roots of z² − a1·z − a2, λ = ln z / h.
Decay prony(const std::vector<double>& y, double h) {
  const Eigen::Index n = static_cast<Eigen::Index>(y.size()) - 2;
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    A(k, 0) = y[k + 1];
    A(k, 1) = y[k];
    b[k] = y[k + 2];
  }
  const Eigen::Vector2d a = A.colPivHouseholderQr().solve(b);
  const std::complex<double> disc = std::sqrt(std::complex<double>(a[0] * a[0] + 4.0 * a[1]));
  const std::complex<double> z = 0.5 * (a[0] + disc);
  const std::complex<double> lambda = std::log(z) / h;
  Decay d;
  d.frequency_hz = std::abs(lambda) / (2.0 * M_PI);
  d.damping_ratio = -lambda.real() / std::abs(lambda);
  return d;
}

struct Model {
  std::unique_ptr<harness::VehicleSetup> s;
  Eigen::VectorXd xs;
};

Model build(const std::string& case_file, int cars) {
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/" + case_file);
  c.tree.set("track.model", "rigid");
  c.tree.set("irregularity.kind", "none");
  c.tree.set("run.dt", "1e-4");  // rigid track: the cars alone bound Δt (6.8e-4 s at 300 km/h)
  if (cars > 1) c.tree.set("formation.cars", std::to_string(cars));
  Model m;
  m.s = harness::build_vehicle_model(c);
  m.xs = m.s->system->static_equilibrium(harness::static_options(*m.s)).x;
  return m;
}

// Starts the train in mode `mode`, integrates `periods` damped periods and fits the decay of
// the mode's dominant coordinate.
Decay free_decay(Model& m, const system::TrainMode& mode, double periods) {
  auto& sys = *m.s->system;
  const Eigen::Index n = sys.size();
  Eigen::Index dominant = 0;
  mode.shape.cwiseAbs().maxCoeff(&dominant);
  const double eps = kAmplitude / std::abs(mode.shape[dominant]);
  const Eigen::VectorXd x0 = m.xs + eps * mode.shape.real();
  const Eigen::VectorXd v0 = eps * (mode.eigenvalue * mode.shape).real();
  integrator::ZhaiExplicit integ(n, m.s->config.dt);
  integ.initialize(sys, 0.0, x0, v0);
  const long every = std::lround(kSampleSpacing / m.s->config.dt);
  const long steps = std::lround(periods / mode.damped_frequency_hz / m.s->config.dt);
  std::vector<double> y{x0[dominant] - m.xs[dominant]};
  for (long k = 1; k <= steps; ++k) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
    if (k % every == 0) y.push_back(integ.x()[dominant] - m.xs[dominant]);
  }
  return prony(y, every * m.s->config.dt);
}

void expect_agreement(const system::TrainMode& mode, const Decay& d) {
  std::printf("%s: modes f = %.4f Hz, zeta = %.4f; free decay f = %.4f Hz, zeta = %.4f\n",
              mode.dominant.c_str(), mode.frequency_hz, mode.damping_ratio, d.frequency_hz,
              d.damping_ratio);
  EXPECT_NEAR(d.frequency_hz, mode.frequency_hz, kTolerance * mode.frequency_hz)
      << mode.dominant << ": modes " << mode.frequency_hz << " Hz, free decay " << d.frequency_hz;
  EXPECT_NEAR(d.damping_ratio, mode.damping_ratio, kTolerance * std::abs(mode.damping_ratio))
      << mode.dominant << ": modes ζ = " << mode.damping_ratio << ", free decay " << d.damping_ratio;
}

TEST(TrainModes, LoneCarBounceDecaysAtItsEigenvalue) {
  Model m = build("VTM-rigid-tangent-quick.toml", 1);
  const auto modes = system::train_modes(*m.s->system, m.xs, 0.1, 3.0);
  const system::TrainMode* bounce = nullptr;
  for (const auto& md : modes)
    if (md.dominant == "car1 body z" && !bounce) bounce = &md;
  ASSERT_NE(bounce, nullptr) << "no car-body bounce mode below 3 Hz";
  // ζ ≈ 0.34: one damped period divides the amplitude by ~10; two periods stay above round-off.
  expect_agreement(*bounce, free_decay(m, *bounce, 2.0));
}

// The least damped lateral car-body mode of a 3-car train (the tail car's sway–roll near 0.7 Hz,
// the kind of mode issue 16 asks about).
TEST(TrainModes, ThreeCarTrainsLeastDampedLateralModeDecaysAtItsEigenvalue) {
  Model m = build("V2-quick.toml", 3);
  const auto modes = system::train_modes(*m.s->system, m.xs, 0.3, 3.0);
  const system::TrainMode* weakest = nullptr;
  for (const auto& md : modes) {
    const bool lateral = md.dominant.ends_with("body y") || md.dominant.ends_with("body roll") ||
                         md.dominant.ends_with("body yaw");
    if (lateral && (!weakest || md.damping_ratio < weakest->damping_ratio)) weakest = &md;
  }
  ASSERT_NE(weakest, nullptr) << "no lateral car-body mode in 0.3–3 Hz";
  expect_agreement(*weakest, free_decay(m, *weakest, 2.0));
}

}  // namespace
