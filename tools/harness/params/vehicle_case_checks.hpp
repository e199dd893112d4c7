#pragma once
// Checks of a `vehicle` case's inputs that need more than one key, made before the model is
// built so that the message names the key at fault (file:line: key: why):
//  * the line: a transition between two non-transitions; an optional `start` per segment (a
//    chainage copied from a line table) must continue the previous segment — segments out of
//    order, overlapping or leaving a gap are refused;
//  * the speed: run.speed_kmh below the track's critical speed (critical_speed.hpp), whenever the
//    case names a track structure.
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

void check_line_segments(const ParamTree& t);
void check_speed_bound(const ParamTree& t);

// Both of the above (the one call the vehicle runner makes).
void check_vehicle_case_inputs(const ParamTree& t);

}  // namespace ttdyn::harness
