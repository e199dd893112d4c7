#include "tools/harness/run/run_folder.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <toml.hpp>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/run/run_case.hpp"

namespace ttdyn::harness {
namespace fs = std::filesystem;
namespace {

// What differs between the run's provenance and the case's now ("" when nothing does).
std::string staleness(const LoadedCase& c, const toml::value& run) {
  const auto field = [&run](const char* key) { return toml::find<std::string>(run, key); };
  if (field("case_hash") != c.case_hash)
    return fmt::format("stale: made from another version of the case file (case hash {}, now {})",
                       field("case_hash"), c.case_hash);
  if (field("params_hash") != c.params_hash)
    return fmt::format("stale: made with other resolved parameters (parameter hash {}, now {})",
                       field("params_hash"), c.params_hash);
  if (field("git_revision") != git_revision())
    return fmt::format("stale: made by revision {}, this program's source tree is at {}",
                       field("git_revision"), git_revision());
  return {};
}

}  // namespace

std::string why_run_folder_is_not_current(const LoadedCase& c, const std::string& folder) {
  const fs::path dir(folder);
  if (!fs::is_directory(dir)) return "missing: no such folder";
  for (const char* f : {"run.toml", "series.csv", "metrics.csv"})
    if (!fs::is_regular_file(dir / f)) return fmt::format("missing: no {}", f);
  try {
    const auto t = toml::parse((dir / "run.toml").string());
    const auto& run = toml::find(t, "run");
    if (!toml::find<bool>(run, "complete"))
      return fmt::format("incomplete: run.toml says complete = false (stopped = \"{}\")",
                         toml::find_or<std::string>(run, "stopped", ""));
    return staleness(c, run);
  } catch (const std::exception& e) {
    return fmt::format("unreadable run.toml: {}", e.what());
  }
}

RunOutput read_run_folder(const std::string& folder, bool with_series) {
  const fs::path dir(folder);
  const std::string run_toml = (dir / "run.toml").string();
  RunOutput out;
  RunInfo& i = out.info;
  try {
    const auto t = toml::parse(run_toml);
    const auto& run = toml::find(t, "run");
    const auto text = [&run](const char* key) { return toml::find<std::string>(run, key); };
    i.case_id = text("case_id");
    i.case_path = text("case_path");
    i.case_hash = text("case_hash");
    i.params_hash = text("params_hash");
    i.git_revision = text("git_revision");
    i.compiler = text("compiler");
    i.build_type = text("build_type");
    i.dt = toml::find<double>(run, "dt");
    i.scheme = text("scheme");
    i.steps = toml::find<long>(run, "steps");
    i.planned_steps = i.steps;
    i.simulated_s = toml::find<double>(run, "simulated_s");
    i.wall_s = toml::find<double>(run, "wall_s");
    i.complete = toml::find<bool>(run, "complete");
    i.stopped = toml::find_or<std::string>(run, "stopped", "");
    i.decimation = toml::find_or<std::string>(run, "series_decimation", "");
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: cannot read the run's provenance: {}", run_toml, e.what()));
  }
  out.metrics = read_channel_csv((dir / "metrics.csv").string());
  if (with_series) out.series = read_channel_csv((dir / "series.csv").string());
  return out;
}

}  // namespace ttdyn::harness
