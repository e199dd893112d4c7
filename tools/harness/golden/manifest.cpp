#include "tools/harness/golden/manifest.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml.hpp>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/utf8_text.hpp"

namespace ttdyn::harness::golden {
namespace {

[[noreturn]] void bad(const std::string& file, const toml::value& v, const std::string& key,
                      const std::string& what) {
  throw InputError(where(file, static_cast<long>(v.location().line()), key) + ": " + what);
}

void only_keys(const std::string& file, const toml::value& table, const std::string& prefix,
               const std::set<std::string>& allowed) {
  for (const auto& [k, v] : table.as_table())
    if (!allowed.count(k))
      bad(file, v, prefix + k, "unknown key (expected one of the documented manifest keys)");
}

const toml::value* lookup(const toml::value& table, const std::string& key) {
  const auto& t = table.as_table();
  const auto it = t.find(key);
  return it == t.end() ? nullptr : &it->second;
}

std::string text(const std::string& file, const toml::value& table, const std::string& prefix,
                 const std::string& key, bool required) {
  const toml::value* v = lookup(table, key);
  if (!v) {
    if (required) bad(file, table, prefix + key, "missing (a string is required)");
    return {};
  }
  if (!v->is_string()) bad(file, *v, prefix + key, "expected a string");
  return v->as_string().str;
}

double number(const std::string& file, const toml::value& table, const std::string& prefix,
              const std::string& key, bool required, double fallback) {
  const toml::value* v = lookup(table, key);
  if (!v) {
    if (required) bad(file, table, prefix + key, "missing (a number is required)");
    return fallback;
  }
  if (v->is_floating()) return v->as_floating();
  if (v->is_integer()) return static_cast<double>(v->as_integer());
  bad(file, *v, prefix + key, "expected a number");
}

// An override's reason: a non-empty string (a tolerance nobody can explain is not kept).
std::string reason(const std::string& file, const toml::value& table, const std::string& prefix) {
  const std::string r = text(file, table, prefix, "reason", false);
  if (!lookup(table, "reason"))
    bad(file, table, prefix + "reason",
        "missing: a listed tolerance overrides the default and must say why (reason = \"…\")");
  if (r.find_first_not_of(" \t") == std::string::npos)
    bad(file, *lookup(table, "reason"), prefix + "reason", "empty: say why the default does not do");
  return r;
}

double non_negative(const std::string& file, const toml::value& table, const std::string& prefix,
                    const std::string& key, bool required, double fallback) {
  const double x = number(file, table, prefix, key, required, fallback);
  if (!(x >= 0.0)) bad(file, *lookup(table, key), prefix + key, "must be >= 0");
  return x;
}

const toml::array& array_of_tables(const std::string& file, const toml::value& root,
                                   const std::string& key) {
  static const toml::array empty;
  const toml::value* v = lookup(root, key);
  if (!v) return empty;
  if (!v->is_array()) bad(file, *v, key, "expected an array of tables ([[" + key + "]])");
  for (const auto& e : v->as_array())
    if (!e.is_table()) bad(file, e, key, "expected an array of tables ([[" + key + "]])");
  return v->as_array();
}

// TOML basic string with the escapes it needs.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The shortest text that round-trips the double exactly (fmt's default); TOML needs a '.' or an
// exponent in a float.
std::string real(double x) {
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

toml::value parse_toml(const std::string& body, const std::string& file) {
  try {
    std::istringstream in(body);
    return toml::parse(in, file);
  } catch (const toml::syntax_error& e) {
    throw InputError(where(file, static_cast<long>(e.location().line()), "") +
                     ": TOML syntax error: " + e.what());
  } catch (const std::exception& e) {
    throw InputError(file + ": " + e.what());
  }
}

long line_of(const toml::value& v) { return static_cast<long>(v.location().line()); }

GoldenInfo golden_info(const std::string& file, const toml::value& g) {
  GoldenInfo i;
  i.case_id = text(file, g, "golden.", "case", true);
  i.case_path = text(file, g, "golden.", "case_path", false);
  i.case_hash = text(file, g, "golden.", "case_hash", true);
  i.params_hash = text(file, g, "golden.", "params_hash", false);
  i.git_revision = text(file, g, "golden.", "git_revision", false);
  i.compiler = text(file, g, "golden.", "compiler", false);
  i.build_type = text(file, g, "golden.", "build_type", false);
  i.date = text(file, g, "golden.", "date", false);
  i.dt = non_negative(file, g, "golden.", "dt", true, 0.0);
  if (const std::string scheme = text(file, g, "golden.", "scheme", false); !scheme.empty())
    i.scheme = scheme;
  i.series_rows = static_cast<long>(non_negative(file, g, "golden.", "series_rows", false, 0.0));
  i.series_rate = non_negative(file, g, "golden.", "series_rate", false, 0.0);
  i.series_decimation =
      static_cast<long>(non_negative(file, g, "golden.", "series_decimation", false, 0.0));
  i.series_filter = text(file, g, "golden.", "series_filter", false);
  if (const toml::value* v = lookup(g, "series")) {
    if (!v->is_boolean()) bad(file, *v, "golden.series", "expected true or false");
    i.series = v->as_boolean();
  }
  return i;
}

// A channel's bands = [[lo, hi], ...]: numbers, lo < hi.
std::vector<std::pair<double, double>> band_list(const std::string& file, const toml::value& b,
                                                 const std::string& p) {
  if (!b.is_array()) bad(file, b, p + "bands", "expected [[lo, hi], ...]");
  std::vector<std::pair<double, double>> out;
  for (const auto& band : b.as_array()) {
    if (!band.is_array() || band.as_array().size() != 2)
      bad(file, band, p + "bands", "each band is [lo, hi]");
    double lohi[2];
    for (int j = 0; j < 2; ++j) {
      const auto& e = band.as_array()[static_cast<std::size_t>(j)];
      if (e.is_floating()) lohi[j] = e.as_floating();
      else if (e.is_integer()) lohi[j] = static_cast<double>(e.as_integer());
      else bad(file, e, p + "bands", "band edges must be numbers");
    }
    if (!(lohi[1] > lohi[0])) bad(file, band, p + "bands", "a band needs lo < hi");
    out.emplace_back(lohi[0], lohi[1]);
  }
  return out;
}

// One [[channel]] table (p: "channel[k]."); records the line of its name in m.key_lines.
ChannelOverride channel_override(const std::string& file, const toml::value& c,
                                 const std::string& p, GoldenManifest& m) {
  only_keys(file, c, p, {"name", "norm", "tolerance", "significant", "bands", "reason"});
  ChannelOverride o;
  ChannelTolerance& t = o.tolerance;
  t.channel = text(file, c, p, "name", true);
  m.key_lines[p + "name"] = line_of(*lookup(c, "name"));
  const std::string norm = text(file, c, p, "norm", true);
  const auto parsed = parse_norm(norm);
  if (!parsed) bad(file, *lookup(c, "norm"), p + "norm", "unknown norm '" + norm + "' (expected " +
                                                          norm_names() + ")");
  t.norm = *parsed;
  t.tolerance = number(file, c, p, "tolerance", true, 0.0);
  // 0 would demand bit-identity with a golden that the CSV has rounded to 11 digits.
  if (!(t.tolerance > 0.0)) bad(file, *lookup(c, "tolerance"), p + "tolerance", "must be > 0");
  t.significant = number(file, c, p, "significant", false, 0.1);
  if (!(t.significant > 0.0 && t.significant <= 1.0))
    bad(file, *lookup(c, "significant"), p + "significant", "must be in (0, 1]");
  if (const toml::value* b = lookup(c, "bands")) t.bands = band_list(file, *b, p);
  if (t.norm == Norm::band_db && t.bands.empty())
    bad(file, c, p + "bands", "band-db needs bands = [[lo, hi], ...]");
  o.reason = reason(file, c, p);
  return o;
}

// One [[metric]] table (p: "metric[k]."); records the line of its name in m.key_lines and refuses
// a name m already holds.
MetricOverride metric_override(const std::string& file, const toml::value& c,
                               const std::string& p, GoldenManifest& m) {
  only_keys(file, c, p, {"name", "abs", "rel", "reason"});
  MetricOverride o;
  MetricTolerance& t = o.tolerance;
  t.name = text(file, c, p, "name", true);
  m.key_lines[p + "name"] = line_of(*lookup(c, "name"));
  t.abs = non_negative(file, c, p, "abs", false, 0.0);
  t.rel = non_negative(file, c, p, "rel", false, 0.0);
  if (!lookup(c, "abs") && !lookup(c, "rel"))
    bad(file, c, p + "abs", "a metric needs abs and/or rel");
  if (t.abs == 0.0 && t.rel == 0.0)
    bad(file, c, p + "abs", "abs and rel are both 0: the tolerance must be > 0");
  if (m.metric_override(t.name)) bad(file, c, p + "name", "duplicate metric '" + t.name + "'");
  o.reason = reason(file, c, p);
  return o;
}

}  // namespace

std::vector<ChannelOverride> GoldenManifest::channel_overrides(const std::string& name) const {
  std::vector<ChannelOverride> out;
  for (const auto& c : channels)
    if (c.tolerance.channel == name) out.push_back(c);
  return out;
}

std::string GoldenManifest::place(const std::string& key) const {
  const auto it = key_lines.find(key);
  return where(file, it == key_lines.end() ? 0 : it->second, key);
}

const MetricOverride* GoldenManifest::metric_override(const std::string& name) const {
  for (const auto& m : metrics)
    if (m.tolerance.name == name) return &m;
  return nullptr;
}

GoldenManifest parse_manifest(const std::string& body, const std::string& file) {
  require_utf8(body, file);  // before the TOML reader (utf8_text.hpp)
  const toml::value root = parse_toml(body, file);
  only_keys(file, root, "", {"golden", "channel", "metric"});
  const toml::value* g = lookup(root, "golden");
  if (!g || !g->is_table()) throw InputError(file + ": golden: missing [golden] table");
  only_keys(file, *g, "golden.",
            {"case", "case_path", "case_hash", "params_hash", "git_revision", "compiler",
             "build_type", "date", "dt", "scheme", "series_rows", "series_rate",
             "series_decimation", "series_filter", "series"});

  GoldenManifest m;
  m.file = file;
  for (const auto& [k, v] : g->as_table()) m.key_lines["golden." + k] = line_of(v);
  m.info = golden_info(file, *g);
  std::size_t k = 0;
  for (const auto& c : array_of_tables(file, root, "channel"))
    m.channels.push_back(channel_override(file, c, fmt::format("channel[{}].", k++), m));
  k = 0;
  for (const auto& c : array_of_tables(file, root, "metric"))
    m.metrics.push_back(metric_override(file, c, fmt::format("metric[{}].", k++), m));
  return m;
}

GoldenManifest read_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open golden manifest");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_manifest(s.str(), path);
}

std::string manifest_text(const GoldenManifest& m) {
  const auto& i = m.info;
  std::string s;
  s += "# Golden outputs of one verification case (docs/model.md §11). Written by `ttdyn golden update`.\n"
       "# Every channel and metric is gated at its default (tools/harness/golden/README.md) unless\n"
       "# listed here with its reason; listed ones are kept by the next update while they exist.\n"
       "# Review changes to this folder like code.\n";
  s += "[golden]\n";
  s += fmt::format("case = {}\n", quoted(i.case_id));
  s += fmt::format("case_path = {}\n", quoted(i.case_path));
  s += fmt::format("case_hash = {}\n", quoted(i.case_hash));
  s += fmt::format("params_hash = {}\n", quoted(i.params_hash));
  s += fmt::format("git_revision = {}\n", quoted(i.git_revision));
  s += fmt::format("compiler = {}\n", quoted(i.compiler));
  s += fmt::format("build_type = {}\n", quoted(i.build_type));
  s += fmt::format("date = {}\n", quoted(i.date));
  s += fmt::format("dt = {}  # solver step [s]\n", real(i.dt));
  s += fmt::format("scheme = {}  # run.scheme (docs/model.md §8)\n", quoted(i.scheme));
  s += fmt::format("series_rows = {}\n", i.series_rows);
  s += fmt::format("series_rate = {}  # rows per unit of the abscissa\n", real(i.series_rate));
  s += fmt::format("series_decimation = {}  # solver steps per row\n", i.series_decimation);
  if (!i.series_filter.empty()) s += fmt::format("series_filter = {}\n", quoted(i.series_filter));
  if (!i.series) s += "series = false  # metrics only: no series.csv (the case's [golden] series)\n";
  for (const auto& [c, why] : m.channels) {
    s += "\n[[channel]]\n";
    s += fmt::format("name = {}\n", quoted(c.channel));
    s += fmt::format("norm = {}\n", quoted(std::string(norm_name(c.norm))));
    s += fmt::format("tolerance = {}\n", real(c.tolerance));
    if (c.norm == Norm::max_rel || c.significant != 0.1)
      s += fmt::format("significant = {}\n", real(c.significant));
    if (!c.bands.empty()) {
      s += "bands = [";
      for (std::size_t b = 0; b < c.bands.size(); ++b)
        s += fmt::format("{}[{}, {}]", b ? ", " : "", real(c.bands[b].first),
                         real(c.bands[b].second));
      s += "]\n";
    }
    s += fmt::format("reason = {}\n", quoted(why));
  }
  for (const auto& [t, why] : m.metrics) {
    s += "\n[[metric]]\n";
    s += fmt::format("name = {}\n", quoted(t.name));
    s += fmt::format("abs = {}\n", real(t.abs));
    s += fmt::format("rel = {}\n", real(t.rel));
    s += fmt::format("reason = {}\n", quoted(why));
  }
  return s;
}

}  // namespace ttdyn::harness::golden
