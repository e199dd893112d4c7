// ttdyn golden update CASE… — regenerate golden folders (docs/model.md §11). Explicit and separate from
// `check`: it runs each case and writes golden/<case-id>/ anew (temporary folder, then rename),
// keeping the manifest's overrides (with their reasons) of channels that still exist. Review the
// diff like code; CI never runs this. `ttdyn golden tolerances CASE…` lists what a folder's gate
// checks — every channel and metric, at its default or its override — without running anything.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_golden {

struct Options {
  std::vector<std::string> cases;
  std::string golden;
};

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
      CLI::App* tolerances = sub.add_subcommand(
          "tolerances", "list every check of golden folders: channel / metric, norm, tolerance, "
                        "default or override and its reason");
      tolerances->add_option("cases", opt->cases,
                             "case files (TOML) or case ids, each with all its variants; "
                             "FILE@VARIANT for one")
          ->required();
      tolerances->add_option("--golden", opt->golden, "golden root (default <source>/golden)");
      return [opt, update, tolerances]() -> int {
        namespace g = ttdyn::harness::golden;
        if (tolerances->parsed()) {
          const std::string root = opt->golden.empty() ? g::default_golden_root() : opt->golden;
          for (const auto& arg : opt->cases)
            for (const auto& v : ttdyn::harness::expand_variants(g::resolve_case_path(arg))) {
              const std::string id = ttdyn::harness::load_case(v).id;
              std::cout << "# " << id << "\n"
                        << g::checks_text(g::read_golden(g::golden_dir(root, id)));
            }
          return ttdyn::cli::exit_ok;
        }
        if (!update->parsed()) return ttdyn::cli::exit_bad_input;
        ttdyn::harness::install_interruption_handlers();
        const std::string root = opt->golden.empty() ? g::default_golden_root() : opt->golden;
        std::vector<std::string> specs;  // each case with its variants, or one FILE@VARIANT
        for (const auto& arg : opt->cases)
          for (const auto& v : ttdyn::harness::expand_variants(g::resolve_case_path(arg)))
            specs.push_back(v);
        std::size_t written = 0;
        // On a signal: the folders written so far are whole, this one and the rest untouched.
        const auto stopped = [&](const ttdyn::harness::Interrupted& e, const std::string& spec) {
          return ttdyn::harness::Interrupted(
              e.signal(), fmt::format("{}: {}; {} of {} golden folders written, the others "
                                      "untouched",
                                      spec, e.what(), written, specs.size()));
        };
        for (const auto& spec : specs) {
          const auto c = ttdyn::harness::load_case(spec);
          ttdyn::harness::RunOutput run;
          try {
            ttdyn::harness::throw_if_interrupted("before the run");
            run = ttdyn::harness::run_case(c);
            // Not started once the caller asked to stop, even for a run that completed.
            ttdyn::harness::throw_if_interrupted("after the run, before its golden folder");
          } catch (const ttdyn::harness::Interrupted& e) {
            throw stopped(e, spec);
          }
          // For the reviewer: what the new folder changes against the one it replaces.
          const std::string old_dir = g::golden_dir(root, c.id);
          if (std::filesystem::exists(old_dir + "/manifest.toml")) {
            try {
              const auto cmp = g::compare_with_golden(g::read_golden(old_dir), run);
              std::cout << fmt::format("{}: against the previous golden folder {} of {} checks "
                                       "move beyond their tolerance\n",
                                       c.id, cmp.failures(), cmp.checks.size());
              for (const auto& r : cmp.checks)
                if (!r.pass) std::cout << "  " << r.message << "\n";
            } catch (const ttdyn::harness::InputError& e) {
              std::cout << c.id << ": previous golden folder not comparable: " << e.what() << "\n";
            }
          }
          const std::string dir = g::write_golden_folder(run, root);
          ++written;
          std::cout << fmt::format("{}: wrote {}/ ({} rows x {} channels, {} metrics) from "
                                   "revision {}; review it before committing\n",
                                   c.id, dir, run.series.rows(), run.series.channels.size(),
                                   run.metrics.channels.size(), run.info.git_revision)
                    << std::flush;  // one line per case as it completes, also into a pipe or log
        }
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_golden
