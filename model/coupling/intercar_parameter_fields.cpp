#include "model/coupling/intercar_parameter_fields.hpp"

namespace ttdyn::coupling {
namespace {

using parameters::ParameterField;
using parameters::kNonNegative;
using parameters::kPositive;
using parameters::ValidRange;
using F = parameters::Fields<InterCarParameters>;

// Paper Eqs. (8)–(9).
std::vector<ParameterField<InterCarParameters>> intercar_rows() {
  // Heights of the coupler pivot and the dampers [m above the rail top].
  const ValidRange height_above_rail = ValidRange::between(
      0.0, 4.5, "on a car inside the UIC kinematic gauge, at most about 4.5 m above the rail");
  return {
      F::number("geometry.car_centre_spacing", "m", kPositive, "distance between car centres",
                [](auto& s) -> auto& { return s.car_centre_spacing; }),
      F::number("geometry.car_body_length", "m", kPositive, "car-body length",
                [](auto& s) -> auto& { return s.car_body_length; }),
      F::number("coupler.pivot_inset", "m", kNonNegative, "coupler pivot inside the car-body end",
                [](auto& s) -> auto& { return s.coupler.pivot_inset; }),
      F::number("coupler.pivot_height", "m", height_above_rail, "coupler pivot above the rail",
                [](auto& s) -> auto& { return s.coupler.pivot_height; }),
      F::number("coupler.slack", "m", kNonNegative, "coupler slack Δx0 (no force inside)",
                [](auto& s) -> auto& { return s.coupler.slack; }),
      F::number("coupler.stiffness_stage1", "N/m", kPositive,
                "coupler's first-stage stiffness K_CB1",
                [](auto& s) -> auto& { return s.coupler.stiffness_stage1; }),
      F::number("coupler.stage_change", "m", kPositive,
                "total deflection where the second stage begins, X_0CB",
                [](auto& s) -> auto& { return s.coupler.stage_change; }),
      F::number("coupler.stiffness_stage2", "N/m", kPositive,
                "coupler's second-stage stiffness K_CB2",
                [](auto& s) -> auto& { return s.coupler.stiffness_stage2; }),
      F::number("damper.lateral_offset", "m", kNonNegative, "inter-car dampers at ± this",
                [](auto& s) -> auto& { return s.damper.lateral_offset; }),
      F::number("damper.height", "m", height_above_rail, "inter-car dampers above the rail",
                [](auto& s) -> auto& { return s.damper.height; }),
      F::number("damper.damping_low", "N·s/m", kNonNegative,
                "damping C_CD1 below the break velocity",
                [](auto& s) -> auto& { return s.damper.damping_low; }),
      F::number("damper.break_velocity", "m/s", kPositive, "break velocity V_0CD",
                [](auto& s) -> auto& { return s.damper.break_velocity; }),
      F::number("damper.damping_high", "N·s/m", kNonNegative,
                "damping C_CD2 above the break velocity",
                [](auto& s) -> auto& { return s.damper.damping_high; }),
      F::number("damper.stop_stiffness", "N/m", kNonNegative, "damper end stop's stiffness K_CD",
                [](auto& s) -> auto& { return s.damper.stop_stiffness; }),
      F::number("damper.stop_clearance", "m", kNonNegative, "damper end stop's clearance X_0CD",
                [](auto& s) -> auto& { return s.damper.stop_clearance; }),
      F::number("diaphragm.translational_stiffness", "N/m", kNonNegative,
                "vestibule diaphragm, per translation axis",
                [](auto& s) -> auto& { return s.diaphragm.translational_stiffness; }),
      F::number("diaphragm.rotational_stiffness", "N·m/rad", kNonNegative,
                "vestibule diaphragm, per rotation axis",
                [](auto& s) -> auto& { return s.diaphragm.rotational_stiffness; }),
  };
}

}  // namespace

const std::vector<ParameterField<InterCarParameters>>& intercar_parameter_fields() {
  static const auto rows = intercar_rows();
  return rows;
}

}  // namespace ttdyn::coupling
