#pragma once
// How the coupled train–track state is stepped (run.scheme, docs/model.md §8).
namespace ttdyn::system {

enum class StepScheme {
  zhai,         // Zhai's explicit method for every coordinate (the paper's)
  modal_exact,  // the same, with the rail modes propagated exactly under the step's pad and wheel
                // loads, extrapolated linearly over the step (integrator/exact_linear_modes.hpp)
};

}  // namespace ttdyn::system
