#include "model/coupling/intercar_parameters.hpp"

#include "model/coupling/intercar_parameter_fields.hpp"
#include "model/parameters/check_fields.hpp"

namespace ttdyn::coupling {

void InterCarParameters::validate() const {
  parameters::check_fields(*this, intercar_parameter_fields(), "intercar");
  auto require = [](bool ok, const char* key, const char* detail) {
    if (!ok) throw parameters::ParameterError("intercar", key, detail);
  };
  require(car_centre_spacing > car_body_length, "geometry.car_centre_spacing",
          "must exceed geometry.car_body_length (a gap between bodies)");
  require(2.0 * coupler.pivot_inset < car_body_length, "coupler.pivot_inset",
          "must be within half a car body");
  require(coupler.stage_change > coupler.slack, "coupler.stage_change",
          "must exceed coupler.slack");
}

}  // namespace ttdyn::coupling
