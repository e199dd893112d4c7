#pragma once
// Typed parameters of one car (docs/model.md §4.1; set `crh380a` in reference/data/params/). SI units.
// Heights are above the top of rail; "half span" is the lateral distance of an element from the
// car's centre plane; longitudinal distances of bogie-mounted elements are from the bogie centre.
#include <vector>

namespace ttdyn::vehicle {

struct BodyInertia {
  double mass = 0.0;  // kg
  double Ix = 0.0, Iy = 0.0, Iz = 0.0;  // kg·m² about the CG (roll, pitch, yaw)
};

// Bilinear damper law, paper Eqs. (4), (6), (7): F = C1·v for |v| < V0, else
// sign(v)·[C1·V0 + C2·(|v| − V0)]. series_stiffness > 0 makes it a Maxwell element.
struct BilinearDamperParameters {
  double c1 = 0.0;  // N·s/m below the break velocity
  double v0 = 0.0;  // m/s, break ("load-off") velocity
  double c2 = 0.0;  // N·s/m above it
  double series_stiffness = 0.0;  // N/m; 0 = no series spring
};

struct BumpStopParameters {
  double clearance = 0.0;  // m, free play δ
  // Force–deflection table beyond the clearance: deflection_beyond[i] = |Δ| − δ (m, increasing,
  // > 0), force[i] (N, ≥ 0). Through (0, 0); extrapolated with the last segment's slope.
  std::vector<double> deflection_beyond, force;
};

struct VehicleParameters {
  BodyInertia carbody, bogie, wheelset;
  double carbody_cg_height = 0.0;  // m above rail top
  double bogie_cg_height = 0.0;
  bool bogie_inertia_placeholder = false;  // flagged in the source (docs/model.md §4.1)
  double wheel_radius = 0.0;  // r0; also the wheelset centre height
  double back_to_back = 0.0;  // m
  double taping_line_from_flange_back = 0.0;  // m
  double half_wheelbase = 0.0;
  double half_bogie_distance = 0.0;

  // Primary suspension, per axle box.
  double primary_kx = 0.0, primary_ky = 0.0, primary_kz = 0.0, primary_half_span = 0.0;
  double rotary_arm_node_distance = 0.0, rotary_arm_node_height = 0.0;  // documented, lumped
  BilinearDamperParameters primary_vertical_damper;
  double primary_damper_half_span = 0.0, primary_damper_distance = 0.0;

  // Secondary suspension.
  double air_spring_kx = 0.0, air_spring_ky = 0.0, air_spring_kz = 0.0, air_spring_cz = 0.0;
  double air_spring_half_span = 0.0, air_spring_lower_height = 0.0, air_spring_upper_height = 0.0;
  BilinearDamperParameters yaw_damper;
  double yaw_damper_half_span = 0.0, yaw_damper_height = 0.0;
  BilinearDamperParameters lateral_damper;
  double lateral_damper_distance = 0.0, lateral_damper_bogie_height = 0.0,
         lateral_damper_body_height = 0.0;
  BumpStopParameters bump_stop;
  double bump_stop_height = 0.0;
  double traction_rod_stiffness = 0.0, traction_rod_bogie_height = 0.0,
         traction_rod_body_height = 0.0;
  double anti_roll_stiffness = 0.0;  // N·m/rad
  bool maxwell_dampers = true;  // use series_stiffness where given (docs/model.md §4)

  double gravity = 9.81;  // m/s²

  // Half the distance between the rolling circles: b0 = (back_to_back + 2·taping)/2.
  double contact_half_distance() const {
    return 0.5 * back_to_back + taping_line_from_flange_back;
  }
  double total_mass() const { return carbody.mass + 2.0 * bogie.mass + 4.0 * wheelset.mass; }
  // Static wheel load of the symmetric car, P0 = (Mc + 2Mb + 4Mw)·g/8.
  double static_wheel_load() const { return total_mass() * gravity / 8.0; }

  // Checks every row of vehicle_parameter_fields() and the cross-field conditions; throws
  // parameters::ParameterError carrying the key of the first bad field.
  void validate() const;
};

}  // namespace ttdyn::vehicle
