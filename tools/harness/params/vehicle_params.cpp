#include "tools/harness/params/vehicle_params.hpp"

#include <stdexcept>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

vehicle::BodyInertia body(const ParamTree& t, const std::string& p) {
  vehicle::BodyInertia b;
  b.mass = t.number(p + ".mass", Range::positive());
  b.Ix = t.number(p + ".Ix", Range::positive());
  b.Iy = t.number(p + ".Iy", Range::positive());
  b.Iz = t.number(p + ".Iz", Range::positive());
  return b;
}

vehicle::BilinearDamperParameters damper(const ParamTree& t, const std::string& p) {
  vehicle::BilinearDamperParameters d;
  d.c1 = t.number(p + ".c1", Range::positive());
  d.v0 = t.number(p + ".v0", Range::positive());
  d.c2 = t.number(p + ".c2", Range::positive());
  d.series_stiffness = t.number_or(p + ".series_stiffness", 0.0, Range::non_negative());
  return d;
}

// The three bodies' inertias and heights, the wheelset's dimensions and the wheelbase.
void read_bodies_and_geometry(const ParamTree& t, const std::string& p,
                              vehicle::VehicleParameters& v) {
  v.carbody = body(t, p + "carbody");
  v.carbody_cg_height = t.number(p + "carbody.cg_height", Range::positive());
  v.bogie = body(t, p + "bogie");
  v.bogie_cg_height = t.number(p + "bogie.cg_height", Range::positive());
  v.bogie_inertia_placeholder = t.flag_or(p + "bogie.inertia_placeholder", false);
  v.wheelset = body(t, p + "wheelset");
  v.wheel_radius = t.number(p + "wheelset.nominal_radius", Range::positive());
  v.back_to_back = t.number(p + "wheelset.back_to_back", Range::positive());
  v.taping_line_from_flange_back =
      t.number(p + "wheelset.taping_line_from_flange_back", Range::non_negative());
  v.half_wheelbase = t.number(p + "geometry.half_wheelbase", Range::positive());
  v.half_bogie_distance = t.number(p + "geometry.half_bogie_distance", Range::positive());
}

void read_primary_suspension(const ParamTree& t, const std::string& p,
                             vehicle::VehicleParameters& v) {
  v.primary_kx = t.number(p + "primary.spring.kx", Range::positive());
  v.primary_ky = t.number(p + "primary.spring.ky", Range::positive());
  v.primary_kz = t.number(p + "primary.spring.kz", Range::positive());
  v.primary_half_span = t.number(p + "primary.spring.half_span", Range::positive());
  v.rotary_arm_node_distance =
      t.number(p + "primary.rotary_arm.node_distance_from_bogie_centre", Range::non_negative());
  v.rotary_arm_node_height = t.number(p + "primary.rotary_arm.node_height", Range::non_negative());
  v.primary_vertical_damper = damper(t, p + "primary.vertical_damper");
  v.primary_damper_half_span = t.number(p + "primary.vertical_damper.half_span", Range::positive());
  v.primary_damper_distance =
      t.number(p + "primary.vertical_damper.distance_from_bogie_centre", Range::non_negative());
}

// The air springs and the yaw and lateral dampers.
void read_secondary_springs_and_dampers(const ParamTree& t, const std::string& p,
                                        vehicle::VehicleParameters& v) {
  const std::string as = p + "secondary.air_spring.";
  v.air_spring_kx = t.number(as + "kx", Range::positive());
  v.air_spring_ky = t.number(as + "ky", Range::positive());
  v.air_spring_kz = t.number(as + "kz", Range::positive());
  v.air_spring_cz = t.number(as + "cz", Range::non_negative());
  v.air_spring_half_span = t.number(as + "half_span", Range::positive());
  v.air_spring_lower_height = t.number(as + "lower_height", Range::positive());
  v.air_spring_upper_height = t.number(as + "upper_height", Range::positive());

  v.yaw_damper = damper(t, p + "secondary.yaw_damper");
  v.yaw_damper_half_span = t.number(p + "secondary.yaw_damper.half_span", Range::positive());
  v.yaw_damper_height = t.number(p + "secondary.yaw_damper.height", Range::positive());

  v.lateral_damper = damper(t, p + "secondary.lateral_damper");
  v.lateral_damper_distance =
      t.number(p + "secondary.lateral_damper.distance_from_bogie_centre", Range::non_negative());
  v.lateral_damper_bogie_height =
      t.number(p + "secondary.lateral_damper.bogie_end_height", Range::positive());
  v.lateral_damper_body_height =
      t.number(p + "secondary.lateral_damper.body_end_height", Range::positive());
}

// bs: the bump stop's key prefix ("vehicle.secondary.bump_stop.").
void read_bump_stop(const ParamTree& t, const std::string& bs, vehicle::VehicleParameters& v) {
  v.bump_stop_height = t.number(bs + "height", Range::positive());
  v.bump_stop.clearance = t.number(bs + "clearance", Range::non_negative());
  const auto total = t.numbers(bs + "total_deflection", Range::positive());
  v.bump_stop.force = t.numbers(bs + "force", Range::non_negative());
  if (total.size() != v.bump_stop.force.size())
    throw InputError(t.where(bs + "force") + ": " + bs +
                     "force: needs as many entries as total_deflection");
  // A bump stop stiffens as it closes: the table's deflections and forces both increase strictly
  // (a falling force would be a negative stiffness, a repeated deflection a jump).
  for (std::size_t i = 1; i < total.size(); ++i) {
    if (!(total[i] > total[i - 1]))
      throw InputError(t.where(bs + "total_deflection") + ": entry " + std::to_string(i + 1) +
                       " does not increase (the table must increase strictly)");
    if (!(v.bump_stop.force[i] > v.bump_stop.force[i - 1]))
      throw InputError(t.where(bs + "force") + ": entry " + std::to_string(i + 1) +
                       " does not increase (the force must increase strictly with the deflection)");
  }
  for (double d : total) {
    if (!(d > v.bump_stop.clearance))
      throw InputError(t.where(bs + "total_deflection") + ": " + bs +
                       "total_deflection: every entry must exceed the clearance");
    v.bump_stop.deflection_beyond.push_back(d - v.bump_stop.clearance);
  }
}

}  // namespace

vehicle::VehicleParameters load_vehicle_parameters(const ParamTree& t, const std::string& prefix) {
  const std::string p = prefix.empty() ? "" : prefix + ".";
  vehicle::VehicleParameters v;
  read_bodies_and_geometry(t, p, v);
  read_primary_suspension(t, p, v);
  read_secondary_springs_and_dampers(t, p, v);
  read_bump_stop(t, p + "secondary.bump_stop.", v);
  v.traction_rod_stiffness = t.number(p + "secondary.traction_rod.stiffness", Range::positive());
  v.traction_rod_bogie_height =
      t.number(p + "secondary.traction_rod.bogie_end_height", Range::positive());
  v.traction_rod_body_height =
      t.number(p + "secondary.traction_rod.body_end_height", Range::positive());
  v.anti_roll_stiffness = t.number(p + "secondary.anti_roll_bar.stiffness", Range::non_negative());
  v.maxwell_dampers = t.flag_or(p + "options.maxwell_dampers", true);

  try {
    v.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(t.where(p + "carbody.mass") + ": vehicle: " + e.what());
  }
  return v;
}

vehicle::VehicleParameters load_vehicle_parameters_file(const std::string& path) {
  const ParamTree tree = ParamTree::from_file(path, "vehicle");
  auto v = load_vehicle_parameters(tree, "vehicle");
  tree.require_all_used();
  return v;
}

}  // namespace ttdyn::harness
