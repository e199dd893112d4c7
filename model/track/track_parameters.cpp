#include "model/track/track_parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/parameters/check_fields.hpp"
#include "model/track/track_parameter_fields.hpp"

namespace ttdyn::track {
namespace {

void require_positive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("track.") + field + ": must be a finite value > 0, got " +
                                std::to_string(v));
}

}  // namespace

void TrackParameters::validate() const {
  parameters::check_fields(*this, track_parameter_fields(), "track");
  // The modes are normalized with the total mass (docs/model.md §6, errata Eq. (17)) and the elastic
  // stiffness uses μ_s: both describe the same uniform beam only when μ_s·l_s = M_s.
  if (std::abs(sleeper.mass_per_length * sleeper.length - sleeper.mass) > 1e-3 * sleeper.mass)
    throw parameters::ParameterError(
        "track", "sleeper.mass_per_length",
        "mass_per_length*length must equal sleeper.mass (within 0.1 %) for mass-normalized "
        "uniform-beam modes");
  if (sleeper.rail_seat_offset >= 0.5 * sleeper.length)
    throw parameters::ParameterError("track", "sleeper.rail_seat_offset",
                                     "rail seats must lie on the sleeper");
}

int TrackDiscretization::sleeper_count(const TrackParameters& p) const {
  return static_cast<int>(std::lround(window_length / p.sleeper.spacing));
}

void TrackDiscretization::validate(const TrackParameters& p) const {
  require_positive(window_length, "window_length");
  const double n = window_length / p.sleeper.spacing;
  // The moving-support window must hold a whole number of spacings so the sleepers stay uniformly
  // spaced with one common offset (docs/model.md §6).
  if (std::abs(n - std::round(n)) > 1e-9 * n || std::lround(n) < 4)
    throw std::invalid_argument(
        "track.window_length: must be a whole number (>= 4) of sleeper spacings, got " +
        std::to_string(window_length) + " m for spacing " + std::to_string(p.sleeper.spacing) + " m");
  if (modes_lateral < 1) throw std::invalid_argument("track.modes_lateral: must be >= 1");
  if (modes_vertical < 1) throw std::invalid_argument("track.modes_vertical: must be >= 1");
  if (modes_torsion < 1) throw std::invalid_argument("track.modes_torsion: must be >= 1");
  if (sleeper_modes < 2)
    throw std::invalid_argument("track.sleeper_modes: must be >= 2 (rigid heave and roll)");
  if (sleeper_modes > 22)
    throw std::invalid_argument("track.sleeper_modes: at most 22 (20 elastic modes) supported");
}

}  // namespace ttdyn::track
