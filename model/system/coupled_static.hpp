#pragma once
// Static equilibrium of the train coupled to the track, before t = 0, under gravity on the
// undisturbed track (Hertz preload included): every body's residual below a stated fraction of
// its weight and the wheel loads summing to the train's weight. Named steps
// (CoupledTrainTrack::static_equilibrium, model/system/coupled_static.cpp):
//   1. cars alone on smooth, undeflected rails: each car's own Newton from its zero state;
//   2. raise the irregularity (only when one lies under a wheel at t = 0): the vertical
//      irregularity in steps, each car's Newton from the previous step (from the smooth state the
//      wheels would hang above or sink into a random rail by ≈ 1 mm, ten times the static Hertz
//      approach: Newton then finds no contact); a step that does not converge is halved, down to
//      1/irregularity_steps;
//   3. settle the train: one Newton over all cars with the inter-car connections live;
//   4. settle on the track (moving rails only): the track's static solve under the wheels' rail
//      loads, then step 3 again on the deflected rails (each car first heaved by the mean rail
//      change under it, which keeps every wheel in contact), until the wheel loads no longer
//      change. Each part then meets its own bound: the train is static on the final rails (its
//      Newton bound), the track is static under the final loads but for their change since its
//      solve (track_load_tolerance). The train's residual is not re-checked on rails from a
//      further track solve: the contact is ≈ 15 times stiffer than the track under a wheel, so
//      rails that move by 1e−13 m (the track solver's round-off under loads that differ by the
//      train's Newton floor) already give 2e−4 N, 1e−8 of a wheelset's weight.
// The lateral irregularity is left out of the static state: with it, the wheelsets' weak lateral
// static stiffness puts Newton on the jumps of the contact point (a wheelset at y = 3.3 mm,
// stalled, on V2-quick); it acts from t = 0 as a start transient of the run-in.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "model/track/track_model.hpp"
#include "model/vehicle/static_equilibrium.hpp"

namespace ttdyn::system {

struct CoupledStaticOptions {
  int max_iterations = 30;  // track-static / train-static alternations (step 4)
  // Step 4 stops when no wheel load changed by more than this fraction of P0 (the lightest car's
  // mean wheel load) in the train's solve on the last rails: 6.5 mN, 1e−7 of P0, far above the
  // train's Newton floor (≈ 1e−4 N), far below any load of interest.
  double track_load_tolerance = 1e-7;
  double t = 0.0;           // time at which the track positions are taken
  // Newton on smooth, undeflected rails (steps 1, 3 on the rigid undisturbed track).
  vehicle::NewtonOptions newton{};
  // Body residual bound on deflected or irregular rails (relative to each body's weight). There
  // the profile contact's residual has a floor of ≈ 2e−9 of the body weights (V1v-quick: Newton
  // stalls at 2.3e−9, i.e. 5e−5 N on a wheelset), above the 1e−9 of the undeflected solve.
  double deflected_rail_bound = 1e-8;
  // Step 2's continuation: its largest share step and, as 1/irregularity_steps, its finest
  // (fixed steps of 1/8 diverged on V2-quick; 1/32 always converged).
  double max_irregularity_step = 0.25;
  int irregularity_steps = 32;
};

using WheelArray = std::array<std::array<double, 2>, 4>;                 // [wheelset][L/R]
using RailArray = vehicle::CarRails;                                    // [wheelset][L/R]

struct CoupledStaticResult {
  Eigen::VectorXd x;  // static state of the coupled system (velocities zero)
  int iterations = 0;         // track-static / train-static alternations (0 for the rigid track)
  int newton_iterations = 0;  // of the train's coupled Newton, summed over the alternations
  bool converged = false;
  double last_load_change = 0.0;        // largest wheel-load change of the last alternation / P0
  double last_deflection_change = 0.0;  // m, largest rail change of the last track solve
  std::vector<vehicle::StaticResult> cars;  // each car's figures at the static state
  track::StaticSolveReport track;           // the track's last static solve
  // Every body of the train at the static state on the final rails, connections applied
  // ("car<k> <body>"), and the largest residual over a body's weight; the bound that applied.
  std::vector<vehicle::BodyResidual> bodies;
  double car_relative_residual = 0.0;
  double bound = 0.0;
  // Largest inter-car connection load at the static state (train_static.hpp's measure), N, and
  // relative to the lightest car's weight (0 for one car).
  double max_connection_force = 0.0;
  double max_connection_force_relative = 0.0;
  std::vector<WheelArray> wheel_loads;  // P [car][wheelset][side], N
  // The rails the static state is defined on [car][wheelset]: each rail's motion at its wheel
  // [side], and the share of the irregularity the state was solved with (lateral 0 on a track
  // irregular under the wheels, header).
  std::vector<RailArray> rails;
};

}  // namespace ttdyn::system
