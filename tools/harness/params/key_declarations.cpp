#include "tools/harness/params/key_declarations.hpp"

#include <map>
#include <vector>

#include "model/contact/contact_parameter_fields.hpp"
#include "model/coupling/intercar_parameter_fields.hpp"
#include "model/track/track_parameter_fields.hpp"
#include "model/vehicle/quarter_car_parameter_fields.hpp"
#include "model/vehicle/vehicle_parameter_fields.hpp"
#include "tools/harness/params/field_reader.hpp"

namespace ttdyn::harness {
namespace {

template <class S>
std::string range_text(const parameters::ParameterField<S>& row) {
  switch (row.kind()) {
    case parameters::FieldKind::flag: return "";
    case parameters::FieldKind::text: {
      if (row.choices.empty()) return "not empty";
      std::string list;
      for (const auto& c : row.choices) list += (list.empty() ? "" : " | ") + c;
      return list;
    }
    default: return row.range.text();
  }
}

template <class S>
void add(std::map<std::string, KeyDeclaration>& out, const std::string& slot,
         const std::vector<parameters::ParameterField<S>>& rows) {
  for (const auto& row : rows)
    out[slot_key(slot, row.key)] = {row.unit, row.description, range_text(row)};
}

const std::map<std::string, KeyDeclaration>& all_declarations() {
  static const auto table = [] {
    std::map<std::string, KeyDeclaration> out;
    add(out, "vehicle", vehicle::vehicle_parameter_fields());
    add(out, "track_structure", track::track_parameter_fields());
    add(out, "contact", contact::contact_parameter_fields());
    add(out, "intercar", coupling::intercar_parameter_fields());
    add(out, "quarter_car", vehicle::quarter_car_parameter_fields());
    return out;
  }();
  return table;
}

}  // namespace

const KeyDeclaration* find_key_declaration(const std::string& key) {
  const auto& table = all_declarations();
  const auto it = table.find(key);
  return it == table.end() ? nullptr : &it->second;
}

}  // namespace ttdyn::harness
