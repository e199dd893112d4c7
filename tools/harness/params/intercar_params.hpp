#pragma once
// Loads the inter-vehicle connection set (slot `intercar`, docs/model.md §5) from a resolved tree:
// the rows of model/coupling/intercar_parameter_fields.hpp.
#include <string>

#include "model/coupling/intercar_parameters.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

coupling::InterCarParameters load_intercar_parameters(const ParamTree& tree,
                                                      const std::string& prefix = "intercar");

}  // namespace ttdyn::harness
