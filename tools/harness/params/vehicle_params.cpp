#include "tools/harness/params/vehicle_params.hpp"

#include "model/vehicle/vehicle_parameter_fields.hpp"
#include "tools/harness/params/field_reader.hpp"

namespace ttdyn::harness {

vehicle::VehicleParameters load_vehicle_parameters(const ParamTree& t, const std::string& prefix) {
  return read_validated(t, prefix, vehicle::vehicle_parameter_fields());
}

vehicle::VehicleParameters load_vehicle_parameters_file(const std::string& path) {
  const ParamTree tree = ParamTree::from_file(path, "vehicle");
  auto v = load_vehicle_parameters(tree, "vehicle");
  tree.require_all_used();
  return v;
}

}  // namespace ttdyn::harness
