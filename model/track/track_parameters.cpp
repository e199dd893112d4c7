#include "model/track/track_parameters.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ttdyn::track {
namespace {

void require_positive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("track.") + field + ": must be a finite value > 0, got " +
                                std::to_string(v));
}
void require_non_negative(double v, const char* field) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("track.") + field +
                                ": must be a finite value >= 0, got " + std::to_string(v));
}

}  // namespace

void TrackParameters::validate() const {
  require_positive(rail.E, "rail.E");
  require_positive(rail.G, "rail.G");
  require_positive(rail.rho, "rail.rho");
  require_positive(rail.A, "rail.A");
  require_positive(rail.I_vertical, "rail.I_vertical");
  require_positive(rail.I_lateral, "rail.I_lateral");
  require_positive(rail.I_polar, "rail.I_polar");
  require_positive(rail.K_torsion, "rail.K_torsion");
  require_positive(rail.kappa_vertical, "rail.kappa_vertical");
  require_positive(rail.kappa_lateral, "rail.kappa_lateral");
  require_non_negative(rail.cant, "rail.cant");
  require_positive(rail.torsion_centre_to_top, "rail.torsion_centre_to_top");

  require_positive(fastener.K_vertical, "fastener.K_vertical");
  require_non_negative(fastener.C_vertical, "fastener.C_vertical");
  require_positive(fastener.K_lateral, "fastener.K_lateral");
  require_non_negative(fastener.C_lateral, "fastener.C_lateral");
  require_positive(fastener.pad_half_spacing, "fastener.pad_half_spacing");
  require_non_negative(fastener.lateral_lever, "fastener.lateral_lever");

  require_positive(sleeper.mass, "sleeper.mass");
  require_positive(sleeper.length, "sleeper.length");
  require_positive(sleeper.spacing, "sleeper.spacing");
  require_positive(sleeper.E, "sleeper.E");
  require_positive(sleeper.I, "sleeper.I");
  require_positive(sleeper.mass_per_length, "sleeper.mass_per_length");
  require_positive(sleeper.rail_seat_offset, "sleeper.rail_seat_offset");
  require_positive(sleeper.K_lateral_ballast, "sleeper.K_lateral_ballast");
  require_non_negative(sleeper.C_lateral_ballast, "sleeper.C_lateral_ballast");
  // The modes are normalized with the total mass (docs/model.md §6, errata Eq. (17)) and the elastic
  // stiffness uses μ_s: both describe the same uniform beam only when μ_s·l_s = M_s.
  if (std::abs(sleeper.mass_per_length * sleeper.length - sleeper.mass) > 1e-3 * sleeper.mass)
    throw std::invalid_argument(
        "track.sleeper.mass_per_length: mass_per_length*length must equal sleeper.mass (within "
        "0.1 %) for mass-normalized uniform-beam modes");
  if (sleeper.rail_seat_offset >= 0.5 * sleeper.length)
    throw std::invalid_argument("track.sleeper.rail_seat_offset: rail seats must lie on the sleeper");

  require_positive(ballast.block_mass, "ballast.block_mass");
  require_positive(ballast.K_sleeper, "ballast.K_sleeper");
  require_non_negative(ballast.C_sleeper, "ballast.C_sleeper");
  require_non_negative(ballast.K_shear, "ballast.K_shear");
  require_non_negative(ballast.C_shear, "ballast.C_shear");
  require_positive(ballast.K_subgrade, "ballast.K_subgrade");
  require_non_negative(ballast.C_subgrade, "ballast.C_subgrade");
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
