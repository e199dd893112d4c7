#include "tools/harness/params/param_tree.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/utf8_text.hpp"

namespace ttdyn::harness {
namespace {

bool is_leaf_array(const toml::value& v) {
  if (!v.is_array()) return false;
  for (const auto& e : v.as_array())
    if (e.is_table()) return false;
  return true;
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

void flatten(const toml::value& v, const std::string& path, const std::string& file,
             const std::string& provenance, std::map<std::string, ParamEntry>& out) {
  if (v.is_table()) {
    for (const auto& [k, child] : v.as_table()) flatten(child, join(path, k), file, provenance, out);
    return;
  }
  if (v.is_array() && !is_leaf_array(v)) {
    std::size_t i = 0;
    for (const auto& child : v.as_array())
      flatten(child, join(path, std::to_string(i++)), file, provenance, out);
    return;
  }
  ParamEntry e;
  e.value = v;
  e.file = file;
  e.line = static_cast<long>(v.location().line());
  e.provenance = provenance;
  out[path] = std::move(e);
}

ParamTree build(const toml::value& root, const std::string& name, const std::string& prefix,
                std::map<std::string, ParamEntry>& out) {
  std::string provenance;
  toml::value body = root;
  if (root.is_table() && root.as_table().count("meta")) {
    const auto& meta = root.as_table().at("meta");
    if (meta.is_table() && meta.as_table().count("source") &&
        meta.as_table().at("source").is_string())
      provenance = meta.as_table().at("source").as_string().str;
    body.as_table().erase("meta");
  }
  flatten(body, prefix, name, provenance, out);
  return {};
}

std::string kind_of(const toml::value& v) {
  if (v.is_floating() || v.is_integer()) return "number";
  if (v.is_boolean()) return "boolean";
  if (v.is_string()) return "string";
  if (v.is_array()) return "array";
  return "value";
}

std::string value_text(const toml::value& v) {
  std::ostringstream s;
  if (v.is_floating()) {
    s << fmt::format("{}", v.as_floating());  // shortest round-trip form
  } else if (v.is_integer()) {
    s << v.as_integer();
  } else if (v.is_boolean()) {
    s << (v.as_boolean() ? "true" : "false");
  } else if (v.is_string()) {
    s << '"' << v.as_string().str << '"';
  } else if (v.is_array()) {
    s << '[';
    bool first = true;
    for (const auto& e : v.as_array()) {
      s << (first ? "" : ", ") << value_text(e);
      first = false;
    }
    s << ']';
  } else {
    s << toml::format(v);
  }
  return s.str();
}

// "file:line: TOML syntax error: …" — toml11 puts the line only inside its multi-line excerpt, so
// the line is taken from the error's location to give the one format every input message uses.
std::string syntax_message(const std::string& file, const toml::syntax_error& e) {
  const long line = static_cast<long>(e.location().line());
  return fmt::format("{}:{}: TOML syntax error: {}", file, line, e.what());
}

// "a.b.c" → "a.b" ("" for a top-level key).
std::string parent_of(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

}  // namespace

ParamTree ParamTree::from_file(const std::string& path, const std::string& prefix) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream text;
  if (!f || !(text << f.rdbuf()) || f.bad()) throw InputError(fmt::format("{}: cannot read", path));
  try {
    return from_string(text.str(), path, prefix);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: cannot read: {}", path, e.what()));
  }
}

ParamTree ParamTree::from_string(const std::string& text, const std::string& name,
                                 const std::string& prefix) {
  require_utf8(text, name);
  std::istringstream in(text);
  toml::value root;
  try {
    root = toml::parse(in, name);
  } catch (const toml::syntax_error& e) {
    throw InputError(syntax_message(name, e));
  }
  ParamTree t;
  build(root, name, prefix, t.entries_);
  t.origin_ = name;
  return t;
}

void ParamTree::merge(const ParamTree& other, bool override_existing) {
  if (origin_.empty()) origin_ = other.origin_;
  for (const auto& [k, e] : other.entries_) {
    const bool exists = entries_.count(k) != 0;
    if (override_existing && !exists)
      throw InputError(fmt::format("{}: unknown key: there is no parameter '{}' to override",
                                   harness::where(e.file, e.line, k), k));
    if (!override_existing && exists)
      throw InputError(fmt::format("{}: duplicate key (already set at {})",
                                   harness::where(e.file, e.line, k), where(k)));
    if (exists && kind_of(entries_.at(k).value) != kind_of(e.value))
      throw InputError(fmt::format("{}: expected a {} (as at {}), got a {}",
                                   harness::where(e.file, e.line, k),
                                   kind_of(entries_.at(k).value), where(k), kind_of(e.value)));
    ParamEntry copy = e;
    if (exists && copy.provenance.empty()) copy.provenance = entries_.at(k).provenance;
    entries_[k] = copy;
  }
}

void ParamTree::insert(const std::string& key, const ParamEntry& entry) {
  if (has(key))
    throw InputError(fmt::format("{}: duplicate key (already set at {})",
                                 harness::where(entry.file, entry.line, key), where(key)));
  if (origin_.empty() && !entry.file.empty() && entry.file.front() != '-') origin_ = entry.file;
  entries_[key] = entry;
}

std::vector<std::string> ParamTree::keys_under(const std::string& prefix) const {
  std::vector<std::string> out;
  const std::string p = prefix + ".";
  for (auto it = entries_.lower_bound(p); it != entries_.end(); ++it) {
    if (it->first.compare(0, p.size(), p) != 0) break;
    out.push_back(it->first);
  }
  return out;
}

std::size_t ParamTree::count_elements(const std::string& prefix) const {
  std::size_t n = 0;
  while (!keys_under(join(prefix, std::to_string(n))).empty()) ++n;
  return n;
}

const ParamEntry& ParamTree::at(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw InputError(missing_key_message(key));
  it->second.used = true;
  return it->second;
}

std::string ParamTree::missing_key_message(const std::string& key) const {
  // Name the file (and the table's first line) where the key belongs: the deepest enclosing table
  // that has keys, e.g. the parameter set that fills a slot; else the tree's own (case) file.
  for (std::string table = parent_of(key); !table.empty(); table = parent_of(table)) {
    const auto keys = keys_under(table);
    if (keys.empty()) continue;
    const ParamEntry* first = &entries_.at(keys.front());
    for (const auto& k : keys)
      if (entries_.at(k).file == first->file && entries_.at(k).line < first->line)
        first = &entries_.at(k);
    return fmt::format("{}: missing key (required; the [{}] table from line {} does not have it)",
                       harness::where(first->file, 0, key), table, first->line);
  }
  const std::string table = parent_of(key);
  return fmt::format("{}: missing key (required; add {})", harness::where(origin_, 0, key),
                     table.empty() ? "it" : "a [" + table + "] table with it");
}

std::string ParamTree::where(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) return key;
  return harness::where(it->second.file, it->second.line, key);
}

void ParamTree::fail(const std::string& key, const std::string& what) const {
  throw InputError(fmt::format("{}: {}", where(key), what));
}

void ParamTree::check_range(const std::string& key, double v, const Range& r) const {
  if (const auto why = r.violation(v)) fail(key, *why);
}

double ParamTree::number(const std::string& key, Range r) const {
  const auto& e = at(key);
  double v = 0.0;
  if (e.value.is_floating()) v = e.value.as_floating();
  else if (e.value.is_integer()) v = static_cast<double>(e.value.as_integer());
  else fail(key, fmt::format("expected a number, got a {}", kind_of(e.value)));
  check_range(key, v, r);
  return v;
}

double ParamTree::number_or(const std::string& key, double fallback, Range r) const {
  return has(key) ? number(key, r) : fallback;
}

std::int64_t ParamTree::integer(const std::string& key, Range r) const {
  const auto& e = at(key);
  if (!e.value.is_integer()) {
    if (e.value.is_floating() && std::floor(e.value.as_floating()) == e.value.as_floating()) {
      check_range(key, e.value.as_floating(), r);
      return static_cast<std::int64_t>(e.value.as_floating());
    }
    fail(key, fmt::format("expected an integer, got a {}", kind_of(e.value)));
  }
  check_range(key, static_cast<double>(e.value.as_integer()), r);
  return e.value.as_integer();
}

std::int64_t ParamTree::integer_or(const std::string& key, std::int64_t fallback, Range r) const {
  return has(key) ? integer(key, r) : fallback;
}

bool ParamTree::flag(const std::string& key) const {
  const auto& e = at(key);
  if (!e.value.is_boolean()) fail(key, fmt::format("expected true or false, got a {}",
                                                   kind_of(e.value)));
  return e.value.as_boolean();
}

bool ParamTree::flag_or(const std::string& key, bool fallback) const {
  return has(key) ? flag(key) : fallback;
}

std::string ParamTree::text(const std::string& key, const std::vector<std::string>& choices) const {
  const auto& e = at(key);
  if (!e.value.is_string()) fail(key, fmt::format("expected a string, got a {}", kind_of(e.value)));
  std::string v = e.value.as_string().str;
  if (!choices.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& c : choices) {
      ok = ok || c == v;
      list += (list.empty() ? "" : " | ") + c;
    }
    if (!ok) fail(key, fmt::format("'{}' is not one of: {}", v, list));
  }
  return v;
}

std::string ParamTree::text_or(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& choices) const {
  return has(key) ? text(key, choices) : fallback;
}

std::vector<double> ParamTree::numbers(const std::string& key, Range r) const {
  const auto& e = at(key);
  if (!e.value.is_array()) fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& x : e.value.as_array()) {
    double v = 0.0;
    if (x.is_floating()) v = x.as_floating();
    else if (x.is_integer()) v = static_cast<double>(x.as_integer());
    else fail(key, "expected an array of numbers");
    check_range(key, v, r);
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ParamTree::texts(const std::string& key) const {
  const auto& e = at(key);
  if (!e.value.is_array()) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& x : e.value.as_array()) {
    if (!x.is_string()) fail(key, "expected an array of strings");
    out.push_back(x.as_string().str);
  }
  return out;
}

void ParamTree::set(const std::string& key, const std::string& value_text_in,
                    const std::string& file, long line) {
  auto it = entries_.find(key);
  if (it == entries_.end())
    throw InputError(fmt::format("--set {}: unknown key (see `ttdyn params CASE` for the paths)",
                                 key));
  toml::value parsed;
  try {
    std::istringstream in("v = " + value_text_in);
    parsed = toml::find(toml::parse(in, "--set"), "v");
  } catch (const std::exception&) {
    parsed = toml::value(value_text_in);  // a bare word is a string
  }
  const auto& old = it->second.value;
  if (kind_of(old) != kind_of(parsed))
    throw InputError(fmt::format("--set {}={}: expected a {}, got a {}", key, value_text_in,
                                 kind_of(old), kind_of(parsed)));
  it->second.value = parsed;
  it->second.file = file;
  it->second.line = line;
}

void ParamTree::scale(const std::string& key, double factor) {
  auto it = entries_.find(key);
  if (it == entries_.end())
    throw InputError(fmt::format("--scale {}: unknown key (see `ttdyn params CASE` for the paths)",
                                 key));
  auto& v = it->second.value;
  auto scaled = [&](const toml::value& x) -> toml::value {
    if (x.is_floating()) return toml::value(x.as_floating() * factor);
    if (x.is_integer()) return toml::value(static_cast<double>(x.as_integer()) * factor);
    throw InputError(fmt::format("--scale {}: not a numeric parameter", key));
  };
  if (v.is_array()) {
    toml::array arr;
    for (const auto& x : v.as_array()) arr.push_back(scaled(x));
    v = toml::value(arr);
  } else {
    v = scaled(v);
  }
  it->second.file = fmt::format("--scale {}", factor);
  it->second.line = 0;
}

void ParamTree::require_all_used() const {
  std::string unknown;
  for (const auto& [k, e] : entries_)
    if (!e.used) unknown += "\n  " + harness::where(e.file, e.line, k) + ": unknown key";
  if (!unknown.empty()) throw InputError("keys that no part of the model reads:" + unknown);
}

std::string ParamTree::canonical_text() const {
  std::string s;
  for (const auto& [k, e] : entries_) s += k + "=" + value_text(e.value) + "\n";
  return s;
}

std::pair<std::string, std::string> split_assignment(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("'{}': expected key=value", arg));
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

}  // namespace ttdyn::harness
