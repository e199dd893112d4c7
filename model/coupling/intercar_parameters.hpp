#pragma once
// Parameters of the inter-vehicle connections (docs/model.md §5; paper §2.2, Eqs. (8)–(9)).
// The shipped set crh380a-intercar is an engineering estimate, not data (see its [meta]). Every key
// is declared once in intercar_parameter_fields.hpp.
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

  // Checks every row of intercar_parameter_fields() and the consistency of the geometry and the
  // coupler's stages; throws parameters::ParameterError carrying the key.
  void validate() const;
};

}  // namespace ttdyn::coupling
