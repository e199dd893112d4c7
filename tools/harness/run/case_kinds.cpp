#include "tools/harness/run/case_kinds.hpp"

namespace ttdyn::harness {

const std::vector<CaseKind>& case_kinds() {
  static const std::vector<CaseKind> kinds = {
      {"quarter-car", "2-DOF quarter vehicle on a rigid base (harness smoke test H0)",
       &run_quarter_car_case, &validate_quarter_car_case},
      {"vehicle", "VTM (one 42-DOF car) or TTM ([formation] cars = N) on the profile wheel-rail contact, rigid, equivalent or flexible track",
       &run_vehicle_case, &validate_vehicle_case},
  };
  return kinds;
}

}  // namespace ttdyn::harness
