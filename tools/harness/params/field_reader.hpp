#pragma once
// Reads a parameter set through its model-side table (model/parameters/parameter_field.hpp): every
// row's key under the case slot, with the row's kind, range, choices and default, into the struct;
// then the struct's validate(), whose error carries the key, reported at that key's file:line. The
// loaders of tools/harness/params/ are these two calls and what the table cannot say.
#include <string>
#include <variant>
#include <vector>

#include "model/parameters/parameter_error.hpp"
#include "model/parameters/parameter_field.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

// "vehicle" + "carbody.mass" → "vehicle.carbody.mass"; an empty slot leaves the key as it is.
inline std::string slot_key(const std::string& slot, const std::string& key) {
  return slot.empty() ? key : slot + "." + key;
}

template <class S>
void read_field(const ParamTree& t, const std::string& slot, const parameters::ParameterField<S>& row,
                S& s) {
  const std::string key = slot_key(slot, row.key);
  if (row.optional && !t.has(key)) return;  // the struct's default stands
  std::visit(
      [&](const auto& a) {
        using T = decltype(a.get(s));
        if constexpr (std::is_same_v<T, double>) a.set(s, t.number(key, row.range));
        else if constexpr (std::is_same_v<T, std::int64_t>) a.set(s, t.integer(key, row.range));
        else if constexpr (std::is_same_v<T, bool>) a.set(s, t.flag(key));
        else if constexpr (std::is_same_v<T, std::string>) a.set(s, t.text(key, row.choices));
        else a.set(s, t.numbers(key, row.range));
      },
      row.access);
}

template <class S>
void read_fields(const ParamTree& t, const std::string& slot,
                 const std::vector<parameters::ParameterField<S>>& rows, S& s) {
  for (const auto& row : rows) read_field(t, slot, row, s);
}

// s.validate(), its ParameterError turned into "file:line: slot.key: detail".
template <class S>
void validate_at_keys(const ParamTree& t, const std::string& slot, const S& s) {
  try {
    s.validate();
  } catch (const parameters::ParameterError& e) {
    throw InputError(t.where(slot_key(slot, e.key())) + ": " + e.detail());
  }
}

// The two steps for a set whose table says everything.
template <class S>
S read_validated(const ParamTree& t, const std::string& slot,
                 const std::vector<parameters::ParameterField<S>>& rows) {
  S s;
  read_fields(t, slot, rows, s);
  validate_at_keys(t, slot, s);
  return s;
}

}  // namespace ttdyn::harness
