#include "tools/harness/golden/check_case.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/run/run_case.hpp"

namespace ttdyn::harness::golden {
namespace fs = std::filesystem;
namespace {

// Channel names are dotted and may hold '@' (rail.L.z@ws1): file stems keep [A-Za-z0-9_.-].
std::string file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) c = '_';
  return s;
}

void draw(CaseCheck& out, const GoldenFolder& g, const RunOutput& run, const std::string& channel,
          const std::string& dir, const std::string& title, const CheckResult* worst = nullptr) {
  const auto& gx = g.series.channels.front();
  const auto& gc = g.series[channel];
  Figure fig;
  fig.name = file_stem(channel) + ".overlay";
  fig.title = title;
  fig.xlabel = gx.header();
  fig.ylabel = gc.header();
  fig.series.push_back({"golden", gx.values, gc.values, "lines"});
  if (run.series.has(channel) && run.series.has(gx.name)) {
    const auto& nx = run.series[gx.name].values;
    const auto& nc = run.series[channel].values;
    const std::size_t n = std::min(nx.size(), nc.size());
    fig.series.push_back({"new", {nx.begin(), nx.begin() + long(n)},
                          {nc.begin(), nc.begin() + long(n)}, "lines"});
  }
  if (worst && worst->norm != "band-db" && worst->worst_index >= 0 && std::isfinite(worst->abscissa) &&
      std::isfinite(worst->new_value))
    fig.series.push_back({"worst sample (new)", {worst->abscissa}, {worst->new_value}, "points"});
  try {
    out.figures.push_back(write_figure(fig, dir));
    out.figure_titles.push_back(title);
  } catch (const std::runtime_error& e) {
    out.comparison.notes.push_back(fmt::format("{}: overlay of {} not drawn: {}", out.case_id,
                                               channel, e.what()));
  }
}

void write_diff(CaseCheck& out, const GoldenFolder& g, const RunOutput& run,
                const std::string& channel, const std::string& dir) {
  if (!run.series.has(channel)) return;
  const auto& gx = g.series.channels.front();
  const auto& gc = g.series[channel];
  const auto& nc = run.series[channel];
  const std::size_t n = std::min(gc.values.size(), nc.values.size());
  system::ChannelTable t;
  t.channels.push_back({gx.name, gx.unit, {gx.values.begin(), gx.values.begin() + long(n)}});
  t.channels.push_back({"golden", gc.unit, {gc.values.begin(), gc.values.begin() + long(n)}});
  t.channels.push_back({"new", nc.unit, {nc.values.begin(), nc.values.begin() + long(n)}});
  t.channels.push_back({"diff", gc.unit, std::vector<double>(n)});
  for (std::size_t i = 0; i < n; ++i)
    t.channels[3].values[i] = nc.values[i] - gc.values[i];
  const std::string path = (fs::path(dir) / (file_stem(channel) + ".diff.csv")).string();
  write_channel_csv(path, t);
  out.diff_files.push_back(path);
}

}  // namespace

std::string default_golden_root() { return (fs::path(source_dir()) / "golden").string(); }

std::string resolve_case_path(const std::string& arg) {
  if (fs::exists(arg)) return arg;
  CaseSpec s = split_case_spec(arg);
  if (fs::exists(s.path)) return s.text();
  const fs::path by_id = fs::path(source_dir()) / "suites" / "cases" / (s.path + ".toml");
  if (s.path.find('/') == std::string::npos && fs::exists(by_id)) {
    s.path = by_id.string();
    return s.text();
  }
  throw InputError(fmt::format("{}: no such case file (nor a case id in {}/suites/cases/)", arg,
                               source_dir()));
}

std::vector<std::string> cases_of_tier(const std::string& tier) {
  std::vector<std::string> out;
  const fs::path dir = fs::path(source_dir()) / "suites" / "cases";
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (tier.empty()) return out;
  std::vector<std::string> kept;
  for (const auto& p : out) {
    const LoadedCase c = load_case(p);
    if (std::find(c.tags.begin(), c.tags.end(), tier) != c.tags.end()) kept.push_back(p);
  }
  return kept;
}

CaseCheck check_case(const std::string& case_path, const CaseCheckOptions& opt) {
  CaseCheck out;
  out.case_path = case_path;
  const LoadedCase c = load_case(case_path, opt.overrides);
  out.case_id = c.id;
  const std::string root = opt.golden_root.empty() ? default_golden_root() : opt.golden_root;
  const std::string gdir = golden_dir(root, c.id);
  if (!fs::exists(fs::path(gdir) / "manifest.toml")) {
    CheckResult r;
    r.case_id = c.id;
    r.channel = "(golden folder)";
    r.norm = "golden";
    r.message = fmt::format("FAIL {}: no golden folder {}: create it with `ttdyn golden update {}` "
                            "and review it", c.id, gdir, case_path);
    out.comparison.checks.push_back(r);
    return out;
  }
  const GoldenFolder g = read_golden(gdir);
  const RunOutput run = run_case(c);
  out.wall_s = run.info.wall_s;
  out.comparison = compare_with_golden(g, run);
  for (const auto& o : opt.overrides)
    out.comparison.notes.push_back(fmt::format("{}: run with --{} {}={}", c.id,
                                               o.kind == Override::Kind::set ? "set" : "scale",
                                               o.key, o.value));
  if (g.manifest.info.series != c.golden_series)
    out.comparison.notes.push_back(fmt::format(
        "{}: the case's [golden] series = {} but the folder {}: `ttdyn golden update` makes it "
        "as the case says", c.id, c.golden_series,
        g.manifest.info.series ? "keeps a series" : "is metrics-only"));
  if (g.manifest.info.series_filter != run.info.decimation)
    out.comparison.notes.push_back(fmt::format(
        "{}: the golden series was recorded {}; this run's {}", c.id,
        g.manifest.info.series_filter.empty() ? "by point sampling (before docs/model.md §17)"
                                               : "as: " + g.manifest.info.series_filter,
        run.info.decimation));
  if (!opt.write_artifacts) return out;

  // Removed and rewritten below: it must be a child of <out>/check/, whatever the id says.
  const std::string dir = contained_path((fs::path(opt.out_dir) / "check").string(), c.id, "case id");
  fs::remove_all(dir);  // artifacts of an earlier check must not be mistaken for this one's
  std::vector<std::string> drawn;
  for (const auto& r : out.comparison.checks) {
    if (r.pass || r.is_metric || !g.series.has(r.channel)) continue;
    if (std::find(drawn.begin(), drawn.end(), r.channel) != drawn.end()) continue;
    drawn.push_back(r.channel);
    fs::create_directories(dir);
    write_diff(out, g, run, r.channel, dir);
    draw(out, g, run, r.channel, dir,
         fmt::format("{}: {} FAILED {} ({:.3g} > {:.3g})", c.id, r.channel, r.norm, r.value,
                     r.tolerance),
         &r);
  }
  if (opt.overlay_all) {
    std::size_t extra = 0;
    for (std::size_t k = 1; k < g.series.channels.size() && extra < opt.max_overlays; ++k) {
      const std::string& name = g.series.channels[k].name;
      if (std::find(drawn.begin(), drawn.end(), name) != drawn.end()) continue;
      drawn.push_back(name);
      ++extra;
      fs::create_directories(dir);
      draw(out, g, run, name, dir, fmt::format("{}: {} (golden vs new, passes)", c.id, name));
    }
  }
  return out;
}

std::string describe(const CaseCheck& c, bool verbose) {
  std::string s;
  for (const auto& r : c.comparison.checks)
    if (!r.pass || verbose) s += r.message + "\n";
  if (verbose || !c.passed())  // a failure's notes say what else differed (overrides, recording)
    for (const auto& n : c.comparison.notes) s += "note: " + n + "\n";
  for (const auto& d : c.diff_files) s += "  diff: " + d + "\n";
  for (const auto& f : c.figures)
    if (!c.passed()) s += "  figure: " + f.png + "\n";
  const std::size_t failed = c.comparison.failures();
  s += fmt::format("{}: {} — {} checks, {} failed (run {:.2f} s)\n", c.case_id,
                   failed == 0 ? "PASS" : "FAIL", c.comparison.checks.size(), failed, c.wall_s);
  return s;
}

}  // namespace ttdyn::harness::golden
