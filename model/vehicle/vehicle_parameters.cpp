#include "model/vehicle/vehicle_parameters.hpp"

#include <cmath>
#include <string>

#include "model/parameters/check_fields.hpp"
#include "model/vehicle/vehicle_parameter_fields.hpp"

namespace ttdyn::vehicle {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& detail) {
  throw parameters::ParameterError("vehicle", key, detail);
}

// A bump stop stiffens as it closes: the table's deflections and forces both increase strictly (a
// falling force would be a negative stiffness, a repeated deflection a jump), and every deflection
// lies beyond the clearance.
void check_bump_stop_table(const BumpStopParameters& b) {
  const std::string key = "secondary.bump_stop.";
  const auto& beyond = b.deflection_beyond;
  if (beyond.empty()) fail(key + "total_deflection", "needs at least one entry");
  if (beyond.size() != b.force.size())
    fail(key + "force", "needs as many entries as total_deflection");
  for (std::size_t i = 1; i < beyond.size(); ++i) {
    if (!(beyond[i] > beyond[i - 1]))
      fail(key + "total_deflection", "entry " + std::to_string(i + 1) +
                                         " does not increase (the table must increase strictly)");
    if (!(b.force[i] > b.force[i - 1]))
      fail(key + "force", "entry " + std::to_string(i + 1) +
                              " does not increase (the force must increase strictly with the "
                              "deflection)");
  }
  for (double d : beyond)
    if (!(d > 0.0)) fail(key + "total_deflection", "every entry must exceed the clearance");
}

}  // namespace

void VehicleParameters::validate() const {
  parameters::check_fields(*this, vehicle_parameter_fields(), "vehicle");
  if (half_bogie_distance <= half_wheelbase)
    fail("geometry.half_bogie_distance",
         "must exceed geometry.half_wheelbase = " + parameters::shortest_text(half_wheelbase) + " m");
  if (air_spring_upper_height <= air_spring_lower_height)
    fail("secondary.air_spring.upper_height",
         "must exceed secondary.air_spring.lower_height = " +
             parameters::shortest_text(air_spring_lower_height) + " m");
  check_bump_stop_table(bump_stop);
  // Not a key of the set: the model's constant, which a library user may change.
  if (!(gravity > 0.0) || !std::isfinite(gravity)) fail("gravity", "must be a finite value > 0");
}

}  // namespace ttdyn::vehicle
