#include "model/vehicle/quarter_car_parameter_fields.hpp"

#include "model/parameters/check_fields.hpp"

namespace ttdyn::vehicle {
namespace {

std::vector<parameters::ParameterField<QuarterCarParameters>> quarter_car_rows() {
  using F = parameters::Fields<QuarterCarParameters>;
  using parameters::kNonNegative;
  using parameters::kPositive;
  using parameters::ValidRange;
  return {
      F::number("sprung_mass", "kg", kPositive, "sprung mass m_s (car body per wheel)",
                [](auto& p) -> auto& { return p.sprung_mass; }),
      F::number("unsprung_mass", "kg", kPositive, "unsprung mass m_u (half a wheelset)",
                [](auto& p) -> auto& { return p.unsprung_mass; }),
      F::number("suspension_stiffness", "N/m", kPositive, "suspension stiffness k_s",
                [](auto& p) -> auto& { return p.suspension_stiffness; }),
      F::number("suspension_damping", "N·s/m", kNonNegative, "suspension damping c_s",
                [](auto& p) -> auto& { return p.suspension_damping; }),
      F::number("contact_stiffness", "N/m", kPositive, "linear contact stiffness k_c",
                [](auto& p) -> auto& { return p.contact_stiffness; }),
      F::number("contact_damping", "N·s/m", kNonNegative, "linear contact damping c_c",
                [](auto& p) -> auto& { return p.contact_damping; }),
      F::number("gravity", "m/s²", kPositive, "gravitational acceleration (the contact load P)",
                [](auto& p) -> auto& { return p.gravity; }),
  };
}

}  // namespace

const std::vector<parameters::ParameterField<QuarterCarParameters>>& quarter_car_parameter_fields() {
  static const auto rows = quarter_car_rows();
  return rows;
}

void QuarterCarParameters::validate() const {
  parameters::check_fields(*this, quarter_car_parameter_fields(), "quarter_car");
}

}  // namespace ttdyn::vehicle
