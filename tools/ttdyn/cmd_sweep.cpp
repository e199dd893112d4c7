// ttdyn sweep run CASE [--jobs N] [--out DIR] [--set k=v]… [--scale k=f]… — runs the points of a
// case's [sweep] (speeds, formations), each an ordinary run in its own folder, reusing the points
// already complete, and writes <out>/<case-id>/sweep.csv (tools/harness/study/speed_sweep.hpp).
// ttdyn sweep list CASE — the points and whether their folders are current.
// ttdyn sweep point CASE --index I — point I alone, into the folder `sweep run` gives it (a task
// of a job array; tools/harness/study/sweep_point.hpp). Exit codes as `ttdyn run`.
// ttdyn sweep submit CASE --slurm [--partition P] [--time T] [--now] — writes a slurm job array of
// the points and a merge job that writes the table; --now submits both
// (tools/harness/study/slurm_sweep_submission.hpp).
// Exit 0; 1 when a point failed (its log named); 2 on bad input; 128 + signal when stopped.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/study/slurm_sweep_submission.hpp"
#include "tools/harness/study/speed_sweep.hpp"
#include "tools/harness/study/sweep_point.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"
#include "tools/ttdyn/this_program.hpp"

namespace ttdyn::cli::cmd_sweep {

struct Options {
  std::string case_file;
  int jobs = 1;
  std::string out = "reports/out/sweeps";
  ttdyn::cli::OverrideOptions overrides;
  long long index = -1;               // sweep point
  bool slurm = false, now = false;    // sweep submit
  std::string partition, time;        // sweep submit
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

int submit_command(const Options& o) {
  namespace st = ttdyn::harness::study;
  if (!o.slurm)
    throw ttdyn::harness::InputError(
        "sweep submit: name the engine to submit to; supported: --slurm (a slurm job array)");
  st::SlurmSubmitOptions so;
  so.sweep = sweep_options(o);
  so.partition = o.partition;
  so.time = o.time;
  st::SlurmSubmission s = st::write_slurm_sweep_scripts(so);
  std::cout << fmt::format("sweep {}: {} points as a slurm job array and a merge job\n"
                           "  array script: {}\n  merge script: {}\n",
                           s.case_id, s.points, s.array_script, s.merge_script);
  if (!o.now) {
    std::cout << "submit with:\n  " << st::slurm_submit_commands(s)
              << fmt::format("the merge job writes {}\n", s.table);
    return ttdyn::cli::exit_ok;
  }
  st::submit_slurm_sweep(s);
  std::cout << fmt::format("  array job: {}\n  merge job: {} (after every point succeeded; writes "
                           "{})\n",
                           s.array_job, s.merge_job, s.table);
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "sweep", "Speed sweeps: `sweep run CASE` runs a case's [sweep] points and merges their metrics; "
    "`sweep submit CASE --slurm` runs them as a job array on a cluster",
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
      CLI::App* submit = sub.add_subcommand(
          "submit", "write batch scripts that run the points as a job array and then merge "
                    "them (sweep run), and the commands that submit them; --now submits");
      for (CLI::App* s : {run, list, point, submit}) {
        s->add_option("case", opt->case_file, "case file (TOML) or case id")->required();
        s->add_option("--out", opt->out, "sweeps folder (default reports/out/sweeps)");
        opt->overrides.add_to(*s);
      }
      run->add_option("--jobs", opt->jobs, "points run at once, each its own process")
          ->check(CLI::Range(1, 64));
      point->add_option("--index", opt->index, "the point's index: 0 for the first")->required();
      submit->add_flag("--slurm", opt->slurm, "submit to slurm (the only engine supported)");
      submit->add_option("--partition", opt->partition, "slurm partition (default: the cluster's)");
      submit->add_option("--time", opt->time,
                         "time limit of each job, e.g. 30 or 1:00:00 (default: the partition's)");
      submit->add_flag("--now", opt->now,
                       "submit with sbatch at once (the merge depending on the array) and print "
                       "the job ids");
      return [opt, run, list, point, submit]() -> int {
        if (run->parsed()) return run_command(*opt);
        if (list->parsed()) return list_command(*opt);
        if (point->parsed()) return point_command(*opt);
        if (submit->parsed()) return submit_command(*opt);
        return ttdyn::cli::exit_bad_input;
      };
    });

}  // namespace ttdyn::cli::cmd_sweep
