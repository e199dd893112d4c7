#include "model/system/train_modes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <complex>

#include "model/system/dof_names.hpp"
#include "model/vehicle/linearization.hpp"

namespace ttdyn::system {

namespace {

// Kinetic-energy weights of the shape's entries (inertia·|λ·ψ|², |λ| common so left out); zero
// for the Maxwell states (their "inertia" is c1/K_s, not a mass).
Eigen::VectorXd energy_weights(const Train& train, const Eigen::VectorXcd& psi) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(psi.size());
  for (int c = 0; c < train.cars(); ++c)
    for (Eigen::Index i = 0; i < vehicle::Car::kBodyDofs; ++i) {
      const Eigen::Index k = train.offset(c) + i;
      w[k] = train.inertia()[k] * std::norm(psi[k]);
    }
  return w;
}

TrainMode summarise(const Train& train, std::complex<double> lambda, Eigen::VectorXcd psi) {
  TrainMode m;
  m.eigenvalue = lambda;
  const double omega = std::abs(lambda);
  m.frequency_hz = omega / (2.0 * M_PI);
  m.damped_frequency_hz = lambda.imag() / (2.0 * M_PI);
  m.damping_ratio = -lambda.real() / omega;
  Eigen::Index big = 0;
  psi.cwiseAbs().maxCoeff(&big);
  psi /= psi[big];
  const Eigen::VectorXd w = energy_weights(train, psi);
  const double total = w.sum();
  m.car_share.assign(static_cast<std::size_t>(train.cars()), 0.0);
  Eigen::Index top = 0;
  w.maxCoeff(&top);
  for (int c = 0; c < train.cars(); ++c) {
    const auto& car = train.car(c);
    m.car_share[c] = w.segment(train.offset(c), car.size()).sum() / total;
    if (top >= train.offset(c) && top < train.offset(c) + car.size())
      m.dominant = "car" + std::to_string(c + 1) + " " + car_dof_name(car, top - train.offset(c));
  }
  m.dominant_share = w[top] / total;
  m.shape = std::move(psi);
  return m;
}

}  // namespace

std::vector<TrainMode> train_modes(CoupledTrainTrack& sys, const Eigen::VectorXd& x_static,
                                   double min_hz, double max_hz) {
  if (sys.track_size() != 0)
    throw std::invalid_argument("train modes: the linearisation needs the rigid track (track.model = rigid)");
  const Eigen::Index n = sys.size();
  Eigen::MatrixXd Jx, Jv;
  vehicle::linearize(sys, 0.0, x_static, Eigen::VectorXd::Zero(n), Jx, Jv);
  const vehicle::FirstOrderPoles first_order = vehicle::first_order_poles(Jx, Jv, true);
  std::vector<TrainMode> modes;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const std::complex<double> l = first_order.poles[k];
    const double f = std::abs(l) / (2.0 * M_PI);
    // One of each conjugate pair; real (overdamped) poles have no frequency to report.
    if (!(l.imag() > 1e-9 * std::abs(l)) || f < min_hz || f > max_hz) continue;
    modes.push_back(summarise(sys.train(), l, first_order.shapes.col(k).head(n)));
  }
  std::sort(modes.begin(), modes.end(),
            [](const TrainMode& a, const TrainMode& b) { return a.frequency_hz < b.frequency_hz; });
  return modes;
}

}  // namespace ttdyn::system
