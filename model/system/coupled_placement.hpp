#pragma once
// Where the train's wheelsets stand in the track's moving window, and the check that the window
// holds the train with its clearances (the track is truncated at both window ends: a wheel too
// close to an end sees the artificial boundary). The wheels' load points are fixed in the window
// at the train's nominal positions; the sleepers travel backward through it.
#include <vector>

#include "model/system/train.hpp"

namespace ttdyn::system {

struct CoupledPlacement {
  // Window length l_r [m] (0 for the rigid track, which has no window).
  double window_length = 0.0;
  // Distance from the window front to the leading wheelset [m].
  double front_clearance = 60.0;
  // Minimum clearances the placement must respect (0 for tests on short windows).
  double min_front_clearance = 60.0;
  double min_rear_clearance = 60.0;
};

// Window coordinate of every wheelset (car c's wheelset k at index 4c + k): car 1's leading
// wheelset front_clearance behind the window front, every other one behind it by its nominal
// distance along the train at t = 0. Throws std::invalid_argument (naming track.front_clearance or
// track.window_length and the length needed) when a clearance is below its minimum.
std::vector<double> wheelset_load_points(const Train& train, const CoupledPlacement& placement);

}  // namespace ttdyn::system
