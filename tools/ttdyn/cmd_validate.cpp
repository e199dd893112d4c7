// ttdyn validate CASE… — schema and parameter check of case files (no time loop): each case with
// every variant it declares, or one FILE@VARIANT.
#include <iostream>
#include <memory>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_validate {

struct Options {
  std::vector<std::string> cases;
};

const bool registered = ttdyn::cli::register_command(
    "validate", "Check case files: schema, parameter ranges, time-step stability (no run)",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto opt = std::make_shared<Options>();
      sub.add_option("cases", opt->cases, "case files (TOML), each with its variants; FILE@VARIANT for one")->required();
      return [opt]() -> int {
        int rc = ttdyn::cli::exit_ok;
        for (const auto& arg : opt->cases) {
          try {
            for (const auto& spec : ttdyn::harness::expand_variants(arg)) {
              const auto c = ttdyn::harness::load_case(spec);
              ttdyn::harness::validate_case(c);
              std::cout << spec << ": ok (" << c.id << ", kind " << c.kind << ")\n";
            }
          } catch (const ttdyn::harness::InputError& e) {
            std::cerr << "ttdyn: error: " << e.what() << "\n";
            rc = ttdyn::cli::exit_bad_input;
          }
        }
        return rc;
      };
    });

}  // namespace ttdyn::cli::cmd_validate
