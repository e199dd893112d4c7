#include "tools/harness/params/track_params.hpp"

#include "model/track/track_parameter_fields.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/params/field_reader.hpp"

namespace ttdyn::harness {

track::TrackParameters load_track_parameters(const ParamTree& tree, const std::string& prefix) {
  return read_validated(tree, prefix, track::track_parameter_fields());
}

std::string track_parameter_set_path(const std::string& name) {
  return reference_data_dir() + "/params/" + name + ".toml";
}

}  // namespace ttdyn::harness
