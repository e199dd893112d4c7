// ttdyn run CASE --out DIR — run one case and write series.csv, metrics.csv and run.toml. A run
// stopped by the run-away guard writes what it recorded (run.toml: complete = false) and exits 3;
// one stopped by SIGINT/SIGTERM likewise, with exit 130/143.
#include <unistd.h>

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/ttdyn/case_options.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_run {

struct Options {
  std::string case_path;
  std::string out;
  ttdyn::cli::OverrideOptions overrides;
  bool json = false;
};

const bool registered = ttdyn::cli::register_command(
    "run", "Run a case and write its channels, metrics and provenance to a folder",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("case", opt->case_path, "case file (TOML)")->required();
      sub.add_option("--out", opt->out, "output folder (default reports/out/runs/<case-id>)");
      sub.add_flag("--json", opt->json, "print the run summary as JSON");
      opt->overrides.add_to(sub);
      return [opt]() -> int {
        ttdyn::harness::install_interruption_handlers();
        const auto c = ttdyn::harness::load_case(opt->case_path, opt->overrides.overrides());
        ttdyn::harness::RunOptions ro;
        ro.progress = isatty(STDERR_FILENO) != 0;
        const std::string dir = opt->out.empty() ? "reports/out/runs/" + c.id : opt->out;
        ttdyn::harness::RunOutput run;
        try {
          run = ttdyn::harness::run_case(c, ro);
        } catch (const ttdyn::harness::RunAwayError& e) {
          // Keep what was recorded up to the run-away (run.toml: complete = false).
          ttdyn::harness::write_run_folder(e.partial, dir);
          std::cerr << "ttdyn: run-away: " << e.what() << "\n  partial output in " << dir
                    << "/ (series.csv, metrics.csv, run.toml with complete = false)\n";
          return ttdyn::cli::exit_runaway;
        } catch (const ttdyn::harness::RunInterrupted& e) {
          ttdyn::harness::write_run_folder(e.partial, dir);
          std::cerr << "ttdyn: interrupted: " << e.what() << "\n  partial output in " << dir
                    << "/ (run.toml with complete = false)\n";
          return ttdyn::harness::interruption_exit_code(e.signal());
        }
        ttdyn::harness::write_run_folder(run, dir);
        const auto& i = run.info;
        if (opt->json) {
          std::cout << fmt::format(
              "{{\"case\": \"{}\", \"out\": \"{}\", \"dt\": {:.6e}, \"steps\": {}, "
              "\"simulated_s\": {:.6f}, \"wall_s\": {:.6f}}}\n",
              i.case_id, dir, i.dt, i.steps, i.simulated_s, i.wall_s);
        } else {
          std::cout << fmt::format("{}: {} steps of {:.3e} s ({:.3f} s simulated) in {:.3f} s; "
                                   "wrote {}/series.csv, metrics.csv, run.toml\n",
                                   i.case_id, i.steps, i.dt, i.simulated_s, i.wall_s, dir);
          for (const auto& m : run.metrics.channels)
            std::cout << fmt::format("  {} = {:.6e} {}\n", m.name, m.values.at(0), m.unit);
          for (const auto& [key, value] : i.diagnostics)
            std::cout << fmt::format("  diagnostic {} = {}\n", key, value);
        }
        return ttdyn::cli::exit_ok;
      };
    });

}  // namespace ttdyn::cli::cmd_run
