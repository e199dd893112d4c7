#include "tools/harness/params/intercar_params.hpp"

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {

coupling::InterCarParameters load_intercar_parameters(const ParamTree& t, const std::string& p) {
  auto num = [&](const std::string& k, Range r) { return t.number(p + "." + k, r); };
  const Range pos = Range::positive(), nonneg = Range::non_negative();
  // Heights of the coupler pivot and the dampers [m above the rail top].
  const Range height_above_rail = Range::between(
      0.0, 4.5, "on a car inside the UIC kinematic gauge, at most about 4.5 m above the rail");
  coupling::InterCarParameters s;
  s.car_centre_spacing = num("geometry.car_centre_spacing", pos);
  s.car_body_length = num("geometry.car_body_length", pos);
  s.coupler.pivot_inset = num("coupler.pivot_inset", nonneg);
  s.coupler.pivot_height = num("coupler.pivot_height", height_above_rail);
  s.coupler.slack = num("coupler.slack", nonneg);
  s.coupler.stiffness_stage1 = num("coupler.stiffness_stage1", pos);
  s.coupler.stage_change = num("coupler.stage_change", pos);
  s.coupler.stiffness_stage2 = num("coupler.stiffness_stage2", pos);
  s.damper.lateral_offset = num("damper.lateral_offset", nonneg);
  s.damper.height = num("damper.height", height_above_rail);
  s.damper.damping_low = num("damper.damping_low", nonneg);
  s.damper.break_velocity = num("damper.break_velocity", pos);
  s.damper.damping_high = num("damper.damping_high", nonneg);
  s.damper.stop_stiffness = num("damper.stop_stiffness", nonneg);
  s.damper.stop_clearance = num("damper.stop_clearance", nonneg);
  s.diaphragm.translational_stiffness = num("diaphragm.translational_stiffness", nonneg);
  s.diaphragm.rotational_stiffness = num("diaphragm.rotational_stiffness", nonneg);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", t.where(p + ".geometry.car_body_length"), e.what()));
  }
  return s;
}

}  // namespace ttdyn::harness
