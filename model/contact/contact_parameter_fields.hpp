#pragma once
// The declaration of every key of the contact set (docs/model.md §7; reference/data/params/
// contact-*.toml): key, field, unit, valid range and description, one row each. Mounting::validate()
// and ContactMaterial::validate() check their parts of it, ContactParameters::validate() the whole;
// the harness reads the set's keys from it.
#include <vector>

#include "model/contact/contact_parameters.hpp"
#include "model/parameters/parameter_field.hpp"

namespace ttdyn::contact {

// Keys relative to the mounting ("gauge"); in the set they are under "mounting.".
const std::vector<parameters::ParameterField<Mounting>>& mounting_fields();
// Keys relative to the material ("friction"); in the set they are under "material.".
const std::vector<parameters::ParameterField<ContactMaterial>>& contact_material_fields();
// The whole set: profiles.*, mounting.*, material.*, search.*.
const std::vector<parameters::ParameterField<ContactParameters>>& contact_parameter_fields();

}  // namespace ttdyn::contact
