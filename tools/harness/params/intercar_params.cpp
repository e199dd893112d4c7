#include "tools/harness/params/intercar_params.hpp"

#include "model/coupling/intercar_parameter_fields.hpp"
#include "tools/harness/params/field_reader.hpp"

namespace ttdyn::harness {

coupling::InterCarParameters load_intercar_parameters(const ParamTree& t, const std::string& p) {
  return read_validated(t, p, coupling::intercar_parameter_fields());
}

}  // namespace ttdyn::harness
