#include "tools/harness/audit/gate_parameters.hpp"

#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness::audit {

std::string default_gate_parameters_path() {
  return (std::filesystem::path(reference_data_dir()) / "audit" / "gate-parameters.toml").string();
}

std::vector<GateParameter> read_gate_parameters(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw InputError(fmt::format("{}: no such gate-parameter file", path));
  const ParamTree t = ParamTree::from_file(path);
  const std::size_t n = t.count_elements("parameter");
  if (n == 0) throw InputError(fmt::format("{}: parameter: no [[parameter]] entry", path));
  std::vector<GateParameter> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = fmt::format("parameter.{}.", i);
    GateParameter g{t.text(p + "key"), t.text(p + "why"), t.text_or(p + "family", ""), {}};
    if (t.has(p + "also")) g.also = t.texts(p + "also");
    if (!seen.insert(g.key).second)
      throw InputError(fmt::format("{}: {}: '{}' is declared twice", t.where(p + "key"), p + "key",
                                   g.key));
    out.push_back(std::move(g));
  }
  t.require_all_used();
  return out;
}

}  // namespace ttdyn::harness::audit
