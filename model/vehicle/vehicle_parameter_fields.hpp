#pragma once
// The declaration of every key of the vehicle set (docs/model.md §4.1; reference/data/params/
// crh380a.toml): key, field of VehicleParameters, unit, valid range and description, one row each.
// VehicleParameters::validate() checks it; the harness reads the set's keys from it.
#include <vector>

#include "model/parameters/parameter_field.hpp"
#include "model/vehicle/vehicle_parameters.hpp"

namespace ttdyn::vehicle {

// In the order the keys are read: a row whose field is stored relative to another comes after it
// (the bump stop's deflections after its clearance).
const std::vector<parameters::ParameterField<VehicleParameters>>& vehicle_parameter_fields();

}  // namespace ttdyn::vehicle
