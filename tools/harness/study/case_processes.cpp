#include "tools/harness/study/case_processes.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/run/run_folder.hpp"

extern char** environ;

namespace ttdyn::harness::study {

bool point_is_current(const LoadedCase& c, const std::string& folder) {
  return why_run_folder_is_not_current(c, folder).empty();
}

namespace {

// Starts `ttdyn run SPEC --out <folder> [overrides]` with its output in the log.
pid_t start_run(const CaseProcessOptions& o, const CaseProcess& r) {
  std::vector<std::string> args{o.program, "run", r.spec, "--out", r.folder};
  for (const auto& ov : o.overrides) {
    args.push_back(ov.kind == Override::Kind::set ? "--set" : "--scale");
    args.push_back(ov.key + "=" + ov.value);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, o.program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0)
    throw InputError(fmt::format("{}: cannot start {}: {}", o.label, o.program, std::strerror(err)));
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

// Runs the pending points, `jobs` at a time; on SIGINT/SIGTERM passes the signal to the running
// ones, waits for them (they write their partial folders) and throws Interrupted.
void run_pending(const CaseProcessOptions& o, const std::vector<CaseProcess*>& pending,
                 std::size_t total, std::size_t& finished) {
  using clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<CaseProcess*, clock::time_point>> running;
  std::size_t next = 0;
  const auto jobs = static_cast<std::size_t>(std::max(1, o.jobs));
  int forwarded = 0;
  while (next < pending.size() || !running.empty()) {
    const int sig = interruption_signal();
    if (sig != 0 && forwarded == 0) {
      for (const auto& [pid, r] : running) kill(pid, sig);
      forwarded = sig;
    }
    while (forwarded == 0 && next < pending.size() && running.size() < jobs) {
      CaseProcess* r = pending[next++];
      running[start_run(o, *r)] = {r, clock::now()};
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    CaseProcess& r = *it->second.first;
    r.exit_code = exit_code_of(status);
    r.wall_s = std::chrono::duration<double>(clock::now() - it->second.second).count();
    running.erase(it);
    ++finished;
    if (o.progress != nullptr) {
      *o.progress << fmt::format("{}: [{}/{}] {} {} in {:.1f} s{}\n", o.label, finished, total,
                                 r.name, r.exit_code == 0 ? "done" : "FAILED", r.wall_s,
                                 r.exit_code == 0 ? "" : fmt::format(" (exit {}; see {})",
                                                                     r.exit_code, r.log));
      o.progress->flush();
    }
  }
  if (forwarded != 0)
    throw Interrupted(forwarded, fmt::format("{}: the running cases were stopped and keep what "
                                             "they recorded; run again to finish the {}",
                                             signal_name(forwarded), o.label));
}

}  // namespace

void run_case_processes(std::vector<CaseProcess>& runs, const CaseProcessOptions& o) {
  std::vector<CaseProcess*> pending;
  std::size_t finished = 0;
  for (auto& r : runs) {
    const LoadedCase c = load_case(r.spec, o.overrides);
    validate_case(c);  // bad input stops before any case runs
    r.reused = point_is_current(c, r.folder);
    if (r.reused) ++finished;
    else pending.push_back(&r);
  }
  if (o.progress != nullptr) {
    *o.progress << fmt::format("{}: {} cases, {} reused, {} to run with {} job{}\n", o.label,
                               runs.size(), finished, pending.size(), std::max(1, o.jobs),
                               o.jobs > 1 ? "s" : "");
    o.progress->flush();
  }
  run_pending(o, pending, runs.size(), finished);
}


}  // namespace ttdyn::harness::study
