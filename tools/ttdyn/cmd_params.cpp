// ttdyn params CASE [--json] — every resolved parameter of a case with its key path and source, and
// for a key of a declared set (model/*/…_parameter_fields.hpp) its unit, description and range.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/params/key_declarations.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_params {

struct Options {
  std::string case_path;
  bool json = false;
  ttdyn::cli::OverrideOptions overrides;
};

std::string value_json(const toml::value& v) {
  using ttdyn::harness::json_number;
  using ttdyn::harness::json_string;
  if (v.is_floating()) return json_number(v.as_floating());
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_string()) return json_string(v.as_string().str);
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.as_array().size(); ++i)
      s += (i ? ", " : "") + value_json(v.as_array()[i]);
    return s + "]";
  }
  return "null";
}

const bool registered = ttdyn::cli::register_command(
    "params", "List every resolved parameter of a case: key path, value, unit, description, file:line, source",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("case", opt->case_path, "case file (TOML)")->required();
      sub.add_flag("--json", opt->json, "JSON array of {key, value, file, line, source, unit, description, range}");
      opt->overrides.add_to(sub);
      return [opt]() -> int {
        using ttdyn::harness::json_string;
        const auto c = ttdyn::harness::load_case(opt->case_path, opt->overrides.overrides());
        const auto& entries = c.tree.entries();
        if (opt->json) {
          std::cout << "[\n";
          std::size_t i = 0;
          for (const auto& [key, e] : entries) {
            // unit, description and range from the set's table; null for a key no table declares
            const auto* d = ttdyn::harness::find_key_declaration(key);
            auto field = [&](const std::string ttdyn::harness::KeyDeclaration::*m) {
              return d != nullptr ? json_string(d->*m) : std::string("null");
            };
            std::cout << fmt::format("  {{\"key\": {}, \"value\": {}, \"file\": {}, \"line\": {}, "
                                     "\"source\": {}, \"unit\": {}, \"description\": {}, "
                                     "\"range\": {}}}{}\n",
                                     json_string(key), value_json(e.value), json_string(e.file),
                                     e.line, json_string(e.provenance),
                                     field(&ttdyn::harness::KeyDeclaration::unit),
                                     field(&ttdyn::harness::KeyDeclaration::description),
                                     field(&ttdyn::harness::KeyDeclaration::range),
                                     ++i < entries.size() ? "," : "");
          }
          std::cout << "]\n";
        } else {
          for (const auto& [key, e] : entries) {
            // A declared key: its unit after the value, its description and range before the place.
            const auto* d = ttdyn::harness::find_key_declaration(key);
            const std::string unit = d != nullptr && !d->unit.empty() ? " [" + d->unit + "]" : "";
            const std::string what =
                d == nullptr ? ""
                             : d->description + (d->range.empty() ? "" : " (" + d->range + ")") +
                                   "; ";
            std::cout << fmt::format("{} = {}{}    # {}{}{}\n", key, value_json(e.value), unit, what,
                                     ttdyn::harness::where(e.file, e.line, ""),
                                     e.provenance.empty() ? "" : " — " + e.provenance);
          }
        }
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_params
