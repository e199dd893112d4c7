#pragma once
// Parameters of the inter-vehicle connections (docs/model.md §5; paper §2.2, Eqs. (8)–(9)).
// The shipped set crh380a-intercar is an engineering estimate, not data (see its [meta]).
#include <cmath>
#include <stdexcept>
#include <string>

namespace ttdyn::coupling {

struct CouplerParameters {
  double pivot_inset = 0.0;       // m, pivot inside the car-body end
  double pivot_height = 0.0;      // m above rail
  double slack = 0.0;             // m, Δx0 (no force inside)
  double stiffness_stage1 = 0.0;  // N/m, K_CB1
  double stage_change = 0.0;      // m, X_0CB (total deflection where stage 2 begins)
  double stiffness_stage2 = 0.0;  // N/m, K_CB2
};

struct InterCarDamperParameters {
  double lateral_offset = 0.0;   // m, dampers at ±offset
  double height = 0.0;           // m above rail
  double damping_low = 0.0;      // N·s/m, C_CD1 for |v| < V_0CD
  double break_velocity = 0.0;   // m/s, V_0CD
  double damping_high = 0.0;     // N·s/m, C_CD2 beyond
  double stop_stiffness = 0.0;   // N/m, K_CD
  double stop_clearance = 0.0;   // m, X_0CD
};

struct DiaphragmParameters {
  double translational_stiffness = 0.0;  // N/m per axis
  double rotational_stiffness = 0.0;     // N·m/rad per axis
};

struct InterCarParameters {
  double car_centre_spacing = 0.0;  // m
  double car_body_length = 0.0;     // m
  CouplerParameters coupler;
  InterCarDamperParameters damper;
  DiaphragmParameters diaphragm;

  // Throws std::invalid_argument naming the field (consistency checks beyond single ranges).
  void validate() const {
    auto require = [](bool ok, const std::string& what) {
      if (!ok) throw std::invalid_argument("intercar." + what);
    };
    require(car_body_length > 0.0 && car_centre_spacing > car_body_length,
            "geometry.car_centre_spacing must exceed geometry.car_body_length (a gap between bodies)");
    require(coupler.pivot_inset >= 0.0 && 2.0 * coupler.pivot_inset < car_body_length,
            "coupler.pivot_inset must be within half a car body");
    require(coupler.slack >= 0.0, "coupler.slack must be >= 0");
    require(coupler.stage_change > coupler.slack, "coupler.stage_change must exceed coupler.slack");
    require(coupler.stiffness_stage1 > 0.0 && coupler.stiffness_stage2 > 0.0,
            "coupler stiffnesses must be > 0");
    require(damper.break_velocity > 0.0, "damper.break_velocity must be > 0");
    require(damper.damping_low >= 0.0 && damper.damping_high >= 0.0, "damper damping must be >= 0");
    require(damper.stop_clearance >= 0.0 && damper.stop_stiffness >= 0.0,
            "damper stop clearance and stiffness must be >= 0");
    require(diaphragm.translational_stiffness >= 0.0 && diaphragm.rotational_stiffness >= 0.0,
            "diaphragm stiffnesses must be >= 0");
  }
};

}  // namespace ttdyn::coupling
