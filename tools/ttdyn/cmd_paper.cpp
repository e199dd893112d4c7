// ttdyn paper [--quick] [--jobs N] [--out DIR] — runs (or reuses) every case behind the paper's
// figures and claims and writes <out>/paper/index.html (tools/harness/report/paper_report.hpp).
// Exit 0 when every run completed (a claim that does not hold is a finding on the page, not a
// failure); 1 when a run failed (its log is named); 2 on bad input; 128 + signal when stopped.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/report/paper_report.hpp"
#include "tools/ttdyn/command_registry.hpp"
#include "tools/ttdyn/this_program.hpp"

namespace ttdyn::cli::cmd_paper {

struct Options {
  bool quick = false;
  int jobs = 1;
  std::string out = "reports/out";
};

const bool registered = ttdyn::cli::register_command(
    "paper", "Run every case behind the paper's figures and claims; write <out>/paper/index.html",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_flag("--quick", opt->quick, "the quick variants (minutes) instead of the full cases");
      sub.add_option("--jobs", opt->jobs, "runs at once, each its own process")
          ->check(CLI::Range(1, 64));
      sub.add_option("--out", opt->out, "output folder (default reports/out)");
      return [opt]() -> int {
        ttdyn::harness::install_interruption_handlers();
        ttdyn::harness::report::PaperOptions po;
        po.quick = opt->quick;
        po.jobs = opt->jobs;
        po.out_dir = opt->out;
        po.program = ttdyn::cli::this_program();
        po.progress = &std::cerr;
        const auto r = ttdyn::harness::report::build_paper(po);
        for (const auto& [part, s] : r.part_wall_s)
          std::cout << fmt::format("paper: {}: {:.0f} s\n", part, s);
        std::cout << fmt::format("paper: {} ({} runs, {} failed)\n", r.index_html, r.runs,
                                 r.failed_runs);
        return r.complete() ? ttdyn::cli::exit_ok : ttdyn::cli::exit_check_failed;
      };
    });

}  // namespace ttdyn::cli::cmd_paper
