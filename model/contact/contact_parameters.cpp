#include "model/contact/contact_parameters.hpp"

#include <cmath>

#include "model/contact/contact_parameter_fields.hpp"
#include "model/parameters/check_fields.hpp"

namespace ttdyn::contact {

void ContactMaterial::validate() const {
  parameters::check_fields(*this, contact_material_fields(), "contact material");
  // G_m is an input of its own (docs/model.md §7.2) but must be the shear modulus of E and nu.
  const double g_from_e = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  if (std::abs(shear_modulus / g_from_e - 1.0) > 0.02)
    throw parameters::ParameterError(
        "contact material", "G_m",
        "G_m = " + parameters::shortest_text(shear_modulus) + " Pa differs from E/(2(1+nu)) = " +
            parameters::shortest_text(g_from_e) + " Pa by more than 2 %");
}

void ContactParameters::validate() const {
  parameters::check_fields(*this, contact_parameter_fields(), "contact");
  parameters::with_key_prefix("contact", "mounting.", [&] { mounting.validate(); });
  parameters::with_key_prefix("contact", "material.", [&] { material.validate(); });
  // The profiles are mounted with the difference of the two inclinations (profile_mounting()).
  parameters::with_key_prefix("contact", "mounting.", [&] { profile_mounting().validate(); });
}

}  // namespace ttdyn::contact
