#include "model/contact/contact_parameter_fields.hpp"

namespace ttdyn::contact {
namespace {

using parameters::FieldAccess;
using parameters::ParameterField;
using parameters::ValidRange;

constexpr const char* kInclinationWhy = "rail cants are 1:20 (0.05 rad) or 1:40 (0.025 rad)";

std::vector<ParameterField<Mounting>> mounting_rows() {
  using F = parameters::Fields<Mounting>;
  return {
      F::number("flange_back_distance", "m", ValidRange::between(1.0, 1.6,
                "metre-gauge to Iberian-gauge wheelsets (≈ 0.93–1.59 m)"),
                "distance between the wheelset's two flange backs",
                [](auto& m) -> auto& { return m.flange_back_distance; }),
      F::number("flange_back_position", "m", ValidRange::between(-0.2, 0.2,
                "an offset of the profile file's own origin; beyond ±0.2 m it is not a wheel of "
                "this size"),
                "flange back's y in the wheel profile's frame",
                [](auto& m) -> auto& { return m.flange_back_position; }),
      F::number("nominal_radius", "m", ValidRange::between(0.2, 0.8,
                "railway wheel radii: light-rail 0.3 m to locomotive 0.625 m"),
                "wheel radius at the profile's z = 0 (the taping line)",
                [](auto& m) -> auto& { return m.nominal_radius; }),
      F::number("gauge", "m", ValidRange::between(1.0, 1.7, "metre gauge to Iberian gauge 1.668 m"),
                "track gauge, between the gauge faces",
                [](auto& m) -> auto& { return m.gauge; }),
      F::number("gauge_height", "m", ValidRange::above_up_to(0.0, 0.05,
                "gauge measured 14 mm (EN 13848-1) or 5/8 in below the rail top; 50 mm is below "
                "the rail head"),
                "depth below the rail top where the gauge is measured",
                [](auto& m) -> auto& { return m.gauge_height; }),
      F::number("rail_inclination", "rad", ValidRange::between(-0.1, 0.1, kInclinationWhy),
                "rail's inclination toward the track centre",
                [](auto& m) -> auto& { return m.rail_inclination; }),
      F::number("torsion_centre_depth", "m", ValidRange::positive(),
                "rail's torsion centre below its top",
                [](auto& m) -> auto& { return m.torsion_centre_depth; }),
  };
}

// The names of NormalModel, in its order (wheel_rail_pair.hpp).
const std::vector<std::string>& normal_model_names() {
  static const std::vector<std::string> names = {"hertz", "zhai-conical", "zhai-worn",
                                                 "kik-piotrowski"};
  return names;
}

FieldAccess<ContactMaterial, std::string> normal_model_by_name() {
  return {[](const ContactMaterial& m) {
            return normal_model_names().at(static_cast<std::size_t>(m.normal_model));
          },
          [](ContactMaterial& m, std::string name) {
            const auto& names = normal_model_names();
            for (std::size_t i = 0; i < names.size(); ++i)
              if (names[i] == name) m.normal_model = static_cast<NormalModel>(i);
          }};
}

std::vector<ParameterField<ContactMaterial>> material_rows() {
  using F = parameters::Fields<ContactMaterial>;
  return {
      F::number("E", "Pa", ValidRange::positive(), "Young's modulus of wheel and rail steel",
                [](auto& m) -> auto& { return m.youngs_modulus; }),
      F::number("nu", "1", ValidRange::between(0.25, 0.5,
                "steels 0.27–0.30; 0.5 is the incompressible limit, and Kalker's table spans "
                "0.25–0.5"),
                "Poisson's ratio", [](auto& m) -> auto& { return m.poisson_ratio; }),
      F::number("G_m", "Pa", ValidRange::positive(), "shear modulus for Kalker's coefficients",
                [](auto& m) -> auto& { return m.shear_modulus; }),
      F::number("friction", "1", ValidRange::above_up_to(0.0, 2.0,
                "measured wheel–rail adhesion 0.05–0.6; above 2 no dry metal pair"),
                "friction coefficient μ", [](auto& m) -> auto& { return m.friction; }),
      F::choice("normal_model", "normal contact model (docs/model.md §7.2)", normal_model_names(),
                normal_model_by_name()),
      // Read (and checked) whatever the normal model, so that a case or `--set` can switch to
      // kik-piotrowski with the set's values; the other models do not use them. Piotrowski & Kik
      // (2008) bound ε by the Hertzian limit.
      F::number("virtual_penetration", "1", ValidRange::between(0.3, 1.0,
                "Piotrowski & Kik: 0.5 matches a circle's area, 1 is the rigid overlap; below 0.3 "
                "the area is far under Hertz's"),
                "Kik–Piotrowski's virtual penetration factor ε",
                [](auto& m) -> auto& { return m.virtual_penetration; }),
      F::integer("region_strips", "1", ValidRange::between(8, 128,
                 "fewer than 8 do not resolve a patch; the evaluation keeps at most 128 on the "
                 "stack (wheel_rail_pair.cpp)"),
                 "Kik–Piotrowski strips per interpenetration region",
                 [](auto& m) -> auto& { return m.region_strips; }),
      F::number("min_creep_speed", "m/s", ValidRange::positive(),
                "creepages divide by max(v, this)",
                [](auto& m) -> auto& { return m.min_creep_speed; }),
      F::number("min_curvature_ratio", "1", ValidRange::above_up_to(0.0, 1.0,
                "a fraction of A: the clamp acts only on conformal (B < A) patches"),
                "conformal contacts: B raised to this × A (hertz.hpp)",
                [](auto& m) -> auto& { return m.min_curvature_ratio; }),
  };
}

std::vector<ParameterField<ContactParameters>> contact_rows() {
  using F = parameters::Fields<ContactParameters>;
  constexpr const char* kSpacingWhy =
      "m; above 1 mm the coarse pass can step over a narrow contact region, below 0.1 µm round-off";
  return parameters::joined<ContactParameters>({
      {F::text("profiles.wheel", "wheel profile file (in reference/data/profiles unless absolute)",
               [](auto& c) -> auto& { return c.wheel_profile; }),
       F::text("profiles.rail", "rail profile file (in reference/data/profiles unless absolute)",
               [](auto& c) -> auto& { return c.rail_profile; }),
       F::number("profiles.rail_inclination_in_file", "rad",
                 ValidRange::between(-0.1, 0.1, kInclinationWhy),
                 "inclination already in the rail file's points",
                 [](auto& c) -> auto& { return c.rail_inclination_in_file; })},
      parameters::nested<ContactParameters>(mounting_fields(), "mounting.", "",
                                            [](auto& c) -> auto& { return c.mounting; }),
      parameters::nested<ContactParameters>(contact_material_fields(), "material.", "",
                                            [](auto& c) -> auto& { return c.material; }),
      {F::number("search.wheel_sample_spacing", "m", ValidRange::between(1e-7, 1e-3, kSpacingWhy),
                 "coarse pass along the wheel arc",
                 [](auto& c) -> auto& { return c.search.wheel_sample_spacing; }),
       F::number("search.rail_sample_spacing", "m", ValidRange::between(1e-7, 1e-3, kSpacingWhy),
                 "rail lookup table of the coarse pass",
                 [](auto& c) -> auto& { return c.search.rail_sample_spacing; })},
  });
}

}  // namespace

const std::vector<ParameterField<Mounting>>& mounting_fields() {
  static const auto rows = mounting_rows();
  return rows;
}

const std::vector<ParameterField<ContactMaterial>>& contact_material_fields() {
  static const auto rows = material_rows();
  return rows;
}

const std::vector<ParameterField<ContactParameters>>& contact_parameter_fields() {
  static const auto rows = contact_rows();
  return rows;
}

}  // namespace ttdyn::contact
