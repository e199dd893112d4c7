#pragma once
// Exact propagation over one step Δt of linear oscillators with unit mass under a force that is
// held, or varies linearly, over the step (docs/model.md §8, the modal-exact scheme):
//   scalar:   x'' + c·x' + k·x = f0 + r·s/Δt,   0 ≤ s ≤ Δt
//   2×2:      [q w]'' + [[a, −c], [−c, b]]·[q w] = [f0 + r·s/Δt, 0]   (undamped, loaded on q)
// The 2×2 block is the Timoshenko bending/shear pair of a rail mode (model/track/rail_modal.hpp):
// its two branches are decoupled by the rotation to the eigenvectors of the symmetric stiffness and
// each branch is a scalar oscillator. The coefficients are closed-form functions of Δt computed
// once at construction, so one step costs a few multiplications and holds for any ω·Δt: nothing
// here bounds Δt.
namespace ttdyn::integrator {

// One step of x'' + c·x' + k·x = f0 + r·s/Δt (unit mass, k > 0, c ≥ 0):
//   x1 = xx·x0 + xv·v0 + xf·f0 + xr·r,   v1 = vx·x0 + vv·v0 + vf·f0 + vr·r.
struct OscillatorStep {
  double xx = 1.0, xv = 0.0, xf = 0.0, xr = 0.0;
  double vx = 0.0, vv = 1.0, vf = 0.0, vr = 0.0;
};

// Throws std::invalid_argument unless k > 0, c ≥ 0 and dt > 0 (all finite).
OscillatorStep scalar_oscillator_step(double k, double c, double dt);

// One step of the undamped 2×2 pair loaded on its first coordinate: the transition of (q, w, q̇, ẇ)
// as 2×2 blocks (row-major [qq, qw, wq, ww]) and the load's columns (q, w rows).
struct PairStep {
  double xx[4], xv[4], vx[4], vv[4];
  double xf[2], xr[2], vf[2], vr[2];
};

// a, b > 0 and a·b > c² (positive definite). Throws std::invalid_argument otherwise.
PairStep undamped_pair_step(double a, double b, double c, double dt);

}  // namespace ttdyn::integrator
