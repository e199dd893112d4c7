#include "tools/harness/golden/golden_folder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/utc_time.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/atomic_folder.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/io/identifier.hpp"

namespace ttdyn::harness::golden {
namespace fs = std::filesystem;
namespace {

bool same_tolerance(const ChannelTolerance& a, const ChannelTolerance& b) {
  return a.channel == b.channel && a.norm == b.norm && a.tolerance == b.tolerance &&
         a.significant == b.significant && a.bands == b.bands;
}

bool same_tolerance(const MetricTolerance& a, const MetricTolerance& b) {
  return a.name == b.name && a.abs == b.abs && a.rel == b.rel;
}

double first_value(const system::Channel& c) { return c.values.empty() ? 0.0 : c.values.front(); }

// Fills g.channel_checks and g.metric_checks: each channel's overrides, or else its default.
void work_out_checks(GoldenFolder& g) {
  for (std::size_t c = 0; c < g.series.channels.size(); ++c) {
    const auto listed = g.manifest.channel_overrides(g.series.channels[c].name);
    if (listed.empty()) g.channel_checks.push_back(default_channel_tolerance(g.series, c));
    for (const auto& o : listed) g.channel_checks.push_back(o.tolerance);
  }
  for (const auto& m : g.metrics.channels) {
    const MetricOverride* listed = g.manifest.metric_override(m.name);
    g.metric_checks.push_back(listed ? listed->tolerance
                                     : default_metric_tolerance(m.name, m.unit, first_value(m)));
  }
}

// A metrics-only folder (manifest series = false) holds metrics.csv and no series.csv: a series
// beside it would be gated by nothing, and without metrics the folder would gate nothing.
void check_metrics_only_layout(const GoldenManifest& m, const std::string& series,
                               const std::string& metrics) {
  if (fs::exists(series))
    throw InputError(fmt::format("{}: a metrics-only folder (series = false), but {} exists",
                                 m.place("golden.series"), series));
  if (!fs::exists(metrics))
    throw InputError(fmt::format("{}: a metrics-only folder (series = false) without {}",
                                 m.place("golden.series"), metrics));
  if (m.info.series_rows != 0)
    throw InputError(fmt::format("{}: {} rows in a metrics-only folder (series = false)",
                                 m.place("golden.series_rows"), m.info.series_rows));
}

}  // namespace

ChannelTolerance default_channel_tolerance(const system::ChannelTable& series, std::size_t index) {
  const auto& ch = series.channels[index];
  ChannelTolerance t;
  t.channel = ch.name;
  double peak = 0.0;
  for (double v : ch.values) peak = std::max(peak, std::abs(v));
  if (index == 0) {
    const std::size_t n = ch.values.size();
    const double interval = n >= 2 ? (ch.values.back() - ch.values.front()) / double(n - 1) : 0.0;
    t.norm = Norm::max_abs;
    // Plus the %.10e rounding of the golden CSV, 5e-11 relative, with a factor 2 of margin.
    t.tolerance = (interval > 0.0 ? default_abscissa_fraction * interval : default_zero_channel_abs) +
                  1e-10 * peak;
  } else if (peak == 0.0) {
    t.norm = Norm::max_abs;
    t.tolerance = default_zero_channel_abs;
  } else if (peak < round_off_floor(ch.unit)) {
    t.norm = Norm::max_abs;
    t.tolerance = round_off_floor(ch.unit);
  } else {
    t.norm = Norm::rms_rel;
    t.tolerance = default_rms_rel;
  }
  return t;
}

double default_level_abs_db() { return 10.0 * std::log10(1.0 + default_metric_rel); }

double round_off_floor(const std::string& unit) {
  if (unit == "m" || unit == "rad") return 1e-9;
  if (unit == "m/s" || unit == "rad/s") return 1e-7;
  if (unit == "m/s2" || unit == "rad/s2") return 1e-5;
  if (unit == "N" || unit == "N*m" || unit == "N.m" || unit == "Nm") return 1e-3;
  return 0.0;
}

MetricTolerance default_metric_tolerance(const std::string& name, const std::string& unit,
                                         double golden_value) {
  const std::string suffix = "residual";
  if (name.size() >= suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return MetricTolerance{name, std::max(default_residual_abs, 10.0 * std::abs(golden_value)), 0.0};
  // A level in dB has no scale of its own (0 dB is only the reference power): the relative
  // tolerance applies to the power it stands for, i.e. abs 10·log10(1 + rel) dB, rel 0.
  if (unit == "dB") return MetricTolerance{name, default_level_abs_db(), 0.0};
  const double floor = unit == "-" ? default_index_abs : round_off_floor(unit);
  return MetricTolerance{name, std::max(default_metric_abs, floor), default_metric_rel};
}

std::string golden_dir(const std::string& golden_root, const std::string& case_id) {
  return contained_path(golden_root, case_id, "case id");
}

bool Comparison::passed() const { return failures() == 0; }

std::size_t Comparison::failures() const {
  return static_cast<std::size_t>(
      std::count_if(checks.begin(), checks.end(), [](const CheckResult& r) { return !r.pass; }));
}

GoldenFolder read_golden(const std::string& dir) {
  GoldenFolder g;
  g.dir = dir;
  const std::string manifest = (fs::path(dir) / "manifest.toml").string();
  if (!fs::exists(manifest))
    throw InputError(manifest + ": no golden folder for this case (write one with "
                                "`ttdyn golden update CASE` and review it)");
  g.manifest = read_manifest(manifest);
  const std::string series = (fs::path(dir) / "series.csv").string();
  const std::string metrics = (fs::path(dir) / "metrics.csv").string();
  if (g.manifest.info.series) {
    g.series = read_channel_csv(series);
    if (g.series.channels.empty()) throw InputError(series + ": no columns");
  } else {
    check_metrics_only_layout(g.manifest, series, metrics);
  }
  if (fs::exists(metrics)) g.metrics = read_channel_csv(metrics);
  if (g.metrics.rows() > 1)
    throw InputError(fmt::format("{}: expected one row of metrics, found {}", metrics,
                                 g.metrics.rows()));
  // Channel names from these files name overlay and diff files and reach figure scripts.
  for (const auto& ch : g.series.channels) require_safe_channel_name(ch.name, series + ":1");
  for (const auto& ch : g.metrics.channels) require_safe_channel_name(ch.name, metrics + ":1");
  const GoldenManifest& gm = g.manifest;
  for (std::size_t k = 0; k < gm.channels.size(); ++k)
    require_safe_channel_name(gm.channels[k].tolerance.channel,
                              gm.place(fmt::format("channel[{}].name", k)));
  for (std::size_t k = 0; k < gm.metrics.size(); ++k)
    require_safe_channel_name(gm.metrics[k].tolerance.name,
                              gm.place(fmt::format("metric[{}].name", k)));
  // A truncated series.csv (rows lost at the end) is caught here: the manifest counts the rows.
  if (gm.info.series_rows > 0 && static_cast<std::size_t>(gm.info.series_rows) != g.series.rows())
    throw InputError(fmt::format("{}: {} rows, but {} has {} (truncated or replaced?)",
                                 gm.place("golden.series_rows"), gm.info.series_rows, series,
                                 g.series.rows()));
  for (std::size_t k = 0; k < gm.channels.size(); ++k)
    if (!g.series.has(gm.channels[k].tolerance.channel))
      throw InputError(fmt::format("{}: channel '{}' is in the manifest but not in {}",
                                   gm.place(fmt::format("channel[{}].name", k)),
                                   gm.channels[k].tolerance.channel, series));
  for (std::size_t k = 0; k < gm.metrics.size(); ++k)
    if (!g.metrics.has(gm.metrics[k].tolerance.name))
      throw InputError(fmt::format("{}: metric '{}' is in the manifest but not in {}",
                                   gm.place(fmt::format("metric[{}].name", k)),
                                   gm.metrics[k].tolerance.name, metrics));
  work_out_checks(g);
  return g;
}

std::string checks_text(const GoldenFolder& golden) {
  const GoldenManifest& m = golden.manifest;
  std::string s;
  const auto line = [&s](const ChannelTolerance& t, const std::string& source) {
    s += fmt::format("channel {} {} {}", t.channel, norm_name(t.norm), t.tolerance);
    if (t.norm == Norm::max_rel) s += fmt::format(" significant {}", t.significant);
    for (const auto& [lo, hi] : t.bands) s += fmt::format(" band [{}, {})", lo, hi);
    s += " " + source + "\n";
  };
  for (std::size_t c = 0; c < golden.series.channels.size(); ++c) {
    const auto listed = m.channel_overrides(golden.series.channels[c].name);
    if (listed.empty()) line(default_channel_tolerance(golden.series, c), "default");
    for (const auto& o : listed) line(o.tolerance, "override: " + o.reason);
  }
  for (const auto& t : golden.metric_checks) {
    const MetricOverride* listed = m.metric_override(t.name);
    s += fmt::format("metric {} abs {} rel {} {}\n", t.name, t.abs, t.rel,
                     listed ? "override: " + listed->reason : std::string("default"));
  }
  return s;
}

namespace {

// The series checks of compare_with_golden (a folder with a series).
void compare_channels(const GoldenFolder& golden, const RunOutput& run, Comparison& out) {
  const std::string& id = golden.manifest.info.case_id;
  const auto& gs = golden.series;
  const auto& ns = run.series;
  const auto& gx = gs.channels.front();
  const std::string x_name = gx.header();
  // Report the worst sample at the golden abscissa: it exists even when the new run is short.
  for (const auto& tol : golden.channel_checks) {
    const auto& g = gs[tol.channel];
    if (!ns.has(tol.channel)) {
      out.checks.push_back(missing_result(id, tol.channel, g.unit, false));
      continue;
    }
    const auto& n = ns[tol.channel];
    CheckResult r = compare_channel(tol, id, g.unit, x_name, gx.values, g.values, n.values);
    if (n.unit != g.unit) {
      r.pass = false;
      r.message = fmt::format("FAIL {}: channel {}: unit changed from [{}] to [{}]", id,
                              tol.channel, g.unit, n.unit);
    }
    out.checks.push_back(std::move(r));
  }
  for (const auto& c : ns.channels)
    if (!gs.has(c.name))
      out.notes.push_back(fmt::format("{}: new channel {} is not in the golden folder: not "
                                      "compared (`ttdyn golden update` adds it)", id, c.name));
}

}  // namespace

Comparison compare_with_golden(const GoldenFolder& golden, const RunOutput& run) {
  Comparison out;
  const std::string& id = golden.manifest.info.case_id;
  if (golden.manifest.info.series) compare_channels(golden, run, out);
  else
    out.notes.push_back(fmt::format("{}: a metrics-only golden folder (series = false): the "
                                    "metrics are compared, the series not", id));
  for (const auto& tol : golden.metric_checks) {
    const auto& g = golden.metrics[tol.name];
    if (!run.metrics.has(tol.name) || run.metrics[tol.name].values.empty()) {
      out.checks.push_back(missing_result(id, tol.name, g.unit, true));
      continue;
    }
    const auto& n = run.metrics[tol.name];
    CheckResult r = compare_metric(tol, id, g.unit, g.values.at(0), n.values.front());
    if (n.unit != g.unit) {
      r.pass = false;
      r.message = fmt::format("FAIL {}: metric {}: unit changed from [{}] to [{}]", id, tol.name,
                              g.unit, n.unit);
    }
    out.checks.push_back(std::move(r));
  }
  for (const auto& c : run.metrics.channels)
    if (!golden.metrics.has(c.name))
      out.notes.push_back(fmt::format("{}: new metric {} is not in the golden folder: not "
                                      "compared", id, c.name));
  if (golden.manifest.info.scheme != run.info.scheme)
    out.notes.push_back(fmt::format("{}: the golden folder was made with run.scheme = \"{}\", this "
                                    "run uses \"{}\" (docs/model.md §8)",
                                    id, golden.manifest.info.scheme, run.info.scheme));
  if (golden.manifest.info.case_hash != run.info.case_hash)
    out.notes.push_back(fmt::format("{}: the case file changed since the golden run (hash {} → {})",
                                    id, golden.manifest.info.case_hash, run.info.case_hash));
  return out;
}

GoldenManifest make_manifest(const RunOutput& run, const GoldenManifest* previous) {
  GoldenManifest m;
  auto& i = m.info;
  const auto& r = run.info;
  i.case_id = r.case_id;
  // Stored relative to the source tree when it lies inside it, so the manifest does not depend on
  // where the repository was cloned.
  i.case_path = r.case_path;
  if (fs::path(r.case_path).is_absolute()) {
    const fs::path rel = fs::path(r.case_path).lexically_normal().lexically_relative(
        fs::path(source_dir()).lexically_normal());
    if (!rel.empty() && *rel.begin() != "..") i.case_path = rel.generic_string();
  }
  i.case_hash = r.case_hash;
  i.params_hash = r.params_hash;
  i.git_revision = r.git_revision;
  i.compiler = r.compiler;
  i.build_type = r.build_type;
  i.date = utc_now();
  i.dt = r.dt;
  i.scheme = r.scheme;
  i.series_rows = static_cast<long>(run.series.rows());
  i.series_filter = r.decimation;
  if (run.series.rows() >= 2) {
    const auto& t = run.series.channels.front().values;
    const double span = t.back() - t.front();
    if (span > 0.0) i.series_rate = static_cast<double>(t.size() - 1) / span;
    if (i.series_rate > 0.0 && r.dt > 0.0)
      i.series_decimation = std::lround(1.0 / (i.series_rate * r.dt));
  }
  if (previous) keep_overrides(*previous, run.series, run.metrics, m);
  return m;
}

void keep_overrides(const GoldenManifest& previous, const system::ChannelTable& series,
                    const system::ChannelTable& metrics, GoldenManifest& into) {
  for (std::size_t c = 0; c < series.channels.size(); ++c) {
    auto kept = previous.channel_overrides(series.channels[c].name);
    // One entry equal to the default says nothing; several replace the default together.
    if (kept.size() == 1 &&
        same_tolerance(kept.front().tolerance, default_channel_tolerance(series, c)))
      continue;
    for (auto& k : kept) into.channels.push_back(std::move(k));
  }
  for (const auto& c : metrics.channels) {
    const MetricOverride* kept = previous.metric_override(c.name);
    if (kept && !same_tolerance(kept->tolerance, default_metric_tolerance(c.name, c.unit, first_value(c))))
      into.metrics.push_back(*kept);
  }
}

std::string write_golden_folder(const RunOutput& run, const std::string& golden_root,
                                GoldenSeries series) {
  const bool with_series = series == GoldenSeries::kept;
  if (run.info.case_id.empty()) throw InputError("golden update: the run has no case id");
  if (with_series && run.series.channels.empty())
    throw InputError(run.info.case_id + ": the run has no series");
  if (!with_series && run.metrics.channels.empty())
    throw InputError(run.info.case_id + ": the run has no metrics, and its golden folder keeps "
                                        "no series ([golden] series = false): it would gate nothing");
  const system::ChannelTable none;
  for (const auto* table : {with_series ? &run.series : &none, &run.metrics})
    for (const auto& c : table->channels)
      for (std::size_t k = 0; k < c.values.size(); ++k)
        if (!std::isfinite(c.values[k]))
          throw InputError(fmt::format("{}: {} is not finite at sample {}: refusing to write it "
                                       "as golden", run.info.case_id, c.name, k));
  const fs::path dir = golden_dir(golden_root, run.info.case_id);
  const fs::path manifest_path = dir / "manifest.toml";
  GoldenManifest previous;
  const bool have_previous = fs::exists(manifest_path);
  if (have_previous) previous = read_manifest(manifest_path.string());  // bad edits: refuse

  AtomicFolder folder(dir.string());
  const fs::path tmp = folder.temporary();
  if (with_series) write_channel_csv((tmp / "series.csv").string(), run.series);
  // No metrics → no metrics.csv (an empty CSV has no header and would not read back).
  if (!run.metrics.channels.empty()) write_channel_csv((tmp / "metrics.csv").string(), run.metrics);
  // The reader computes the defaults from the CSV's %.10e values, whose abscissa differs from the
  // run's in the last digits: an override is dropped only if it equals the default the reader sees.
  GoldenManifest m = make_manifest(run, nullptr);
  if (!with_series) {  // the manifest describes the folder: no series rows in it
    m.info.series = false;
    m.info.series_rows = 0;
    m.info.series_rate = 0.0;
    m.info.series_decimation = 0;
  }
  if (have_previous)
    keep_overrides(previous,
                   with_series ? read_channel_csv((tmp / "series.csv").string())
                               : system::ChannelTable{},
                   run.metrics.channels.empty()
                       ? system::ChannelTable{}
                       : read_channel_csv((tmp / "metrics.csv").string()),
                   m);
  write_file_atomically((tmp / "manifest.toml").string(), manifest_text(m));
  folder.commit();
  return dir.string();
}

}  // namespace ttdyn::harness::golden
