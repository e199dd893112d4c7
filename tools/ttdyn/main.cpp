// ttdyn — command-line entry point. Subcommands register themselves (command_registry.hpp).
#include <algorithm>
#include <exception>
#include <iostream>
#include <map>
#include <stdexcept>

#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_output.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace ttdyn::cli

int main(int argc, char** argv) {
  using namespace ttdyn::cli;
  CLI::App app{"ttdyn — dynamics of a high-speed train coupled with a flexible ballast track.\n"
               "Exit codes: 0 ok, 1 a check failed, 2 bad input, 3 a run ran away "
               "(state not finite or a wheel-rail force/penetration beyond its bound)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ttdyn 0.1.0");

  auto& commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  std::map<CLI::App*, Runner> runners;
  for (auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    runners[sub] = c.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }

  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const ttdyn::harness::InputError& e) {
    std::cerr << "ttdyn: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ttdyn: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ttdyn::harness::RunAwayError& e) {
    std::cerr << "ttdyn: run-away: " << e.what() << "\n";
    return exit_runaway;
  } catch (const std::exception& e) {
    std::cerr << "ttdyn: internal error: " << e.what() << "\n";
    return exit_internal_error;
  }
  return exit_bad_input;
}
