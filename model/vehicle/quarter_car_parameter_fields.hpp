#pragma once
// The declaration of every key of the quarter-car set (case H0; reference/data/params/
// quarter-car-h0.toml): key, field of QuarterCarParameters, unit, valid range and description, one
// row each. QuarterCarParameters::validate() checks it; the harness reads the set's keys from it.
#include <vector>

#include "model/parameters/parameter_field.hpp"
#include "model/vehicle/quarter_car.hpp"

namespace ttdyn::vehicle {

const std::vector<parameters::ParameterField<QuarterCarParameters>>& quarter_car_parameter_fields();

}  // namespace ttdyn::vehicle
