// Accuracy gate of the modal-exact scheme (docs/model.md §8), full tier (label full, not run by CI):
// V1v-full and V1l-full, the paper's 420 m window with 1000 modes per rail direction, the scheme at
// its chosen Δt against Zhai at the paper's Δt = 1.4e-5 s with the tolerances
// (../gate_comparison.hpp). Named FullTierGate so that `ctest -R "ModalExact|modal_exact"` keeps to
// the quick gate and the CLI tests; run it with `ctest -L full -R FullTierGate`.
#include <gtest/gtest.h>

#include "suites/integration/modal_exact/gate_expectations.hpp"

namespace modal_exact_gate {

// The time-step guard's limit for the paper's window: 0.9 × π/ω of its highest lateral shear branch
// (14.0 kHz, docs/model.md §8), 3.22e-5 s.
constexpr double kV1FullDt = 3.2e-5;

TEST(FullTierGate, V1vFull) { gate("V1v-full", kV1FullDt); }
TEST(FullTierGate, V1lFull) { gate("V1l-full", kV1FullDt); }

}  // namespace modal_exact_gate
