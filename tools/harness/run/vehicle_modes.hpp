#pragma once
// `ttdyn modes CASE --vehicle`: the rigid-body modes of a vehicle case's formation (VTM or the
// N-car TTM) on rigid track at the case's speed (model/system/train_modes.hpp, docs/model.md §5).
#include <vector>

#include "model/system/train_modes.hpp"
#include "tools/harness/case/case_file.hpp"

namespace ttdyn::harness {

struct VehicleModesReport {
  int cars = 1;
  double speed = 0.0;  // m/s
  std::vector<system::TrainMode> modes;
};

// The case must be of kind vehicle and on rigid track (the caller overrides track.model = rigid);
// InputError otherwise or when the static solution fails.
VehicleModesReport vehicle_modes(const LoadedCase& c, double min_hz, double max_hz);

}  // namespace ttdyn::harness
