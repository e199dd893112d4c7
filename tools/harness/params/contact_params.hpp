#pragma once
// Loader of the contact parameter set (slot `contact`, reference/data/params/contact-*.toml) into
// model/contact/contact_parameters.hpp. Every row of model/contact/contact_parameter_fields.hpp is
// read; ranges are checked with file:line messages.
#include <string>

#include "model/contact/contact_parameters.hpp"
#include "model/contact/profile.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

// `mounting.rail_inclination` is the rail's inclination in the track; the profile file may already
// contain some (`profiles.rail_inclination_in_file`): only the difference is applied to the points
// (ContactParameters::profile_mounting()).
contact::ContactParameters load_contact_parameters(const ParamTree& tree,
                                                   const std::string& prefix = "contact");

struct ContactProfiles {
  contact::Profile wheel;
  contact::Profile rail;
};

// Reads the two profile files named by the parameters; relative names are looked up in
// `profile_dir` (normally reference/data/profiles).
ContactProfiles load_contact_profiles(const contact::ContactParameters& p,
                                      const std::string& profile_dir);

}  // namespace ttdyn::harness
