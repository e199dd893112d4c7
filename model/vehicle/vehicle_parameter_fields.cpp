#include "model/vehicle/vehicle_parameter_fields.hpp"

namespace ttdyn::vehicle {
namespace {

using parameters::ParameterField;
using parameters::ValidRange;
using F = parameters::Fields<VehicleParameters>;
using Rows = std::vector<ParameterField<VehicleParameters>>;

const ValidRange positive = ValidRange::positive();
const ValidRange non_negative = ValidRange::non_negative();

std::vector<ParameterField<BodyInertia>> inertia_rows() {
  using B = parameters::Fields<BodyInertia>;
  return {
      B::number("mass", "kg", positive, "mass", [](auto& b) -> auto& { return b.mass; }),
      B::number("Ix", "kg·m²", positive, "roll inertia about the CG",
                [](auto& b) -> auto& { return b.Ix; }),
      B::number("Iy", "kg·m²", positive, "pitch inertia about the CG",
                [](auto& b) -> auto& { return b.Iy; }),
      B::number("Iz", "kg·m²", positive, "yaw inertia about the CG",
                [](auto& b) -> auto& { return b.Iz; }),
  };
}

// The bilinear law of paper Eqs. (4), (6), (7); C2 > 0 keeps it invertible, which the Maxwell element
// needs (velocity from force).
std::vector<ParameterField<BilinearDamperParameters>> damper_rows() {
  using D = parameters::Fields<BilinearDamperParameters>;
  return {
      D::number("c1", "N·s/m", positive, "damping below the break velocity",
                [](auto& d) -> auto& { return d.c1; }),
      D::number("v0", "m/s", positive, "break (load-off) velocity",
                [](auto& d) -> auto& { return d.v0; }),
      D::number("c2", "N·s/m", positive, "damping above the break velocity",
                [](auto& d) -> auto& { return d.c2; }),
      D::optional_number("series_stiffness", "N/m", non_negative,
                         "series spring of the Maxwell element (0 or absent: none)",
                         [](auto& d) -> auto& { return d.series_stiffness; }),
  };
}

Rows bodies_and_geometry() {
  return parameters::joined<VehicleParameters>({
      parameters::nested<VehicleParameters>(inertia_rows(), "carbody.", "car body ",
                                            [](auto& v) -> auto& { return v.carbody; }),
      {F::number("carbody.cg_height", "m", positive, "car-body CG height above the rail top",
                 [](auto& v) -> auto& { return v.carbody_cg_height; })},
      parameters::nested<VehicleParameters>(inertia_rows(), "bogie.", "bogie frame ",
                                            [](auto& v) -> auto& { return v.bogie; }),
      {F::number("bogie.cg_height", "m", positive, "bogie-frame CG height above the rail top",
                 [](auto& v) -> auto& { return v.bogie_cg_height; }),
       F::optional_flag("bogie.inertia_placeholder",
                        "the bogie inertias are placeholders of the source (docs/model.md §4.1)",
                        [](auto& v) -> auto& { return v.bogie_inertia_placeholder; })},
      parameters::nested<VehicleParameters>(inertia_rows(), "wheelset.", "wheelset ",
                                            [](auto& v) -> auto& { return v.wheelset; }),
      {F::number("wheelset.nominal_radius", "m", positive,
                 "rolling radius r0 at the taping line; also the wheelset centre height",
                 [](auto& v) -> auto& { return v.wheel_radius; }),
       F::number("wheelset.back_to_back", "m", positive, "wheel back-to-back distance",
                 [](auto& v) -> auto& { return v.back_to_back; }),
       F::number("wheelset.taping_line_from_flange_back", "m", non_negative,
                 "taping line's distance from the flange back",
                 [](auto& v) -> auto& { return v.taping_line_from_flange_back; }),
       F::number("geometry.half_wheelbase", "m", positive, "half the bogie's wheelbase",
                 [](auto& v) -> auto& { return v.half_wheelbase; }),
       F::number("geometry.half_bogie_distance", "m", positive,
                 "half the distance between the bogie centres",
                 [](auto& v) -> auto& { return v.half_bogie_distance; })},
  });
}

Rows primary_suspension() {
  return parameters::joined<VehicleParameters>({
      {F::number("primary.spring.kx", "N/m", positive, "primary spring, longitudinal, per axle box",
                 [](auto& v) -> auto& { return v.primary_kx; }),
       F::number("primary.spring.ky", "N/m", positive, "primary spring, lateral, per axle box",
                 [](auto& v) -> auto& { return v.primary_ky; }),
       F::number("primary.spring.kz", "N/m", positive, "primary spring, vertical, per axle box",
                 [](auto& v) -> auto& { return v.primary_kz; }),
       F::number("primary.spring.half_span", "m", positive,
                 "primary springs' lateral distance from the car's centre plane",
                 [](auto& v) -> auto& { return v.primary_half_span; }),
       F::number("primary.rotary_arm.node_distance_from_bogie_centre", "m", non_negative,
                 "rotary-arm node from the bogie centre (documented; lumped at the axle box)",
                 [](auto& v) -> auto& { return v.rotary_arm_node_distance; }),
       F::number("primary.rotary_arm.node_height", "m", non_negative,
                 "rotary-arm node height (documented; lumped at the axle box)",
                 [](auto& v) -> auto& { return v.rotary_arm_node_height; })},
      parameters::nested<VehicleParameters>(
          damper_rows(), "primary.vertical_damper.", "primary vertical damper: ",
          [](auto& v) -> auto& { return v.primary_vertical_damper; }),
      {F::number("primary.vertical_damper.half_span", "m", positive,
                 "primary vertical dampers' lateral distance from the centre plane",
                 [](auto& v) -> auto& { return v.primary_damper_half_span; }),
       F::number("primary.vertical_damper.distance_from_bogie_centre", "m", non_negative,
                 "primary vertical dampers' longitudinal distance from the bogie centre",
                 [](auto& v) -> auto& { return v.primary_damper_distance; })},
  });
}

Rows air_springs() {
  return {
      F::number("secondary.air_spring.kx", "N/m", positive, "air spring, longitudinal, per side",
                [](auto& v) -> auto& { return v.air_spring_kx; }),
      F::number("secondary.air_spring.ky", "N/m", positive, "air spring, lateral, per side",
                [](auto& v) -> auto& { return v.air_spring_ky; }),
      F::number("secondary.air_spring.kz", "N/m", positive, "air spring, vertical, per side",
                [](auto& v) -> auto& { return v.air_spring_kz; }),
      F::number("secondary.air_spring.cz", "N·s/m", non_negative, "air spring, vertical damping",
                [](auto& v) -> auto& { return v.air_spring_cz; }),
      F::number("secondary.air_spring.half_span", "m", positive,
                "air springs' lateral distance from the centre plane",
                [](auto& v) -> auto& { return v.air_spring_half_span; }),
      F::number("secondary.air_spring.lower_height", "m", positive,
                "air spring's bogie end, above the rail top",
                [](auto& v) -> auto& { return v.air_spring_lower_height; }),
      F::number("secondary.air_spring.upper_height", "m", positive,
                "air spring's car-body end, above the rail top",
                [](auto& v) -> auto& { return v.air_spring_upper_height; }),
  };
}

Rows secondary_dampers() {
  return parameters::joined<VehicleParameters>({
      parameters::nested<VehicleParameters>(damper_rows(), "secondary.yaw_damper.",
                                            "yaw damper: ",
                                            [](auto& v) -> auto& { return v.yaw_damper; }),
      {F::number("secondary.yaw_damper.half_span", "m", positive,
                 "yaw dampers' lateral distance from the centre plane",
                 [](auto& v) -> auto& { return v.yaw_damper_half_span; }),
       F::number("secondary.yaw_damper.height", "m", positive, "yaw dampers above the rail top",
                 [](auto& v) -> auto& { return v.yaw_damper_height; })},
      parameters::nested<VehicleParameters>(damper_rows(), "secondary.lateral_damper.",
                                            "lateral damper: ",
                                            [](auto& v) -> auto& { return v.lateral_damper; }),
      {F::number("secondary.lateral_damper.distance_from_bogie_centre", "m", non_negative,
                 "lateral damper's longitudinal distance from the bogie centre",
                 [](auto& v) -> auto& { return v.lateral_damper_distance; }),
       F::number("secondary.lateral_damper.bogie_end_height", "m", positive,
                 "lateral damper's bogie end above the rail top",
                 [](auto& v) -> auto& { return v.lateral_damper_bogie_height; }),
       F::number("secondary.lateral_damper.body_end_height", "m", positive,
                 "lateral damper's car-body end above the rail top",
                 [](auto& v) -> auto& { return v.lateral_damper_body_height; })},
  });
}

// The file gives the table's deflections including the clearance; the force law takes them beyond
// it (force_laws.hpp), so the clearance is read first.
Rows bump_stop_and_rods() {
  return {
      F::number("secondary.bump_stop.height", "m", positive, "lateral bump stop above the rail top",
                [](auto& v) -> auto& { return v.bump_stop_height; }),
      F::number("secondary.bump_stop.clearance", "m", non_negative, "bump stop's free play",
                [](auto& v) -> auto& { return v.bump_stop.clearance; }),
      F::numbers("secondary.bump_stop.total_deflection", "m", positive,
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
      F::numbers("secondary.bump_stop.force", "N", non_negative,
                 "bump stop table: forces at those deflections, increasing",
                 parameters::member<VehicleParameters, std::vector<double>>(
                     [](auto& v) -> auto& { return v.bump_stop.force; })),
      F::number("secondary.traction_rod.stiffness", "N/m", positive,
                "traction rod, longitudinal, body to bogie",
                [](auto& v) -> auto& { return v.traction_rod_stiffness; }),
      F::number("secondary.traction_rod.bogie_end_height", "m", positive,
                "traction rod's bogie end above the rail top",
                [](auto& v) -> auto& { return v.traction_rod_bogie_height; }),
      F::number("secondary.traction_rod.body_end_height", "m", positive,
                "traction rod's car-body end above the rail top",
                [](auto& v) -> auto& { return v.traction_rod_body_height; }),
      F::number("secondary.anti_roll_bar.stiffness", "N·m/rad", non_negative,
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
