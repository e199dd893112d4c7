#pragma once
// The declaration of every key of the track structure set (docs/model.md §6; reference/data/params/
// ballast-track-chn60.toml): key, field of TrackParameters, unit, valid range and description, one
// row each. TrackParameters::validate() checks it; the harness reads the set's keys from it.
#include <vector>

#include "model/parameters/parameter_field.hpp"
#include "model/track/track_parameters.hpp"

namespace ttdyn::track {

const std::vector<parameters::ParameterField<TrackParameters>>& track_parameter_fields();

}  // namespace ttdyn::track
