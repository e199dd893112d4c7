#pragma once
// The contact parameter set of a case (slot `contact`, docs/model.md §7): which profiles, how they are
// mounted, the material and friction, and the search resolution. Filled by
// tools/harness/params/contact_params.hpp from reference/data/params/contact-*.toml.
#include <string>

#include "model/contact/contact_geometry.hpp"
#include "model/contact/wheel_rail_pair.hpp"

namespace ttdyn::contact {

struct ContactParameters {
  std::string wheel_profile;  // profile file names, resolved by the harness
  std::string rail_profile;
  Mounting mounting;          // rail_inclination here is what is ADDED to the rail file's shape
  ContactMaterial material;
  GeometrySearchOptions search;
  void validate() const;      // throws std::invalid_argument naming the field
};

}  // namespace ttdyn::contact
