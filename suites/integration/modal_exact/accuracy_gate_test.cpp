// Accuracy gate of the modal-exact scheme (docs/model.md §8, run.scheme = "modal-exact"), quick tier:
// the scheme at its chosen Δt against Zhai's explicit method at the paper's Δt = 1.4e-5 s, per case
// family (V1v, V1l, a random track, a low-speed curve), with the tolerances
// (gate_comparison.hpp). The test prints the measured errors.
#include <gtest/gtest.h>

#include "suites/integration/modal_exact/gate_expectations.hpp"

namespace modal_exact_gate {

// The chosen Δt of both V1 quick cases: the time-step guard's limit for them, 0.9 × π/ω of the
// highest lateral shear branch (13.19 kHz, docs/model.md §8), 2.4 × the paper's step. The gate's
// errors there are far inside the tolerances (the test prints them); what bounds Δt is the
// stability of the wheels' loads on that branch: at 3.9e-5 s (ω·Δt = 3.23) the creep chatters.
constexpr double kV1QuickDt = 3.4e-5;

TEST(ModalExactGate, V1vQuick) { gate("V1v-quick", kV1QuickDt); }
TEST(ModalExactGate, V1lQuick) { gate("V1l-quick", kV1QuickDt); }

}  // namespace modal_exact_gate
