#pragma once
// The declaration of every key of the inter-vehicle connection set (docs/model.md §5;
// reference/data/params/crh380a-intercar.toml): key, field of InterCarParameters, unit, valid range
// and description, one row each. InterCarParameters::validate() checks it; the harness reads the
// set's keys from it.
#include <vector>

#include "model/coupling/intercar_parameters.hpp"
#include "model/parameters/parameter_field.hpp"

namespace ttdyn::coupling {

const std::vector<parameters::ParameterField<InterCarParameters>>& intercar_parameter_fields();

}  // namespace ttdyn::coupling
