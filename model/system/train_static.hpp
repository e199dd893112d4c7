#pragma once
// Static equilibrium of the train on given rails (the rigid track, or a flexible track held at a
// deflection): one Newton solve (model/vehicle/static_equilibrium.hpp)
// over every car at once, with the inter-car connections live in the residual. The Jacobian
// keeps the coupling: car c's residual depends on cars c − 1 … c + 1 through the connections on
// their car bodies, and that band is probed exactly (cars three apart are probed together). A
// car-by-car sweep with the neighbours held would see only the diagonal blocks and converge
// linearly, slower the stiffer the connections (it stalled with the diaphragm ×4).
//
// The connections are measured from their nominal configuration, so on level undisturbed rails
// with every car at its own static state they carry nothing and the train's static state is each
// car's own; the train solve then returns at once. Where they do carry load (cars on an
// irregularity or on moved rails, cars of different preloads) it settles them with the cars.
// Every car body's longitudinal position stays neutral (held at its start value): the coupler's
// slack gives the chain no static longitudinal stiffness.
#include <Eigen/Core>
#include <vector>

#include "model/system/train.hpp"
#include "model/vehicle/static_equilibrium.hpp"

namespace ttdyn::system {

struct TrainStaticOptions {
  vehicle::NewtonOptions newton{};
  double t = 0.0;            // time at which the cars' track positions are taken
  Eigen::VectorXd start{};   // empty: every car solved alone from zero first
  // The rails under every car (one entry per car, as Train::accelerations), or empty: still.
  std::vector<vehicle::CarRails> rails{};
};

struct TrainStaticResult {
  Eigen::VectorXd x;  // the train's static state (velocities zero)
  bool converged = false;
  int iterations = 0;  // of the coupled Newton (0: the cars' own states were already the train's)
  std::vector<vehicle::StaticResult> cars;  // per car, at x with the connections applied
  // Largest connection load at the static state (coupler / damper axial forces, diaphragm
  // force magnitude, diaphragm moment per 1 m), N; and relative to the lightest car's weight.
  double max_connection_force = 0.0;
  double max_connection_force_relative = 0.0;
  double max_relative_residual = 0.0;  // worst body's residual over its weight
  std::vector<vehicle::BodyResidual> bodies;  // every body of the train ("car<k> <body>")
};

// The train's Newton problem on the given rails (as TrainStaticOptions::rails; copied into the
// residual hook): unknowns, bodies named "car<k> <body>", the car block structure, and the
// residual (connections then cars, as Train::accelerations).
vehicle::StaticProblem train_static_problem(Train& train, double t,
                                            const std::vector<vehicle::CarRails>& rails = {});

// Throws vehicle::StaticNotConverged (with the per-body residuals) when the bound is not
// reached. Leaves the train's connection buffers and the cars' external loads and contact
// outputs at the static state.
TrainStaticResult solve_train_static(Train& train, const TrainStaticOptions& opt = {});

// Largest load in the connections' last evaluation: coupler and damper axial forces, diaphragm
// force magnitude and moment magnitude per 1 m (N).
double max_connection_force(const Train& train);

}  // namespace ttdyn::system
