#pragma once
// One row of a parameter set's declaration: the key in the set's file, the field of the model's
// struct it fills, its unit, its valid range and what it is. A set's table (e.g.
// model/vehicle/vehicle_parameter_fields.hpp) is the one place a parameter is declared: the struct's
// validate() checks the table (check_fields.hpp), the harness reads the keys from it, and
// `ttdyn params` prints its units and descriptions.
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "model/parameters/valid_range.hpp"

namespace ttdyn::parameters {

// Reads and writes one field of S as a value of T (the kind of the key in the file).
template <class S, class T>
struct FieldAccess {
  std::function<T(const S&)> get;
  std::function<void(S&, T)> set;
};

enum class FieldKind { number, integer, flag, text, numbers };

template <class S>
using AnyFieldAccess =
    std::variant<FieldAccess<S, double>, FieldAccess<S, std::int64_t>, FieldAccess<S, bool>,
                 FieldAccess<S, std::string>, FieldAccess<S, std::vector<double>>>;

template <class S>
struct ParameterField {
  std::string key;          // relative to the set ("carbody.mass"); the case slot is prefixed
  std::string unit;         // SI unit ("kg", "N/m", "1" for a pure number, "" for a text or flag)
  std::string description;  // what the value is, in a few words
  ValidRange range;         // a number, an integer, and every entry of a numbers array
  bool optional = false;    // when absent from the file the struct's default stands
  std::vector<std::string> choices;  // a text: its allowed values (none: any non-empty text)
  AnyFieldAccess<S> access;

  FieldKind kind() const { return static_cast<FieldKind>(access.index()); }
};

// Access through a reference to a member: `ref` is a generic lambda, [](auto& s) -> auto& { … },
// so that one accessor serves the const read and the write.
template <class S, class T, class Ref>
FieldAccess<S, T> member(Ref ref) {
  using Field = std::remove_cvref_t<decltype(ref(std::declval<S&>()))>;
  return {[ref](const S& s) { return static_cast<T>(ref(s)); },
          [ref](S& s, T v) { ref(s) = static_cast<Field>(std::move(v)); }};
}

// The rows of a set, written as `Fields<S>::number("carbody.mass", "kg", positive, "…", ref)`.
template <class S>
struct Fields {
  using Row = ParameterField<S>;
  template <class Ref>
  static Row number(std::string key, std::string unit, ValidRange range, std::string what, Ref ref) {
    return {std::move(key), std::move(unit), std::move(what), range, false, {},
            member<S, double>(ref)};
  }
  template <class Ref>
  static Row optional_number(std::string key, std::string unit, ValidRange range,
                             std::string what, Ref ref) {
    Row r = number(std::move(key), std::move(unit), range, std::move(what), ref);
    r.optional = true;
    return r;
  }
  template <class Ref>
  static Row integer(std::string key, std::string unit, ValidRange range, std::string what,
                     Ref ref) {
    return {std::move(key), std::move(unit), std::move(what), range, false, {},
            member<S, std::int64_t>(ref)};
  }
  template <class Ref>
  static Row optional_flag(std::string key, std::string what, Ref ref) {
    return {std::move(key), "", std::move(what), {}, true, {}, member<S, bool>(ref)};
  }
  template <class Ref>
  static Row text(std::string key, std::string what, Ref ref) {
    return {std::move(key), "", std::move(what), {}, false, {}, member<S, std::string>(ref)};
  }
  // A text that names one of `choices`; get/set translate it to and from the field.
  static Row choice(std::string key, std::string what, std::vector<std::string> choices,
                    FieldAccess<S, std::string> access) {
    return {std::move(key), "", std::move(what), {}, false, std::move(choices), std::move(access)};
  }
  // An array of numbers, each in `range`; get/set may translate it (a table stored relative to
  // another field read before it).
  static Row numbers(std::string key, std::string unit, ValidRange range, std::string what,
                     FieldAccess<S, std::vector<double>> access) {
    return {std::move(key), std::move(unit), std::move(what), range, false, {}, std::move(access)};
  }
};

// The rows of a part (a body's inertia, a damper) as rows of the whole: keys under `prefix`
// ("carbody."), descriptions after `noun` ("car body: "), fields through `part`, a generic lambda
// [](auto& whole) -> auto& { return whole.carbody; }.
template <class Whole, class Part, class PartRef>
std::vector<ParameterField<Whole>> nested(const std::vector<ParameterField<Part>>& rows,
                                          const std::string& prefix, const std::string& noun,
                                          PartRef part) {
  std::vector<ParameterField<Whole>> out;
  for (const auto& r : rows) {
    auto access = std::visit(
        [&](const auto& a) -> AnyFieldAccess<Whole> {
          using T = decltype(a.get(std::declval<const Part&>()));
          return FieldAccess<Whole, T>{
              [get = a.get, part](const Whole& w) { return get(part(w)); },
              [set = a.set, part](Whole& w, T v) { set(part(w), std::move(v)); }};
        },
        r.access);
    out.push_back({prefix + r.key, r.unit, noun + r.description, r.range, r.optional, r.choices,
                   std::move(access)});
  }
  return out;
}

// Several tables as one, in order.
template <class S>
std::vector<ParameterField<S>> joined(std::initializer_list<std::vector<ParameterField<S>>> parts) {
  std::vector<ParameterField<S>> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace ttdyn::parameters
