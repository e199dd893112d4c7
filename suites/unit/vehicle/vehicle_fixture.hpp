#pragma once
// Shared set-up of the vehicle tests: the crh380a parameter set and a linearised conical contact
// whose Kalker coefficients come from docs/model.md §7.2's formulas for a representative ellipse.
#include <cmath>
#include <string>

#include "model/vehicle/linear_conical_contact.hpp"
#include "model/vehicle/vehicle_parameters.hpp"
#include "tools/harness/params/vehicle_params.hpp"

namespace ttdyn::vehicle::vtest {

inline VehicleParameters crh380a() {
  return harness::load_vehicle_parameters_file(std::string(TTDYN_SOURCE_DIR) +
                                               "/reference/data/params/crh380a.toml");
}

// Linear creep coefficients f11 = G·ab·C11, f22 = G·ab·C22, f23 = G·(ab)^1.5·C23,
// f33 = G·(ab)²·C33 (docs/model.md §7.2) for a = 6.0 mm, b = 4.8 mm (a/b = 1.25, the order of a
// 65 kN wheel load on a 0.43 m wheel and a 60 kg/m rail crown), G = 8.2e10 Pa and Kalker's
// coefficients at b/a = 0.8 for ν = 0.28 (0.8·(ν=0.25) + 0.2·(ν=0.5) of the Kalker table in docs/model.md §7.2).
inline LinearConicalContactParameters conical_contact(const VehicleParameters& p,
                                                      double conicity = 0.05) {
  LinearConicalContactParameters c;
  c.conicity = conicity;
  c.wheel_radius = p.wheel_radius;
  c.half_distance = p.contact_half_distance();
  c.static_load = p.static_wheel_load();
  c.hertz_G = 4.57e-8 * std::pow(p.wheel_radius, -0.149);  // Zhai, conical tread (docs/model.md §7.2)
  const double G = 8.2e10, ab = 6.0e-3 * 4.8e-3;
  const double C11 = 0.8 * 4.36 + 0.2 * 5.42, C22 = 0.8 * 3.99 + 0.2 * 4.39;
  const double C23 = 0.8 * 1.75 + 0.2 * 1.94, C33 = 0.8 * 1.04 + 0.2 * 0.954;
  c.f11 = G * ab * C11;
  c.f22 = G * ab * C22;
  c.f23 = G * std::pow(ab, 1.5) * C23;
  c.f33 = G * ab * ab * C33;
  return c;
}

}  // namespace ttdyn::vehicle::vtest
