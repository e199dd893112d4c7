// ttdyn — command-line entry point. Subcommands register themselves (command_registry.hpp).
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/run/run_output.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace ttdyn::cli

namespace {

// A signal that arrived after the command's last poll: its work is done and written, but the
// caller asked it to stop, so the exit status says so as the shell's would.
int exit_code_after(int code) {
  const int sig = ttdyn::harness::interruption_signal();
  if (sig == 0 || code == ttdyn::harness::interruption_exit_code(sig)) return code;
  std::cerr << "ttdyn: " << ttdyn::harness::signal_name(sig)
            << " received after the last output was written\n";
  return ttdyn::harness::interruption_exit_code(sig);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ttdyn::cli;
  ttdyn::harness::ignore_file_size_signal();
  CLI::App app{"ttdyn — dynamics of a high-speed train coupled with a flexible ballast track.\n"
               "Exit codes: 0 ok, 1 a check failed, 2 bad input or an output that cannot be "
               "written (the message names the path), 3 a run ran away (state not finite or a "
               "wheel-rail force/penetration beyond its bound), 130 / 143 stopped by SIGINT / "
               "SIGTERM (run, check, golden update, report: within a second; every file is "
               "written whole or not at all, run.toml says complete = false)."};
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
      if (sub->parsed()) return exit_code_after(run());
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
  } catch (const ttdyn::harness::OutputError& e) {
    std::cerr << "ttdyn: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {  // names the path(s)
    std::cerr << "ttdyn: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ttdyn::harness::Interrupted& e) {
    std::cerr << "ttdyn: interrupted: " << e.what() << "\n";
    return ttdyn::harness::interruption_exit_code(e.signal());
  } catch (const std::exception& e) {
    std::cerr << "ttdyn: internal error: " << e.what() << "\n";
    return exit_internal_error;
  }
  return exit_bad_input;
}
