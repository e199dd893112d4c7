#include "tools/harness/params/contact_params.hpp"

#include <filesystem>

#include "model/contact/contact_parameter_fields.hpp"
#include "tools/harness/params/field_reader.hpp"
#include "tools/harness/profiles/profile_reader.hpp"

namespace ttdyn::harness {

contact::ContactParameters load_contact_parameters(const ParamTree& t, const std::string& p) {
  return read_validated(t, p, contact::contact_parameter_fields());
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
