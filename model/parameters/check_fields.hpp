#pragma once
// The checks every row of a set's table implies (parameter_field.hpp): a number, an integer and
// each entry of an array within the row's range; a text one of its choices, or not empty. A
// struct's validate() runs these, then its cross-field checks. Throws ParameterError with the key.
#include <algorithm>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "model/parameters/parameter_error.hpp"
#include "model/parameters/parameter_field.hpp"

namespace ttdyn::parameters {

// "'x' is not one of: a | b", or nothing when `value` is allowed.
inline std::optional<std::string> choice_violation(const std::string& value,
                                                   const std::vector<std::string>& choices) {
  if (choices.empty())
    return value.empty() ? std::optional<std::string>("is empty") : std::nullopt;
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return std::nullopt;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : " | ") + c;
  return "'" + value + "' is not one of: " + list;
}

template <class S>
std::optional<std::string> field_violation(const S& s, const ParameterField<S>& row) {
  return std::visit(
      [&](const auto& a) -> std::optional<std::string> {
        const auto v = a.get(s);
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) {
          return row.range.violation(v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return row.range.violation(static_cast<double>(v));
        } else if constexpr (std::is_same_v<T, std::string>) {
          return choice_violation(v, row.choices);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          for (double x : v)
            if (auto m = row.range.violation(x)) return m;
          return std::nullopt;
        } else {
          return std::nullopt;  // a flag is valid either way
        }
      },
      row.access);
}

// set: the set's name in messages ("vehicle", "track", "contact", "intercar").
template <class S>
void check_fields(const S& s, const std::vector<ParameterField<S>>& rows, const char* set) {
  for (const auto& row : rows)
    if (auto m = field_violation(s, row)) throw ParameterError(set, row.key, *m);
}

// Runs `check` (a part's validate()) and reports its ParameterError under the whole's set name,
// with the part's key prefix ("mounting." + "gauge").
template <class Check>
void with_key_prefix(const char* set, const std::string& prefix, Check&& check) {
  try {
    check();
  } catch (const ParameterError& e) {
    throw ParameterError(set, prefix + e.key(), e.detail());
  }
}

}  // namespace ttdyn::parameters
