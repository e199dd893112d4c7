#pragma once
// The declared list of model parameters the gate audit perturbs (reference/data/audit/
// gate-parameters.toml, or a file given with --params):
//   [[parameter]]
//   key = "vehicle.carbody.mass"        # key path as `ttdyn params CASE` prints it
//   why = "…"                           # one line: why a change of it must not pass the gate
//   family = "vehicle"                  # optional: which case family should see it
//   also = ["…"]                        # optional: keys scaled by the same factor, where the
//                                       # model requires them consistent (mass and mass per length)
#include <string>
#include <vector>

namespace ttdyn::harness::audit {

struct GateParameter {
  std::string key, why, family;
  std::vector<std::string> also;
};

// <reference data>/audit/gate-parameters.toml.
std::string default_gate_parameters_path();

// Throws InputError (file:line: key) on a missing key/why, an unknown field, a duplicate key or an
// empty list.
std::vector<GateParameter> read_gate_parameters(const std::string& path);

}  // namespace ttdyn::harness::audit
