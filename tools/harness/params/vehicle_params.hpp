#pragma once
// Loader of the vehicle parameter set (docs/model.md §4.1) from the resolved parameter tree. The keys
// are the rows of model/vehicle/vehicle_parameter_fields.hpp, read under `prefix` (the case slot,
// "vehicle"); every key of the set is read, so ParamTree's unknown-key check catches typos.
#include <string>

#include "model/vehicle/vehicle_parameters.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

vehicle::VehicleParameters load_vehicle_parameters(const ParamTree& tree,
                                                    const std::string& prefix = "vehicle");

// Convenience for tests and tools: reads reference/data/params/<name>.toml style files directly.
vehicle::VehicleParameters load_vehicle_parameters_file(const std::string& path);

}  // namespace ttdyn::harness
