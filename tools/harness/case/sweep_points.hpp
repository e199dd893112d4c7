#pragma once
// A case's speed sweep (docs/model.md §12): the [sweep] table of a case file declares the points,
// each an ordinary run of the case with its speed (and formation) replaced. A point is addressed
// like a variant, CASE@<point>, so that `run`, `check` and `golden update` take it as they take a
// variant, and each point has its own golden folder golden/<case-id>@<point>/.
//
//   [sweep]
//   speeds_kmh = [200.0, 300.0, 400.0]   # run.speed_kmh of the points
//   cars = [1, 8]                        # optional: formation.cars of the points (1 = the VTM)
//
// Points in order: for each entry of `cars`, every speed; named "v<speed>-c<cars>" ("v300-c8"),
// or "v<speed>" without `cars`.
#include <string>
#include <vector>

#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

struct SweepPoint {
  std::string name;      // "v300-c8"
  double speed_kmh = 0;  // km/h
  int cars = 0;          // 0: the case's own formation
  // The case's keys the point sets, as `--set` assignments.
  std::vector<std::string> assignments() const;
};

// The points of the [sweep] table of a case file's own keys (none without one). Throws InputError
// naming file:line and key for a sweep without speeds, a speed that is not positive, a repeated
// speed or formation, a car count that is not a whole number in 1 … 64, or `cars` in a case without
// formation.cars.
std::vector<SweepPoint> sweep_points(const ParamTree& case_keys);

}  // namespace ttdyn::harness
