#include "model/contact/mounting.hpp"

#include "model/contact/contact_parameter_fields.hpp"
#include "model/parameters/check_fields.hpp"

namespace ttdyn::contact {

void Mounting::validate() const {
  parameters::check_fields(*this, mounting_fields(), "contact mounting");
  if (gauge < flange_back_distance)
    throw parameters::ParameterError("contact mounting", "gauge",
                                     "must exceed flange_back_distance");
}

}  // namespace ttdyn::contact
