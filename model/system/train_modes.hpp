#pragma once
// The rigid-body modes of a train on rigid track (docs/model.md §5): eigen-analysis of the coupled
// system linearised about its static state (model/vehicle/linearization.hpp, central differences
// of the full equations of motion: suspension, inter-car connections, the wheel–rail contact with
// its creep at the running speed). Each underdamped pole λ = −ζω ± iω√(1−ζ²) is one mode;
// its shape is summarised by where its kinetic energy sits: the share of each car, and the
// (car, body, DOF) entry that holds the most. The Maxwell dampers' internal states carry no
// kinetic energy and are left out of the shares.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/system/coupled_train_track.hpp"

namespace ttdyn::system {

struct TrainMode {
  std::complex<double> eigenvalue;  // 1/s, Im > 0
  double frequency_hz = 0.0;        // |λ|/2π (undamped natural frequency)
  double damped_frequency_hz = 0.0; // Im λ/2π
  double damping_ratio = 0.0;       // −Re λ/|λ|
  std::string dominant;             // "car4 body yaw"
  double dominant_share = 0.0;      // of the mode's kinetic energy
  std::vector<double> car_share;    // per car, sums to 1
  Eigen::VectorXcd shape;           // displacement part of the eigenvector (train state), scaled
                                    // so that its largest entry is 1
};

// Underdamped modes with min_hz ≤ f ≤ max_hz, ascending in frequency. The track must be the
// rigid one (no track state): throws std::invalid_argument otherwise. x_static: the static state.
std::vector<TrainMode> train_modes(CoupledTrainTrack& sys, const Eigen::VectorXd& x_static,
                                   double min_hz = 0.1, double max_hz = 20.0);

}  // namespace ttdyn::system
