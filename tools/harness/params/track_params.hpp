#pragma once
// Loader of the track structure parameters (model/track/track_parameters.hpp) from the resolved
// parameter tree, slot `track_structure` (reference/data/params/ballast-track-chn60.toml).
#include <string>

#include "model/track/track_parameters.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

// Reads every row of model/track/track_parameter_fields.hpp under `prefix` (rail.*, fastener.*,
// sleeper.*, ballast.*) with its range and runs TrackParameters::validate(); a violation is reported
// as InputError at the key's file:line.
track::TrackParameters load_track_parameters(const ParamTree& tree,
                                             const std::string& prefix = "track_structure");

// Path of a named set in reference/data/params ("ballast-track-chn60").
std::string track_parameter_set_path(const std::string& name);

}  // namespace ttdyn::harness
