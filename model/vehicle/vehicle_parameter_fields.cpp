#include "model/vehicle/vehicle_parameter_fields.hpp"

namespace ttdyn::vehicle {
namespace {

using parameters::ParameterField;
using parameters::kNonNegative;
using parameters::kPositive;
using parameters::ValidRange;
using F = parameters::Fields<VehicleParameters>;
using Rows = std::vector<ParameterField<VehicleParameters>>;

std::vector<ParameterField<BodyInertia>> inertia_rows() {
  using B = parameters::Fields<BodyInertia>;
  return {
      B::number("mass", "kg", kPositive, "mass", [](auto& b) -> auto& { return b.mass; }),
      B::number("Ix", "kg·m²", kPositive, "roll inertia about the CG",
                [](auto& b) -> auto& { return b.Ix; }),
      B::number("Iy", "kg·m²", kPositive, "pitch inertia about the CG",
                [](auto& b) -> auto& { return b.Iy; }),
      B::number("Iz", "kg·m²", kPositive, "yaw inertia about the CG",
                [](auto& b) -> auto& { return b.Iz; }),
  };
}

// The bilinear law of paper Eqs. (4), (6), (7); C2 > 0 keeps it invertible, which the Maxwell element
// needs (velocity from force).
std::vector<ParameterField<BilinearDamperParameters>> damper_rows() {
  using D = parameters::Fields<BilinearDamperParameters>;
  return {
      D::number("c1", "N·s/m", kPositive, "damping below the break velocity",
                [](auto& d) -> auto& { return d.c1; }),
      D::number("v0", "m/s", kPositive, "break (load-off) velocity",
                [](auto& d) -> auto& { return d.v0; }),
      D::number("c2", "N·s/m", kPositive, "damping above the break velocity",
                [](auto& d) -> auto& { return d.c2; }),
      D::optional_number("series_stiffness", "N/m", kNonNegative,
                         "series spring of the Maxwell element (0 or absent: none)",
                         [](auto& d) -> auto& { return d.series_stiffness; }),
  };
}

Rows bodies_and_geometry() {
  return parameters::joined<VehicleParameters>({
      parameters::nested<VehicleParameters>(inertia_rows(), "carbody.", "car body ",
                                            [](auto& v) -> auto& { return v.carbody; }),
      {F::number("carbody.cg_height", "m", kPositive, "car-body CG height above the rail top",
                 [](auto& v) -> auto& { return v.carbody_cg_height; })},
      parameters::nested<VehicleParameters>(inertia_rows(), "bogie.", "bogie frame ",
                                            [](auto& v) -> auto& { return v.bogie; }),
      {F::number("bogie.cg_height", "m", kPositive, "bogie-frame CG height above the rail top",
                 [](auto& v) -> auto& { return v.bogie_cg_height; }),
       F::optional_flag("bogie.inertia_placeholder",
                        "the bogie inertias are placeholders of the source (docs/model.md §4.1)",
                        [](auto& v) -> auto& { return v.bogie_inertia_placeholder; })},
      parameters::nested<VehicleParameters>(inertia_rows(), "wheelset.", "wheelset ",
                                            [](auto& v) -> auto& { return v.wheelset; }),
      {F::number("wheelset.nominal_radius", "m", kPositive,
                 "rolling radius r0 at the taping line; also the wheelset centre height",
                 [](auto& v) -> auto& { return v.wheel_radius; }),
       F::number("wheelset.back_to_back", "m", kPositive, "wheel back-to-back distance",
                 [](auto& v) -> auto& { return v.back_to_back; }),
       F::number("wheelset.taping_line_from_flange_back", "m", kNonNegative,
                 "taping line's distance from the flange back",
                 [](auto& v) -> auto& { return v.taping_line_from_flange_back; }),
       F::number("geometry.half_wheelbase", "m", kPositive, "half the bogie's wheelbase",
                 [](auto& v) -> auto& { return v.half_wheelbase; }),
       F::number("geometry.half_bogie_distance", "m", kPositive,
                 "half the distance between the bogie centres",
                 [](auto& v) -> auto& { return v.half_bogie_distance; })},
  });
}

Rows primary_suspension() {
  return parameters::joined<VehicleParameters>({
      {F::number("primary.spring.kx", "N/m", kPositive,
                 "primary spring, longitudinal, per axle box",
                 [](auto& v) -> auto& { return v.primary_kx; }),
       F::number("primary.spring.ky", "N/m", kPositive, "primary spring, lateral, per axle box",
                 [](auto& v) -> auto& { return v.primary_ky; }),
       F::number("primary.spring.kz", "N/m", kPositive, "primary spring, vertical, per axle box",
                 [](auto& v) -> auto& { return v.primary_kz; }),
       F::number("primary.spring.half_span", "m", kPositive,
                 "primary springs' lateral distance from the car's centre plane",
                 [](auto& v) -> auto& { return v.primary_half_span; }),
       F::number("primary.rotary_arm.node_distance_from_bogie_centre", "m", kNonNegative,
                 "rotary-arm node from the bogie centre (documented; lumped at the axle box)",
                 [](auto& v) -> auto& { return v.rotary_arm_node_distance; }),
       F::number("primary.rotary_arm.node_height", "m", kNonNegative,
                 "rotary-arm node height (documented; lumped at the axle box)",
                 [](auto& v) -> auto& { return v.rotary_arm_node_height; })},
      parameters::nested<VehicleParameters>(
          damper_rows(), "primary.vertical_damper.", "primary vertical damper: ",
          [](auto& v) -> auto& { return v.primary_vertical_damper; }),
      {F::number("primary.vertical_damper.half_span", "m", kPositive,
                 "primary vertical dampers' lateral distance from the centre plane",
                 [](auto& v) -> auto& { return v.primary_damper_half_span; }),
       F::number("primary.vertical_damper.distance_from_bogie_centre", "m", kNonNegative,
                 "primary vertical dampers' longitudinal distance from the bogie centre",
                 [](auto& v) -> auto& { return v.primary_damper_distance; })},
  });
}

Rows air_springs() {
  return {
      F::number("secondary.air_spring.kx", "N/m", kPositive, "air spring, longitudinal, per side",
                [](auto& v) -> auto& { return v.air_spring_kx; }),
      F::number("secondary.air_spring.ky", "N/m", kPositive, "air spring, lateral, per side",
                [](auto& v) -> auto& { return v.air_spring_ky; }),
      F::number("secondary.air_spring.kz", "N/m", kPositive, "air spring, vertical, per side",
                [](auto& v) -> auto& { return v.air_spring_kz; }),
      F::number("secondary.air_spring.cz", "N·s/m", kNonNegative, "air spring, vertical damping",
                [](auto& v) -> auto& { return v.air_spring_cz; }),
      F::number("secondary.air_spring.half_span", "m", kPositive,
                "air springs' lateral distance from the centre plane",
                [](auto& v) -> auto& { return v.air_spring_half_span; }),
      F::number("secondary.air_spring.lower_height", "m", kPositive,
                "air spring's bogie end, above the rail top",
                [](auto& v) -> auto& { return v.air_spring_lower_height; }),
      F::number("secondary.air_spring.upper_height", "m", kPositive,
                "air spring's car-body end, above the rail top",
                [](auto& v) -> auto& { return v.air_spring_upper_height; }),
  };
}

Rows secondary_dampers() {
  return parameters::joined<VehicleParameters>({
      parameters::nested<VehicleParameters>(damper_rows(), "secondary.yaw_damper.",
                                            "yaw damper: ",
                                            [](auto& v) -> auto& { return v.yaw_damper; }),
      {F::number("secondary.yaw_damper.half_span", "m", kPositive,
                 "yaw dampers' lateral distance from the centre plane",
                 [](auto& v) -> auto& { return v.yaw_damper_half_span; }),
       F::number("secondary.yaw_damper.height", "m", kPositive, "yaw dampers above the rail top",
                 [](auto& v) -> auto& { return v.yaw_damper_height; })},
      parameters::nested<VehicleParameters>(damper_rows(), "secondary.lateral_damper.",
                                            "lateral damper: ",
                                            [](auto& v) -> auto& { return v.lateral_damper; }),
      {F::number("secondary.lateral_damper.distance_from_bogie_centre", "m", kNonNegative,
                 "lateral damper's longitudinal distance from the bogie centre",
                 [](auto& v) -> auto& { return v.lateral_damper_distance; }),
       F::number("secondary.lateral_damper.bogie_end_height", "m", kPositive,
                 "lateral damper's bogie end above the rail top",
                 [](auto& v) -> auto& { return v.lateral_damper_bogie_height; }),
       F::number("secondary.lateral_damper.body_end_height", "m", kPositive,
                 "lateral damper's car-body end above the rail top",
                 [](auto& v) -> auto& { return v.lateral_damper_body_height; })},
  });
}

// The file gives the table's deflections including the clearance; the force law takes them beyond
// it (force_laws.hpp), so the clearance is read first.
Rows bump_stop_and_rods() {
  return {
      F::number("secondary.bump_stop.height", "m", kPositive,
                "lateral bump stop above the rail top",
                [](auto& v) -> auto& { return v.bump_stop_height; }),
      F::number("secondary.bump_stop.clearance", "m", kNonNegative, "bump stop's free play",
                [](auto& v) -> auto& { return v.bump_stop.clearance; }),
      F::numbers("secondary.bump_stop.total_deflection", "m", kPositive,
                 "bump stop table: deflections including the clearance, increasing",
                 {[](const VehicleParameters& v) {
                    auto total = v.bump_stop.deflection_beyond;
                    for (double& d : total) d += v.bump_stop.clearance;
                    return total;
                  },
                  [](VehicleParameters& v, std::vector<double> total) {
                    for (double& d : total) d -= v.bump_stop.clearance;
                    v.bump_stop.deflection_beyond = std::move(total);
                  }}),
      F::numbers("secondary.bump_stop.force", "N", kNonNegative,
                 "bump stop table: forces at those deflections, increasing",
                 parameters::member<VehicleParameters, std::vector<double>>(
                     [](auto& v) -> auto& { return v.bump_stop.force; })),
      F::number("secondary.traction_rod.stiffness", "N/m", kPositive,
                "traction rod, longitudinal, body to bogie",
                [](auto& v) -> auto& { return v.traction_rod_stiffness; }),
      F::number("secondary.traction_rod.bogie_end_height", "m", kPositive,
                "traction rod's bogie end above the rail top",
                [](auto& v) -> auto& { return v.traction_rod_bogie_height; }),
      F::number("secondary.traction_rod.body_end_height", "m", kPositive,
                "traction rod's car-body end above the rail top",
                [](auto& v) -> auto& { return v.traction_rod_body_height; }),
      F::number("secondary.anti_roll_bar.stiffness", "N·m/rad", kNonNegative,
                "anti-roll bar, on the relative roll of body and bogie",
                [](auto& v) -> auto& { return v.anti_roll_stiffness; }),
      F::optional_flag("options.maxwell_dampers",
                       "use the dampers' series stiffness (docs/model.md §4)",
                       [](auto& v) -> auto& { return v.maxwell_dampers; }),
  };
}

}  // namespace

const std::vector<ParameterField<VehicleParameters>>& vehicle_parameter_fields() {
  static const Rows rows = parameters::joined<VehicleParameters>(
      {bodies_and_geometry(), primary_suspension(), air_springs(), secondary_dampers(),
       bump_stop_and_rods()});
  return rows;
}

}  // namespace ttdyn::vehicle
