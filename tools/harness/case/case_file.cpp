#include "tools/harness/case/case_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/identifier.hpp"

namespace ttdyn::harness {
namespace fs = std::filesystem;

namespace {

std::string& data_root_override() {
  static std::string dir;
  return dir;
}

// The data root of an installed ttdyn (cmake --install): <prefix>/share/ttdyn beside the running
// program's <prefix>/bin, found from the program's own path (Linux /proc/self/exe), so an
// installed `ttdyn` reads its installed data wherever the prefix is. Empty when the program does
// not run from an install (a build tree has no reference/data there).
std::string installed_data_root() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path root = (exe.parent_path() / TTDYN_DATA_ROOT_FROM_BIN).lexically_normal();
  return fs::is_directory(root / "reference" / "data", ec) ? root.string() : std::string();
}

}  // namespace

void use_data_root(const std::string& dir) { data_root_override() = dir; }

std::string source_dir() {
  if (const char* d = std::getenv("TTDYN_SOURCE_DIR"); d && *d) return d;
  if (!data_root_override().empty()) return data_root_override();
  static const std::string installed = installed_data_root();
  if (!installed.empty()) return installed;
  return TTDYN_SOURCE_DIR_DEFAULT;
}

std::string reference_data_dir() {
  if (const char* d = std::getenv("TTDYN_DATA_DIR"); d && *d) return d;
  return source_dir() + "/reference/data";
}

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open case file", path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The variant names in file order (by the line of their first key).
std::vector<std::string> variant_names(const ParamTree& raw) {
  std::vector<std::pair<long, std::string>> seen;
  for (const auto& key : raw.keys_under("variants")) {
    const std::string rest = key.substr(9);
    const std::string name = rest.substr(0, rest.find('.'));
    const long line = raw.entries().at(key).line;
    require_safe_identifier(name, "variant name", raw.where(key));
    bool found = false;
    for (auto& [l, n] : seen)
      if (n == name) {
        l = std::min(l, line);
        found = true;
      }
    if (!found) seen.emplace_back(line, name);
  }
  std::sort(seen.begin(), seen.end());
  std::vector<std::string> names;
  for (const auto& [l, n] : seen) names.push_back(n);
  return names;
}

// Applies variant `name`'s settings to the resolved tree; the values keep the variant's line.
void apply_variant(const ParamTree& raw, const std::string& path, const std::string& name,
                   const std::vector<std::string>& declared, ParamTree& tree,
                   std::string& description) {
  if (std::find(declared.begin(), declared.end(), name) == declared.end()) {
    std::string list;
    for (const auto& n : declared) list += (list.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("{}: no variant '{}' (declared: {})", path, printable(name),
                                 list.empty() ? "none" : list));
  }
  const std::string p = "variants." + name;
  for (const auto& key : raw.keys_under(p)) {
    const std::string field = key.substr(p.size() + 1);
    if (field != "set" && field != "description")
      throw InputError(fmt::format("{}: unknown key of a variant (expected description, set)",
                                   raw.where(key)));
  }
  if (!raw.has(p + ".set"))
    throw InputError(fmt::format("{}: variant '{}' has no `set = [\"key=value\", …]`", path, name));
  const auto& entry = raw.entries().at(p + ".set");
  for (const auto& assignment : raw.texts(p + ".set")) {
    try {
      const auto [key, value] = split_assignment(assignment);
      tree.set(key, value, entry.file, entry.line);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: variant '{}': {}", raw.where(p + ".set"), name, e.what()));
    }
  }
  const std::string d = raw.text_or(p + ".description", "");
  if (!d.empty()) description += (description.empty() ? "" : " — ") + d;
}

// The tree before variants and overrides: the case file's own keys, the parameter sets it names,
// and the case file's overrides of keys of those sets.
ParamTree with_parameter_sets(const ParamTree& raw) {
  // Split the case file into its own keys and the per-slot overrides of parameter sets.
  std::vector<std::string> slots;
  for (const auto& key : raw.keys_under("parameter_sets")) slots.push_back(key.substr(15));
  ParamTree own, slot_overrides;
  for (const auto& [key, entry] : raw.entries()) {
    if (key.rfind("variants.", 0) == 0) continue;  // read by apply_variant only
    if (key.rfind("sweep.", 0) == 0) continue;     // read by sweep_points only
    if (key.rfind("golden.", 0) == 0) continue;    // read by golden_keeps_series only
    bool in_slot = false;
    for (const auto& s : slots) in_slot = in_slot || key.rfind(s + ".", 0) == 0;
    (in_slot ? slot_overrides : own).insert(key, entry);
  }

  ParamTree tree = own;
  for (const auto& s : slots) {
    const std::string set_name = raw.text("parameter_sets." + s);
    const std::string set_path = reference_data_dir() + "/params/" + set_name + ".toml";
    if (!fs::exists(set_path))
      throw InputError(fmt::format("{}: parameter set '{}' not found (looked for {})",
                                   raw.where("parameter_sets." + s), set_name, set_path));
    tree.merge(ParamTree::from_file(set_path, s), false);
  }
  tree.merge(slot_overrides, true);
  return tree;
}

// [golden] series (default true): whether the case's golden folders keep series.csv.
bool golden_keeps_series(const ParamTree& raw) {
  for (const auto& key : raw.keys_under("golden"))
    if (key != "golden.series")
      throw InputError(fmt::format("{}: unknown key of [golden] (expected series)", raw.where(key)));
  return raw.flag_or("golden.series", true);
}

// Applies c.variant to c.tree, a sweep point's settings or a variant's; returns the text the
// case's description gains ("" for the case as written).
std::string apply_variant_or_sweep_point(const ParamTree& raw, LoadedCase& c) {
  std::string variant_description;
  const auto point = std::find_if(c.sweep.begin(), c.sweep.end(),
                                  [&](const SweepPoint& p) { return p.name == c.variant; });
  if (point != c.sweep.end()) {
    const auto& entry = raw.entries().at("sweep.speeds_kmh");
    for (const auto& a : point->assignments()) {
      const auto [key, value] = split_assignment(a);
      c.tree.set(key, value, entry.file, entry.line);
    }
    variant_description = point->cars > 0
                              ? fmt::format("sweep point {} km/h, {} cars", point->speed_kmh, point->cars)
                              : fmt::format("sweep point {} km/h", point->speed_kmh);
  } else if (!c.variant.empty()) {
    std::vector<std::string> known = c.variants;
    for (const auto& p : c.sweep) known.push_back(p.name);
    apply_variant(raw, c.path, c.variant, known, c.tree, variant_description);
  }
  return variant_description;
}

// --set and --scale, in command-line order.
void apply_overrides(const std::vector<Override>& overrides, ParamTree& tree) {
  for (const auto& o : overrides) {
    if (o.kind == Override::Kind::set) {
      tree.set(o.key, o.value);
    } else {
      char* end = nullptr;
      const double f = std::strtod(o.value.c_str(), &end);
      if (o.value.empty() || *end != '\0')
        throw InputError(fmt::format("--scale {}={}: the factor is not a number", o.key, o.value));
      tree.scale(o.key, f);
    }
  }
}

// The identity fields every runner shares, from the resolved tree.
void set_identity(const std::string& variant_description, LoadedCase& c) {
  const std::string& path = c.path;
  c.base_id = c.tree.text_or("case.id", fs::path(path).stem().string());
  // The id names the golden folder and the check's output folder and reaches figure scripts.
  require_safe_identifier(c.base_id, "case id",
                          c.tree.has("case.id") ? c.tree.where("case.id")
                                                : path + ": case.id (taken from the file name)");
  c.id = c.variant.empty() ? c.base_id : c.base_id + "@" + c.variant;
  c.kind = c.tree.text("case.kind");
  c.description = c.tree.text_or("case.description", "");
  if (!variant_description.empty()) c.description += " — variant " + c.variant + ": " + variant_description;
  if (c.tree.has("case.tags")) c.tags = c.tree.texts("case.tags");
  for (const auto& key : c.tree.keys_under("parameter_sets")) (void)c.tree.text(key);
  c.params_hash = fnv1a_hex(c.tree.canonical_text());
}

}  // namespace

CaseSpec split_case_spec(const std::string& spec) {
  const auto at = spec.rfind('@');
  if (at == std::string::npos || fs::is_regular_file(spec)) return {spec, ""};
  return {spec.substr(0, at), spec.substr(at + 1)};
}

std::vector<std::string> expand_variants(const std::string& spec) {
  const CaseSpec s = split_case_spec(spec);
  if (!s.variant.empty()) return {spec};
  const LoadedCase c = load_case(spec);
  // A sweep case stands for its points: its base (the file as written) is not one of them.
  std::vector<std::string> out;
  if (c.sweep.empty()) out.push_back(spec);
  for (const auto& v : c.variants) out.push_back(spec + "@" + v);
  for (const auto& p : c.sweep) out.push_back(spec + "@" + p.name);
  return out;
}

LoadedCase load_case(const std::string& spec, const std::vector<Override>& overrides) {
  const CaseSpec cs = split_case_spec(spec);
  const std::string& path = cs.path;
  if (!fs::exists(path)) throw InputError(fmt::format("{}: no such case file", path));
  LoadedCase c;
  c.path = path;
  c.variant = cs.variant;
  c.case_hash = fnv1a_hex(read_bytes(path));

  const ParamTree raw = ParamTree::from_file(path);
  c.variants = variant_names(raw);
  c.sweep = sweep_points(raw);
  c.golden_series = golden_keeps_series(raw);
  for (const auto& p : c.sweep)
    if (std::find(c.variants.begin(), c.variants.end(), p.name) != c.variants.end())
      throw InputError(fmt::format("{}: variant '{}' has the name of a sweep point",
                                   raw.where("sweep.speeds_kmh"), p.name));

  c.tree = with_parameter_sets(raw);
  const std::string variant_description = apply_variant_or_sweep_point(raw, c);
  apply_overrides(overrides, c.tree);
  set_identity(variant_description, c);
  return c;
}

}  // namespace ttdyn::harness
