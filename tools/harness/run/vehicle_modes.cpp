#include "tools/harness/run/vehicle_modes.hpp"

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/run/vehicle_case.hpp"

namespace ttdyn::harness {

VehicleModesReport vehicle_modes(const LoadedCase& c, double min_hz, double max_hz) {
  if (c.kind != "vehicle")
    throw InputError(fmt::format("{}: vehicle modes need a case of kind vehicle, not '{}'",
                                 c.tree.where("case.kind"), c.kind));
  auto s = build_vehicle_model(c);
  if (s->config.track_option != track::TrackOption::rigid)
    throw InputError(fmt::format("{}: vehicle modes are those of the train on rigid track "
                                 "(track.model = rigid)", c.tree.where("track.model")));
  const system::CoupledStaticResult st = solve_static(*s, c);
  VehicleModesReport r;
  r.cars = s->config.cars;
  r.speed = s->config.speed;
  r.modes = system::train_modes(*s->system, st.x, min_hz, max_hz);
  return r;
}

}  // namespace ttdyn::harness
