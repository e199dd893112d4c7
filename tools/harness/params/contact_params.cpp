#include "tools/harness/params/contact_params.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/profiles/profile_reader.hpp"

namespace ttdyn::harness {

contact::ContactParameters load_contact_parameters(const ParamTree& t, const std::string& p) {
  auto key = [&](const std::string& k) { return p + "." + k; };
  auto num = [&](const std::string& k, Range r) { return t.number(key(k), r); };
  const Range pos = Range::positive();
  contact::ContactParameters s;
  s.wheel_profile = t.text(key("profiles.wheel"));
  s.rail_profile = t.text(key("profiles.rail"));
  constexpr const char* kInclinationWhy = "rail cants are 1:20 (0.05 rad) or 1:40 (0.025 rad)";
  constexpr const char* kSpacingWhy =
      "m; above 1 mm the coarse pass can step over a narrow contact region, below 0.1 µm round-off";
  const double cant_in_file =
      num("profiles.rail_inclination_in_file", Range::between(-0.1, 0.1, kInclinationWhy));

  s.mounting.flange_back_distance = num("mounting.flange_back_distance", Range::between(1.0, 1.6,
      "metre-gauge to Iberian-gauge wheelsets (≈ 0.93–1.59 m)"));
  s.mounting.flange_back_position = num("mounting.flange_back_position", Range::between(-0.2, 0.2,
      "an offset of the profile file's own origin; beyond ±0.2 m it is not a wheel of this "
      "size"));
  s.mounting.nominal_radius = num("mounting.nominal_radius", Range::between(0.2, 0.8,
      "railway wheel radii: light-rail 0.3 m to locomotive 0.625 m"));
  s.mounting.gauge = num("mounting.gauge", Range::between(1.0, 1.7,
      "metre gauge to Iberian gauge 1.668 m"));
  s.mounting.gauge_height = num("mounting.gauge_height", Range::between(0.0, 0.05,
      "gauge measured 14 mm (EN 13848-1) or 5/8 in below the rail top; 50 mm is below the rail "
      "head"));
  s.mounting.rail_inclination =
      num("mounting.rail_inclination", Range::between(-0.1, 0.1, kInclinationWhy)) - cant_in_file;
  s.mounting.torsion_centre_depth = num("mounting.torsion_centre_depth", pos);

  s.material.youngs_modulus = num("material.E", pos);
  s.material.poisson_ratio = num("material.nu", Range::between(0.25, 0.5,
      "steels 0.27–0.30; 0.5 is the incompressible limit, and Kalker's table spans 0.25–0.5"));
  s.material.shear_modulus = num("material.G_m", pos);
  s.material.friction = num("material.friction", Range::between(0.0, 2.0,
      "measured wheel–rail adhesion 0.05–0.6; above 2 no dry metal pair"));
  const std::string model =
      t.text(key("material.normal_model"), {"hertz", "zhai-conical", "zhai-worn", "kik-piotrowski"});
  s.material.normal_model = model == "hertz"            ? contact::NormalModel::hertz
                            : model == "zhai-conical"   ? contact::NormalModel::zhai_conical
                            : model == "zhai-worn"      ? contact::NormalModel::zhai_worn
                                                        : contact::NormalModel::kik_piotrowski;
  // Read (and range-checked) whatever the normal model, so that a case or `--set` can switch to
  // kik-piotrowski with the set's values; the other models do not use them.
  // ε: Piotrowski & Kik (2008) bound it by the Hertzian limit (0.5 matches a circle's area;
  // their 0.55 is a compromise over ellipse ratios), so (0, 1] is the meaningful range.
  s.material.virtual_penetration = num("material.virtual_penetration", Range::between(0.3, 1.0,
      "Piotrowski & Kik: 0.5 matches a circle's area, 1 is the rigid overlap; below 0.3 the "
      "area is far under Hertz's"));
  s.material.region_strips =
      static_cast<std::size_t>(t.integer(key("material.region_strips"), Range::between(8, 128,
          "fewer than 8 do not resolve a patch; the evaluation keeps at most 128 on the stack "
          "(wheel_rail_pair.cpp)")));
  s.material.min_creep_speed = num("material.min_creep_speed", pos);
  s.material.min_curvature_ratio = num("material.min_curvature_ratio", Range::between(0.0, 1.0,
      "a fraction of A: the clamp acts only on conformal (B < A) patches"));

  s.search.wheel_sample_spacing =
      num("search.wheel_sample_spacing", Range::between(1e-7, 1e-3, kSpacingWhy));
  s.search.rail_sample_spacing =
      num("search.rail_sample_spacing", Range::between(1e-7, 1e-3, kSpacingWhy));

  // G_m is an input of its own (docs/model.md §7.2) but must be the shear modulus of E and ν.
  const double g_from_e = s.material.youngs_modulus / (2.0 * (1.0 + s.material.poisson_ratio));
  if (std::abs(s.material.shear_modulus / g_from_e - 1.0) > 0.02)
    throw InputError(fmt::format("{}: {}: G_m = {} Pa differs from E/(2(1+nu)) = {} Pa by more "
                                 "than 2 %",
                                 t.where(key("material.G_m")), key("material.G_m"),
                                 s.material.shear_modulus, g_from_e));
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", t.where(key("mounting.gauge")), e.what()));
  }
  return s;
}

ContactProfiles load_contact_profiles(const contact::ContactParameters& p,
                                      const std::string& profile_dir) {
  auto resolve = [&](const std::string& name) {
    const std::filesystem::path path(name);
    return path.is_absolute() ? name : (std::filesystem::path(profile_dir) / path).string();
  };
  return {load_profile(resolve(p.wheel_profile)), load_profile(resolve(p.rail_profile))};
}

}  // namespace ttdyn::harness
