// ttdyn sweep run CASE [--jobs N] [--out DIR] [--set k=v]… [--scale k=f]… — runs the points of a
// case's [sweep] (speeds, formations), each an ordinary run in its own folder, reusing the points
// already complete, and writes <out>/<case-id>/sweep.csv (tools/harness/study/speed_sweep.hpp).
// ttdyn sweep list CASE — the points and whether their folders are current.
// ttdyn sweep point CASE --index I — point I alone, into the folder `sweep run` gives it (a task
// of a job array; tools/harness/study/sweep_point.hpp). Exit codes as `ttdyn run`.
// Exit 0; 1 when a point failed (its log named); 2 on bad input; 128 + signal when stopped.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/study/speed_sweep.hpp"
#include "tools/harness/study/sweep_point.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"
#include "tools/ttdyn/this_program.hpp"

namespace {

struct Options {
  std::string case_file;
  int jobs = 1;
  std::string out = "reports/out/sweeps";
  ttdyn::cli::OverrideOptions overrides;
  long long index = -1;               // sweep point
};

ttdyn::harness::study::SweepOptions sweep_options(const Options& o) {
  ttdyn::harness::study::SweepOptions so;
  so.case_path = ttdyn::harness::golden::resolve_case_path(o.case_file);
  so.overrides = o.overrides.overrides();
  so.out_root = o.out;
  so.jobs = o.jobs;
  so.program = ttdyn::cli::this_program();
  so.progress = &std::cerr;
  return so;
}

int run_command(const Options& o) {
  namespace st = ttdyn::harness::study;
  ttdyn::harness::install_interruption_handlers();
  const st::SweepRun r = st::run_sweep(sweep_options(o));
  if (!r.complete()) {
    std::cout << fmt::format("sweep {}: incomplete, no table written; failed points:\n", r.case_id);
    for (const auto& p : r.points)
      if (p.exit_code != 0)
        std::cout << fmt::format("  {} (exit {}): {}\n", p.point.name, p.exit_code, p.log);
    return ttdyn::cli::exit_check_failed;
  }
  std::size_t reused = 0;
  for (const auto& p : r.points) reused += p.reused ? 1 : 0;
  std::cout << fmt::format("sweep {}: {} points ({} reused); wrote {}\n", r.case_id,
                           r.points.size(), reused, r.table);
  return ttdyn::cli::exit_ok;
}

int list_command(const Options& o) {
  namespace st = ttdyn::harness::study;
  const st::SweepOptions so = sweep_options(o);
  const ttdyn::harness::LoadedCase base = st::load_sweep_case(so);
  for (const auto& r : st::sweep_layout(so, base).runs) {
    const auto c = ttdyn::harness::load_case(r.spec, so.overrides);
    std::cout << fmt::format("{}@{}\t{}\n", base.base_id, r.name,
                             st::point_is_current(c, r.folder) ? "current" : "to run");
  }
  return ttdyn::cli::exit_ok;
}

int point_command(const Options& o) {
  namespace st = ttdyn::harness::study;
  ttdyn::harness::install_interruption_handlers();
  const st::SweepPointRun r = st::run_sweep_point(sweep_options(o), o.index);
  if (r.exit_code != 0) {
    std::cout << fmt::format("point {} (index {}): exit {}; see {}\n", r.point.name, o.index,
                             r.exit_code, r.log);
    return r.exit_code;  // the run's own: 1 … 4, or 128 + signal
  }
  std::cout << fmt::format("point {} (index {}): {} {}\n", r.point.name, o.index,
                           r.reused ? "current, reused:" : "wrote", r.folder);
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "sweep", "Speed sweeps: `sweep run CASE` runs a case's [sweep] points and merges their metrics",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.require_subcommand(1);
      CLI::App* run = sub.add_subcommand(
          "run", "run the points not yet current (each `ttdyn run CASE@point`), then write "
                 "<out>/<case-id>/sweep.csv");
      CLI::App* list = sub.add_subcommand("list", "the points of a case's sweep and their state");
      CLI::App* point = sub.add_subcommand(
          "point", "run point --index I alone (0-based, in `sweep list` order) into the folder "
                   "`sweep run` gives it, reusing it when current; exit codes as `ttdyn run`");
      for (CLI::App* s : {run, list, point}) {
        s->add_option("case", opt->case_file, "case file (TOML) or case id")->required();
        s->add_option("--out", opt->out, "sweeps folder (default reports/out/sweeps)");
        opt->overrides.add_to(*s);
      }
      run->add_option("--jobs", opt->jobs, "points run at once, each its own process")
          ->check(CLI::Range(1, 64));
      point->add_option("--index", opt->index, "the point's index: 0 for the first")->required();
      return [opt, run, list, point]() -> int {
        if (run->parsed()) return run_command(*opt);
        if (list->parsed()) return list_command(*opt);
        if (point->parsed()) return point_command(*opt);
        return ttdyn::cli::exit_bad_input;
      };
    });

}  // namespace
