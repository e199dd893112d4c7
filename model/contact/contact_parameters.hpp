#pragma once
// The contact parameter set of a case (slot `contact`, docs/model.md §7): which profiles, how they are
// mounted, the material and friction, and the search resolution. Every key is declared once in
// contact_parameter_fields.hpp; tools/harness/params/contact_params.hpp fills it from
// reference/data/params/contact-*.toml.
#include <string>

#include "model/contact/contact_geometry.hpp"
#include "model/contact/wheel_rail_pair.hpp"

namespace ttdyn::contact {

struct ContactParameters {
  std::string wheel_profile;  // profile file names, resolved by the harness
  std::string rail_profile;
  // The inclination [rad] already in the rail file's points (a file canted 1:40 has 0.025).
  double rail_inclination_in_file = 0.0;
  Mounting mounting;          // rail_inclination here is the rail's inclination in the track
  ContactMaterial material;
  GeometrySearchOptions search;

  // The mounting of the profiles as read: the rail file is turned only by what the track's
  // inclination adds to the file's own.
  Mounting profile_mounting() const {
    Mounting m = mounting;
    m.rail_inclination = mounting.rail_inclination - rail_inclination_in_file;
    return m;
  }
  // Checks every row of contact_parameter_fields() and the cross-field conditions of the mounting,
  // the material and the profile mounting; throws parameters::ParameterError with the key.
  void validate() const;
};

}  // namespace ttdyn::contact
