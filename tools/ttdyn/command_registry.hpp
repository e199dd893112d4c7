#pragma once
// Self-registering subcommands of the `ttdyn` program.
//
// Each subcommand lives in tools/ttdyn/cmd_<name>.cpp and registers itself at static-initialisation
// time. Its file-local names live in a namespace named after the file, not in an anonymous one:
// the files are merged into a few translation units (unity build, cmake/ttdyn_build_speed.cmake),
// where every file's `Options` and `registered` must stay apart.
//
//   namespace ttdyn::cli::cmd_hertz {
//   const bool registered = ttdyn::cli::register_command(
//       "hertz", "Hertz contact ellipse and approach",
//       [](CLI::App& sub) -> ttdyn::cli::Runner {
//         auto opt = std::make_shared<Options>();
//         sub.add_option("--load", opt->load, "normal load [N]")->required();
//         return [opt]() -> int { ...; return ttdyn::cli::exit_ok; };
//       });
//   }  // namespace ttdyn::cli::cmd_hertz
//
// The runner returns the exit code. Bad input is reported by throwing ttdyn::harness::InputError
// (or std::invalid_argument from the model); main() prints it and exits with exit_bad_input. A run
// that runs away throws ttdyn::harness::RunAwayError: exit_runaway.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace ttdyn::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_check_failed = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_runaway = 3;     // a run stopped by the run-away guard
inline constexpr int exit_internal_error = 4;

using Runner = std::function<int()>;
using Setup = std::function<Runner(CLI::App&)>;

struct Command {
  std::string name;
  std::string help;
  Setup setup;
};

// All registered commands (function-local static, so registration order across translation units
// does not matter).
std::vector<Command>& registry();

inline bool register_command(std::string name, std::string help, Setup setup) {
  registry().push_back(Command{std::move(name), std::move(help), std::move(setup)});
  return true;
}

}  // namespace ttdyn::cli
