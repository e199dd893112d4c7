// ttdyn golden update CASE… — regenerate golden folders (docs/model.md §11). Explicit and separate from
// `check`: it runs each case and writes golden/<case-id>/ anew (temporary folder, then rename),
// keeping the manifest's overrides (with their reasons) of channels that still exist. Review the
// diff like code; CI never runs this. With --from-runs DIR it runs nothing: each case's folder is
// made from the completed run folder DIR/<case-id>/ (as `ttdyn paper` and `sweep run` leave them),
// which must be current by the rule a sweep reuses a folder by (tools/harness/run/run_folder.hpp);
// one that is missing, incomplete or stale is bad input (exit 2, every such folder named) and no
// golden folder is written. A case with [golden] series = false gets metrics.csv and the manifest
// only. `ttdyn golden tolerances CASE…` lists what a folder's gate checks — every channel and
// metric, at its default or its override — without running anything.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/run/run_folder.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_golden {

namespace g = ttdyn::harness::golden;
using ttdyn::harness::LoadedCase;
using ttdyn::harness::RunOutput;

struct Options {
  std::vector<std::string> cases;
  std::string golden;
  std::string from_runs;  // "" : run each case
};

// Each case with its variants (a sweep case: its points), or one FILE@VARIANT.
std::vector<std::string> expanded_specs(const Options& o) {
  std::vector<std::string> specs;
  for (const auto& arg : o.cases)
    for (const auto& v : ttdyn::harness::expand_variants(g::resolve_case_path(arg)))
      specs.push_back(v);
  return specs;
}

std::string run_folder_of(const Options& o, const LoadedCase& c) {
  return ttdyn::harness::contained_path(o.from_runs, c.id, "case id");
}

// --from-runs: every case's run folder current, or bad input naming each one that is not, before
// any golden folder is written.
void require_current_run_folders(const Options& o, const std::vector<std::string>& specs) {
  std::string refused;
  for (const auto& spec : specs) {
    const LoadedCase c = ttdyn::harness::load_case(spec);
    const std::string folder = run_folder_of(o, c);
    const std::string why = ttdyn::harness::why_run_folder_is_not_current(c, folder);
    if (!why.empty()) refused += fmt::format("\n  {}/: {}", folder, why);
  }
  if (!refused.empty())
    throw ttdyn::harness::InputError(fmt::format(
        "golden update --from-runs {}: not every case has a current run folder (complete, and "
        "made by this revision from the case file and parameters as they are now); no golden "
        "folder written:{}",
        o.from_runs, refused));
}

// The run a golden folder is made from: the case run now, or read back from its run folder.
RunOutput obtain_run(const Options& o, const LoadedCase& c) {
  if (o.from_runs.empty()) return ttdyn::harness::run_case(c);
  RunOutput run = ttdyn::harness::read_run_folder(run_folder_of(o, c), c.golden_series);
  run.info.case_id = c.id;      // as a run of the case loaded here would name it
  run.info.case_path = c.path;
  return run;
}

// For the reviewer: what the new folder changes against the one it replaces.
void compare_with_previous(const std::string& old_dir, const LoadedCase& c, const RunOutput& run) {
  if (!std::filesystem::exists(old_dir + "/manifest.toml")) return;
  try {
    g::GoldenFolder old = g::read_golden(old_dir);
    if (!c.golden_series) old.channel_checks.clear();  // the new folder keeps no series
    const auto cmp = g::compare_with_golden(old, run);
    std::cout << fmt::format("{}: against the previous golden folder {} of {} checks move beyond "
                             "their tolerance\n",
                             c.id, cmp.failures(), cmp.checks.size());
    for (const auto& r : cmp.checks)
      if (!r.pass) std::cout << "  " << r.message << "\n";
  } catch (const ttdyn::harness::InputError& e) {
    std::cout << c.id << ": previous golden folder not comparable: " << e.what() << "\n";
  }
}

int update_command(const Options& o) {
  ttdyn::harness::install_interruption_handlers();
  const std::string root = o.golden.empty() ? g::default_golden_root() : o.golden;
  const std::vector<std::string> specs = expanded_specs(o);
  if (!o.from_runs.empty()) require_current_run_folders(o, specs);
  std::size_t written = 0;
  // On a signal: the folders written so far are whole, this one and the rest untouched.
  const auto stopped = [&](const ttdyn::harness::Interrupted& e, const std::string& spec) {
    return ttdyn::harness::Interrupted(
        e.signal(), fmt::format("{}: {}; {} of {} golden folders written, the others untouched",
                                spec, e.what(), written, specs.size()));
  };
  for (const auto& spec : specs) {
    const auto c = ttdyn::harness::load_case(spec);
    RunOutput run;
    try {
      ttdyn::harness::throw_if_interrupted("before the run");
      run = obtain_run(o, c);
      // Not started once the caller asked to stop, even for a run that completed.
      ttdyn::harness::throw_if_interrupted("after the run, before its golden folder");
    } catch (const ttdyn::harness::Interrupted& e) {
      throw stopped(e, spec);
    }
    compare_with_previous(g::golden_dir(root, c.id), c, run);
    const std::string dir = g::write_golden_folder(
        run, root, c.golden_series ? g::GoldenSeries::kept : g::GoldenSeries::left_out);
    ++written;
    const std::string source = o.from_runs.empty()
                                   ? fmt::format("revision {}", run.info.git_revision)
                                   : fmt::format("the run folder {}/ (revision {})",
                                                 run_folder_of(o, c), run.info.git_revision);
    const std::string content =
        c.golden_series ? fmt::format("{} rows x {} channels, {} metrics", run.series.rows(),
                                      run.series.channels.size(), run.metrics.channels.size())
                        : fmt::format("metrics only: {} metrics", run.metrics.channels.size());
    std::cout << fmt::format("{}: wrote {}/ ({}) from {}; review it before committing\n", c.id,
                             dir, content, source)
              << std::flush;  // one line per case as it completes, also into a pipe or log
  }
  return ttdyn::cli::exit_ok;
}

int tolerances_command(const Options& o) {
  const std::string root = o.golden.empty() ? g::default_golden_root() : o.golden;
  for (const auto& spec : expanded_specs(o)) {
    const std::string id = ttdyn::harness::load_case(spec).id;
    std::cout << "# " << id << "\n" << g::checks_text(g::read_golden(g::golden_dir(root, id)));
  }
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "golden",
    "Golden outputs: `golden update CASE…` regenerates golden/<case-id>/, `golden tolerances "
    "CASE…` lists what it checks",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.require_subcommand(1);
      CLI::App* update = sub.add_subcommand(
          "update", "run cases and write their golden folders anew (keeps edited tolerances)");
      update->add_option("cases", opt->cases,
                         "case files (TOML) or case ids, each with all its variants; "
                         "FILE@VARIANT for one")
          ->required();
      update->add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      update->add_option("--from-runs", opt->from_runs,
                         "run nothing: take each case's completed, current run folder "
                         "DIR/<case-id>/ (e.g. <out>/paper/runs/); exit 2 naming any that is "
                         "missing, incomplete or stale");
      CLI::App* tolerances = sub.add_subcommand(
          "tolerances", "list every check of golden folders: channel / metric, norm, tolerance, "
                        "default or override and its reason");
      tolerances->add_option("cases", opt->cases,
                             "case files (TOML) or case ids, each with all its variants; "
                             "FILE@VARIANT for one")
          ->required();
      tolerances->add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      return [opt, update, tolerances]() -> int {
        if (tolerances->parsed()) return tolerances_command(*opt);
        if (update->parsed()) return update_command(*opt);
        return ttdyn::cli::exit_bad_input;
      };
    });

}  // namespace ttdyn::cli::cmd_golden
