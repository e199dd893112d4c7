#include "tools/harness/params/track_params.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {

track::TrackParameters load_track_parameters(const ParamTree& tree, const std::string& prefix) {
  track::TrackParameters p;
  auto key = [&](const char* k) { return prefix + "." + k; };
  const Range pos = Range::positive(), nonneg = Range::non_negative();
  // Timoshenko's shear coefficient is the shear area over the area: ≤ 1 by definition, ≈ 0.4 for
  // rail sections; 0.05 leaves room for any solid section.
  constexpr const char* kKappaWhy = "shear area over area: at most 1, about 0.4 for a rail";
  constexpr const char* kCantWhy =
      "m over the 1.5 m gauge base; EN 13803 limits cant to about 0.18–0.20 m";
  auto& r = p.rail;
  r.E = tree.number(key("rail.E"), pos);
  r.G = tree.number(key("rail.G"), pos);
  r.rho = tree.number(key("rail.rho"), pos);
  r.A = tree.number(key("rail.A"), pos);
  r.I_vertical = tree.number(key("rail.I_vertical"), pos);
  r.I_lateral = tree.number(key("rail.I_lateral"), pos);
  r.I_polar = tree.number(key("rail.I_polar"), pos);
  r.K_torsion = tree.number(key("rail.K_torsion"), pos);
  r.kappa_vertical = tree.number(key("rail.kappa_vertical"), Range::between(0.05, 1.0, kKappaWhy));
  r.kappa_lateral = tree.number(key("rail.kappa_lateral"), Range::between(0.05, 1.0, kKappaWhy));
  r.cant = tree.number(key("rail.cant"), Range::between(0.0, 0.2, kCantWhy));
  r.torsion_centre_to_top = tree.number(key("rail.torsion_centre_to_top"), pos);
  auto& f = p.fastener;
  f.K_vertical = tree.number(key("fastener.K_vertical"), pos);
  f.C_vertical = tree.number(key("fastener.C_vertical"), nonneg);
  f.K_lateral = tree.number(key("fastener.K_lateral"), pos);
  f.C_lateral = tree.number(key("fastener.C_lateral"), nonneg);
  f.pad_half_spacing = tree.number(key("fastener.pad_half_spacing"), pos);
  f.lateral_lever = tree.number(key("fastener.lateral_lever"), nonneg);
  auto& s = p.sleeper;
  s.mass = tree.number(key("sleeper.mass"), pos);
  s.length = tree.number(key("sleeper.length"), pos);
  s.spacing = tree.number(key("sleeper.spacing"), pos);
  s.E = tree.number(key("sleeper.E"), pos);
  s.I = tree.number(key("sleeper.I"), pos);
  s.mass_per_length = tree.number(key("sleeper.mass_per_length"), pos);
  s.rail_seat_offset = tree.number(key("sleeper.rail_seat_offset"), pos);
  s.K_lateral_ballast = tree.number(key("sleeper.K_lateral_ballast"), pos);
  s.C_lateral_ballast = tree.number(key("sleeper.C_lateral_ballast"), nonneg);
  auto& b = p.ballast;
  b.block_mass = tree.number(key("ballast.block_mass"), pos);
  b.K_sleeper = tree.number(key("ballast.K_sleeper"), pos);
  b.C_sleeper = tree.number(key("ballast.C_sleeper"), nonneg);
  b.K_shear = tree.number(key("ballast.K_shear"), nonneg);
  b.C_shear = tree.number(key("ballast.C_shear"), nonneg);
  b.K_subgrade = tree.number(key("ballast.K_subgrade"), pos);
  b.C_subgrade = tree.number(key("ballast.C_subgrade"), nonneg);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    // validate() names the field as "track.<section>.<name>: …": point at the key in the file.
    const std::string msg = e.what();
    const auto colon = msg.find(':');
    const std::string field = msg.substr(0, colon);
    const std::string k = prefix + field.substr(std::string("track").size());
    throw InputError(fmt::format("{}:{}", tree.where(k), msg.substr(colon + 1)));
  }
  return p;
}

std::string track_parameter_set_path(const std::string& name) {
  return reference_data_dir() + "/params/" + name + ".toml";
}

}  // namespace ttdyn::harness
