// Accuracy gate of the modal-exact scheme (docs/model.md §8, run.scheme = "modal-exact"), quick tier:
// the scheme at its chosen Δt against Zhai's explicit method at the paper's Δt = 1.4e-5 s, per case
// family (V1v, V1l, a random track, a low-speed curve), with the tolerances
// (gate_comparison.hpp). The test prints the measured errors.
#include <gtest/gtest.h>

#include "suites/integration/modal_exact/gate_expectations.hpp"

namespace modal_exact_gate {

// The chosen Δt of both V1 quick cases: the time-step guard's limit for them, 0.9 × π/ω of the
// highest lateral shear branch (13.19 kHz, docs/model.md §8), 2.4 × the paper's step. The gate's
// errors there are far inside the tolerances (the test prints them); past the guard the gate still
// holds at 3.7e-5 s, and what fails is the stability of the wheels' loads on that branch: on V1v-quick
// at 3.9e-5 s (ω·Δt = 3.23) the creep chatters, V1l-quick fails at 4.2e-5 s (docs/model.md §8).
constexpr double kV1QuickDt = 3.4e-5;

TEST(ModalExactGate, V1vQuick) { gate("V1v-quick", kV1QuickDt); }
TEST(ModalExactGate, V1lQuick) { gate("V1l-quick", kV1QuickDt); }

// The random track (cases/gate-random-vtm.toml: V2's VTM at 350 km/h, 150 m / 250 modes, 2.06 s):
// the same guard as V1, the highest lateral shear branch; the gate holds there.
constexpr double kRandomTrackDt = 3.4e-5;
// The low-speed curve (cases/gate-curve-vtm.toml: V5's VTM at 120 km/h into the R 600 m curve,
// Kik–Piotrowski, 150 m / 250 modes, 2.1 s): the contact on the rail bounds Δt (the lateral creep
// damping f22/v of the car's four wheels on the left rail's head: 2.998e-5 s, docs/model.md §8); the
// chosen Δt keeps 3 % below it.
constexpr double kLowSpeedCurveDt = 2.9e-5;

TEST(ModalExactGate, RandomTrack) { gate("gate-random-vtm", kRandomTrackDt); }
TEST(ModalExactGate, LowSpeedCurve) { gate("gate-curve-vtm", kLowSpeedCurveDt); }

}  // namespace modal_exact_gate
