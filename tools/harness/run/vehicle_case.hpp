#pragma once
// case.kind = "vehicle": a formation of N cars of the `vehicle` set (formation.cars; 1 = VTM, the
// default; 8 = the paper's TTM) joined by the `intercar` connection set, on the profile-based
// wheel–rail contact (docs/model.md §4, §5, §7), coupled to the rigid, equivalent or flexible track
// (track.model; docs/model.md §6) by model/system/coupled_train_track.hpp — one code path for VTM and
// TTM. Keys: suites/cases/README.md, sections "vehicle" and "formation".
#include <array>
#include <memory>
#include <vector>

#include "model/system/coupled_train_track.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_output.hpp"
#include "tools/harness/run/vehicle_setup.hpp"

namespace ttdyn::harness {

struct VehicleStaticReport {
  std::vector<std::array<std::array<double, 2>, 4>> wheel_loads;  // [car][wheelset][L/R], N
  double total_weight = 0.0;       // N, whole formation
  double wheel_load_sum = 0.0;     // N, whole formation
  double max_residual = 0.0;       // N (largest body force residual, worst car)
  double max_relative_residual = 0.0;
  double bound = 0.0;
  int iterations = 0;              // Newton iterations of the worst car's last solve
  // Coupled system (flexible / equivalent track): car-static ↔ track-static alternations and the
  // rail deflection under each wheel [car][wheelset][L/R] (m, z down). Empty / 0 on rigid track.
  bool moving_rails = false;
  int coupled_iterations = 0;
  std::vector<std::array<std::array<double, 2>, 4>> rail_deflection;
  double max_connection_force = 0.0;  // N, largest inter-car load at the static state
  double max_connection_force_relative = 0.0;  // of the lightest car's weight
};

// Reads the case (every key) and builds the coupled model; InputError on bad input. For tests
// and benchmarks that drive the model themselves.
std::unique_ptr<VehicleSetup> build_vehicle_model(const LoadedCase& c);

// The coupled static options the runner uses for this setup (the same for every formation).
system::CoupledStaticOptions static_options(const VehicleSetup& s);

// The coupled static solution of a built setup; InputError naming the case file when it fails.
system::CoupledStaticResult solve_static(VehicleSetup& s, const LoadedCase& c);

// Static equilibrium of the case's train on undisturbed track (docs/model.md §7.3).
VehicleStaticReport static_vehicle_case(const LoadedCase& c);

}  // namespace ttdyn::harness
