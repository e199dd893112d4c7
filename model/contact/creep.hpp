#pragma once
// Tangential contact forces from creepages (docs/model.md §7.2): Kalker's linear theory with
// Shen–Hedrick–Elkins saturation (Shen, Hedrick & Elkins 1983).
//
// Contact frame: t1 along the rolling direction, t2 lateral in the contact plane, t3 the normal into
// the RAIL; (t1, t2, t3) right-handed. Creepages (wheel material minus rail material, divided by the
// speed v): ξx = Δv·t1/v, ξy = Δv·t2/v, spin φ = Δω·t3/v [1/m]. Forces and moment ON THE WHEEL:
//   Fx = −f11·ξx,   Fy = −f22·ξy − f23·φ,   Mz = f23·ξy − f33·φ   (about t3),
// f11 = G·ab·C11, f22 = G·ab·C22, f23 = G·(ab)^{3/2}·C23, f33 = G·(ab)²·C33.
// Saturation: F = sqrt(Fx² + Fy²), u = F/(μN); F' = μN(u − u²/3 + u³/27) for u ≤ 3, else μN;
// Fx, Fy and Mz are scaled by ε = F'/F.
#include "model/contact/kalker.hpp"

namespace ttdyn::contact {

struct Creepages {
  double longitudinal = 0.0;  // ξx [-]
  double lateral = 0.0;       // ξy [-]
  double spin = 0.0;          // φ [1/m]
};

struct CreepForces {
  double fx = 0.0, fy = 0.0;  // [N] on the wheel, contact frame
  double mz = 0.0;            // [N·m] about t3, on the wheel
  double saturation = 1.0;    // ε = F'/F applied (1 in the linear range)
};

struct CreepCoefficients {
  double f11 = 0, f22 = 0, f23 = 0, f33 = 0;
};

// a (rolling direction), b [m]; shear modulus [Pa]; ν for the table.
CreepCoefficients kalker_linear(double a, double b, double shear_modulus, double poisson_ratio);

CreepForces linear_creep_forces(const CreepCoefficients& f, const Creepages& c);

// Shen–Hedrick–Elkins saturation of the linear forces at normal load N [N] and friction μ.
CreepForces shen_hedrick_elkins(const CreepCoefficients& f, const Creepages& c, double normal_load,
                                double friction);

// The SHE curve itself: F'/(μN) as a function of u = F/(μN).
double she_saturated_ratio(double u);

}  // namespace ttdyn::contact
