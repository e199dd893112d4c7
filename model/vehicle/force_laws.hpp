#pragma once
// Scalar force laws of the suspension elements (paper §2.1, docs/model.md §4). Each acts along one axis
// of an element; the sign convention is that of a spring: a positive deflection (or deflection
// rate) of body B relative to body A gives a positive force on A (A pulled toward B).
#include "model/vehicle/vehicle_parameters.hpp"

namespace ttdyn::vehicle {

// Bilinear damper [Ling Eq. 4] [Ling Eq. 6] [Ling Eq. 7]: F = C1·v for |v| < V0, else
// sign(v)·[C1·V0 + C2·(|v| − V0)]. Odd and continuous; its slope jumps from C1 to C2 at V0.
double bilinear_damper_force(const BilinearDamperParameters& d, double v);
// Its inverse (velocity at which the damper carries force F); needs C2 > 0.
double bilinear_damper_velocity(const BilinearDamperParameters& d, double force);
// Slope dF/dv at velocity v (C1 inside the break velocity, C2 beyond).
double bilinear_damper_slope(const BilinearDamperParameters& d, double v);

// Bump-stop [Ling Eq. 5], generalised: zero for |Δ| ≤ δ, then the odd piecewise-linear table
// F(|Δ| − δ) through (0, 0), extrapolated with the last segment's slope; returns sign(Δ)·F, i.e. a
// force that acts against the deflection (it pushes B back toward A). The one-segment table
// {e1}, {K·e1} is the linear K_ST·(|Δ| − δ) of Eq. (5).
double bump_stop_force(const BumpStopParameters& b, double deflection);

}  // namespace ttdyn::vehicle
