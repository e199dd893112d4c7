#include "model/track/track_parameter_fields.hpp"

namespace ttdyn::track {
namespace {

using parameters::ParameterField;
using parameters::kNonNegative;
using parameters::kPositive;
using parameters::ValidRange;
using F = parameters::Fields<TrackParameters>;
using Rows = std::vector<ParameterField<TrackParameters>>;

Rows rail_rows() {
  // Timoshenko's shear coefficient is the shear area over the area: <= 1 by definition, about 0.4
  // for rail sections; 0.05 leaves room for any solid section.
  const ValidRange kappa =
      ValidRange::between(0.05, 1.0, "shear area over area: at most 1, about 0.4 for a rail");
  const ValidRange cant = ValidRange::between(
      0.0, 0.2, "m over the 1.5 m gauge base; EN 13803 limits cant to about 0.18–0.20 m");
  return {
      F::number("rail.E", "Pa", kPositive, "rail's Young's modulus",
                [](auto& p) -> auto& { return p.rail.E; }),
      F::number("rail.G", "Pa", kPositive, "rail's shear modulus",
                [](auto& p) -> auto& { return p.rail.G; }),
      F::number("rail.rho", "kg/m³", kPositive, "rail's density",
                [](auto& p) -> auto& { return p.rail.rho; }),
      F::number("rail.A", "m²", kPositive, "rail's cross-section area",
                [](auto& p) -> auto& { return p.rail.A; }),
      F::number("rail.I_vertical", "m⁴", kPositive, "second moment for vertical bending (I_y)",
                [](auto& p) -> auto& { return p.rail.I_vertical; }),
      F::number("rail.I_lateral", "m⁴", kPositive, "second moment for lateral bending (I_z)",
                [](auto& p) -> auto& { return p.rail.I_lateral; }),
      F::number("rail.I_polar", "m⁴", kPositive,
                "polar moment of area (roll inertia per metre / rho)",
                [](auto& p) -> auto& { return p.rail.I_polar; }),
      F::number("rail.K_torsion", "m⁴", kPositive, "St-Venant torsion constant K_r",
                [](auto& p) -> auto& { return p.rail.K_torsion; }),
      F::number("rail.kappa_vertical", "1", kappa, "shear coefficient, vertical bending",
                [](auto& p) -> auto& { return p.rail.kappa_vertical; }),
      F::number("rail.kappa_lateral", "1", kappa, "shear coefficient, lateral bending",
                [](auto& p) -> auto& { return p.rail.kappa_lateral; }),
      F::number("rail.cant", "1", cant, "rail inclination (tan of the cant angle)",
                [](auto& p) -> auto& { return p.rail.cant; }),
      F::number("rail.torsion_centre_to_top", "m", kPositive, "torsion centre below the rail top",
                [](auto& p) -> auto& { return p.rail.torsion_centre_to_top; }),
  };
}

Rows fastener_rows() {
  return {
      F::number("fastener.K_vertical", "N/m", kPositive,
                "pad's total vertical stiffness (two springs of K/2)",
                [](auto& p) -> auto& { return p.fastener.K_vertical; }),
      F::number("fastener.C_vertical", "N·s/m", kNonNegative, "pad's total vertical damping",
                [](auto& p) -> auto& { return p.fastener.C_vertical; }),
      F::number("fastener.K_lateral", "N/m", kPositive, "pad's lateral stiffness",
                [](auto& p) -> auto& { return p.fastener.K_lateral; }),
      F::number("fastener.C_lateral", "N·s/m", kNonNegative, "pad's lateral damping",
                [](auto& p) -> auto& { return p.fastener.C_lateral; }),
      F::number("fastener.pad_half_spacing", "m", kPositive,
                "vertical springs' lateral offset from the rail centre line",
                [](auto& p) -> auto& { return p.fastener.pad_half_spacing; }),
      F::number("fastener.lateral_lever", "m", kNonNegative,
                "lateral force's distance below the torsion centre",
                [](auto& p) -> auto& { return p.fastener.lateral_lever; }),
  };
}

Rows sleeper_rows() {
  return {
      F::number("sleeper.mass", "kg", kPositive, "sleeper's total mass M_s",
                [](auto& p) -> auto& { return p.sleeper.mass; }),
      F::number("sleeper.length", "m", kPositive, "sleeper's length l_s",
                [](auto& p) -> auto& { return p.sleeper.length; }),
      F::number("sleeper.spacing", "m", kPositive, "sleeper spacing d",
                [](auto& p) -> auto& { return p.sleeper.spacing; }),
      F::number("sleeper.E", "Pa", kPositive, "sleeper's Young's modulus E_s",
                [](auto& p) -> auto& { return p.sleeper.E; }),
      F::number("sleeper.I", "m⁴", kPositive, "sleeper's second moment I_s",
                [](auto& p) -> auto& { return p.sleeper.I; }),
      F::number("sleeper.mass_per_length", "kg/m", kPositive,
                "sleeper's mass per length μ_s (μ_s·l_s = M_s)",
                [](auto& p) -> auto& { return p.sleeper.mass_per_length; }),
      F::number("sleeper.rail_seat_offset", "m", kPositive,
                "rail seats' distance from the sleeper centre",
                [](auto& p) -> auto& { return p.sleeper.rail_seat_offset; }),
      F::number("sleeper.K_lateral_ballast", "N/m", kPositive, "ballast's lateral stiffness K_by",
                [](auto& p) -> auto& { return p.sleeper.K_lateral_ballast; }),
      F::number("sleeper.C_lateral_ballast", "N·s/m", kNonNegative,
                "ballast's lateral damping C_by",
                [](auto& p) -> auto& { return p.sleeper.C_lateral_ballast; }),
  };
}

// Paper Eqs. (19)–(20): two blocks per sleeper.
Rows ballast_rows() {
  return {
      F::number("ballast.block_mass", "kg", kPositive, "ballast block's mass M_bs",
                [](auto& p) -> auto& { return p.ballast.block_mass; }),
      F::number("ballast.K_sleeper", "N/m", kPositive, "sleeper–ballast stiffness, per block",
                [](auto& p) -> auto& { return p.ballast.K_sleeper; }),
      F::number("ballast.C_sleeper", "N·s/m", kNonNegative, "sleeper–ballast damping, per block",
                [](auto& p) -> auto& { return p.ballast.C_sleeper; }),
      F::number("ballast.K_shear", "N/m", kNonNegative,
                "shear coupling to each neighbouring block, stiffness K_w",
                [](auto& p) -> auto& { return p.ballast.K_shear; }),
      F::number("ballast.C_shear", "N·s/m", kNonNegative,
                "shear coupling to each neighbouring block, damping C_w",
                [](auto& p) -> auto& { return p.ballast.C_shear; }),
      F::number("ballast.K_subgrade", "N/m", kPositive, "subgrade stiffness, per block",
                [](auto& p) -> auto& { return p.ballast.K_subgrade; }),
      F::number("ballast.C_subgrade", "N·s/m", kNonNegative, "subgrade damping, per block",
                [](auto& p) -> auto& { return p.ballast.C_subgrade; }),
  };
}

}  // namespace

const std::vector<ParameterField<TrackParameters>>& track_parameter_fields() {
  static const Rows rows =
      parameters::joined<TrackParameters>({rail_rows(), fastener_rows(), sleeper_rows(),
                                           ballast_rows()});
  return rows;
}

}  // namespace ttdyn::track
