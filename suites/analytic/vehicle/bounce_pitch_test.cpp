// Car-body bounce and pitch natural frequencies from free-decay runs of the full 42-DOF car vs the
// two-DOF estimate from the series primary–secondary stiffness (issue 4: within 5 %). The lateral
// and roll modes of the linearised car are reported (printed), not asserted.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/car.hpp"
#include "model/vehicle/linearization.hpp"
#include "reference/analytic/car_body_bounce_pitch.hpp"
#include "suites/unit/vehicle/vehicle_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::vehicle;

// Natural frequency of a decaying oscillation sampled at dt: the damped period from the spacing of
// zero crossings and the decay rate σ from successive extremes, ω_n = sqrt(ω_d² + σ²) (exact for
// one damped mode). The first half cycle is skipped, where the faster bogie modes still ring.
double natural_frequency_hz(const std::vector<double>& y, double dt) {
  std::vector<double> zc, ext_t, ext_v;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if ((y[i - 1] < 0) != (y[i] < 0))
      zc.push_back(dt * (i - 1 + y[i - 1] / (y[i - 1] - y[i])));
    if (i + 1 < y.size() && std::abs(y[i]) >= std::abs(y[i - 1]) &&
        std::abs(y[i]) > std::abs(y[i + 1])) {
      ext_t.push_back(dt * i);
      ext_v.push_back(std::abs(y[i]));
    }
  }
  if (zc.size() < 4 || ext_v.size() < 4) return NAN;
  const double Td = (zc[3] - zc[1]);  // one damped period (crossings 2..4)
  // Extremes between crossings 1..3: ratio over half a period.
  std::size_t k = 0;
  while (k < ext_t.size() && ext_t[k] < zc[0]) ++k;
  const double sigma = std::log(ext_v[k] / ext_v[k + 1]) / (ext_t[k + 1] - ext_t[k]);
  const double wd = 2.0 * M_PI / Td;
  return std::sqrt(wd * wd + sigma * sigma) / (2.0 * M_PI);
}

std::vector<double> free_decay(Car& car, int dof, double offset, double T, double dt,
                               int dof2 = -1, double offset2 = 0.0) {
  integrator::ZhaiExplicit z(car.size(), dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(car.size()), v = x;
  x[dof] = offset;
  if (dof2 >= 0) x[dof2] = offset2;
  z.initialize(car, 0.0, x, v);
  std::vector<double> out;
  const long n = std::lround(T / dt);
  out.reserve(n + 1);
  out.push_back(x[dof]);
  for (long i = 0; i < n; ++i) {
    z.step(car);
    out.push_back(z.x()[dof]);
  }
  return out;
}

TEST(CarBodyModes, BounceAndPitchFromFreeDecayMatchTheTwoDofEstimate) {
  const auto p = vtest::crh380a();
  LinearConicalContact contact(vtest::conical_contact(p));
  line::Alignment line;
  Car car(p, line, contact, {300.0 / 3.6, 0.0, 0});
  const auto est = reference::car_body_bounce_pitch(p.carbody.mass, p.carbody.Iy,
                                                    p.half_bogie_distance, p.air_spring_kz,
                                                    p.primary_kz);
  const double dt = 2e-4;  // well inside the car's limit (≈ 6.8e-4 s); 0.8 Hz is resolved finely
  const auto zb = free_decay(car, Car::dof(Car::kCarBody, kZ), 0.01, 8.0, dt);
  // Pitch about the car-body CG stretches the stiff traction rods (1.12 m below the CG) and rings
  // the car body's longitudinal mode (≈ 2.9 Hz, barely damped); start with the car body shifted
  // by −h_rod·β so the rods are unstretched and the decay is the pitch mode's.
  const double h_rod = p.carbody_cg_height - p.traction_rod_body_height;
  const auto zp = free_decay(car, Car::dof(Car::kCarBody, kPitch), 0.002, 8.0, dt,
                             Car::dof(Car::kCarBody, kX), -h_rod * 0.002);
  const double fb = natural_frequency_hz(zb, dt), fp = natural_frequency_hz(zp, dt);
  std::printf("bounce: free decay %.4f Hz, 2-DOF estimate %.4f Hz\n", fb, est.bounce_hz);
  std::printf("pitch:  free decay %.4f Hz, 2-DOF estimate %.4f Hz\n", fp, est.pitch_hz);
  // 5 %: the estimate neglects the bogie masses (modes near 7 Hz), the series effect of the air
  // spring damping and the geometric/longitudinal stiffness terms, each ≲ 1–2 %.
  EXPECT_NEAR(fb, est.bounce_hz, 0.05 * est.bounce_hz);
  EXPECT_NEAR(fp, est.pitch_hz, 0.05 * est.pitch_hz);
  // The difference is mostly the heavy air-spring damping in series with the primary: with it
  // in the two-support model the free decay agrees within 2 % (what is left: bogie masses,
  // primary dampers, geometric and longitudinal terms).
  const double ks = 2.0 * p.air_spring_kz, kp = 4.0 * p.primary_kz, c = 2.0 * p.air_spring_cz;
  const double l2 = p.half_bogie_distance * p.half_bogie_distance;
  const double fbd = reference::damped_series_mode_hz(p.carbody.mass, ks, c, kp);
  const double fpd = reference::damped_series_mode_hz(p.carbody.Iy, ks * l2, c * l2, kp * l2);
  std::printf("with secondary damping: bounce %.4f Hz, pitch %.4f Hz\n", fbd, fpd);
  EXPECT_NEAR(fb, fbd, 0.02 * fbd);
  EXPECT_NEAR(fp, fpd, 0.02 * fpd);

  // Report the low-frequency modes of the linearised car (lateral, roll, yaw, bounce, pitch).
  Eigen::MatrixXd Jx, Jv;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(car.size());
  linearize(car, 0.0, x0, x0, Jx, Jv);
  const Eigen::Index n = Jx.rows();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  S.block(0, n, n, n).setIdentity();
  S.block(n, 0, n, n) = Jx;
  S.block(n, n, n, n) = Jv;
  Eigen::EigenSolver<Eigen::MatrixXd> es(S, false);
  std::printf("oscillatory modes of the linearised car at 300 km/h below 3 Hz (car-body lateral,\n"
              "lower/upper sway (roll), yaw, bounce, pitch):\n");
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    const auto l = es.eigenvalues()[i];
    if (l.imag() <= 0.0 || std::abs(l) / (2 * M_PI) > 3.0) continue;
    std::printf("  f_n = %.3f Hz, zeta = %.3f\n", std::abs(l) / (2 * M_PI), -l.real() / std::abs(l));
  }
}

}  // namespace
