#include "model/coupling/intercar_parameters.hpp"

#include <string>

#include "model/coupling/intercar_parameter_fields.hpp"
#include "model/parameters/check_fields.hpp"

namespace ttdyn::coupling {

void InterCarParameters::validate() const {
  parameters::check_fields(*this, intercar_parameter_fields(), "intercar");
  auto fail = [](const char* key, const std::string& detail) {
    throw parameters::ParameterError("intercar", key, detail);
  };
  const auto metres = [](double v) { return parameters::shortest_text(v) + " m"; };
  if (!(car_centre_spacing > car_body_length))
    fail("geometry.car_centre_spacing", "must exceed geometry.car_body_length = " +
                                            metres(car_body_length) + " (a gap between bodies)");
  if (!(2.0 * coupler.pivot_inset < car_body_length))
    fail("coupler.pivot_inset",
         "must be within half a car body (< " + metres(0.5 * car_body_length) + ")");
  if (!(coupler.stage_change > coupler.slack))
    fail("coupler.stage_change", "must exceed coupler.slack = " + metres(coupler.slack));
}

}  // namespace ttdyn::coupling
