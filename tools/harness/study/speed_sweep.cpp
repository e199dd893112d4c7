#include "tools/harness/study/speed_sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>

#include <fmt/format.h>
#include <toml.hpp>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/run/run_case.hpp"

extern char** environ;

namespace ttdyn::harness::study {
namespace fs = std::filesystem;

bool SweepRun::complete() const {
  for (const auto& p : points)
    if (p.exit_code != 0) return false;
  return !points.empty();
}

bool point_is_current(const LoadedCase& c, const std::string& folder) {
  const fs::path dir(folder);
  for (const char* f : {"run.toml", "series.csv", "metrics.csv"})
    if (!fs::is_regular_file(dir / f)) return false;
  try {
    const auto t = toml::parse((dir / "run.toml").string());
    const auto& run = toml::find(t, "run");
    return toml::find<bool>(run, "complete") &&
           toml::find<std::string>(run, "case_hash") == c.case_hash &&
           toml::find<std::string>(run, "params_hash") == c.params_hash &&
           toml::find<std::string>(run, "git_revision") == git_revision();
  } catch (const std::exception&) {
    return false;  // unreadable or of another layout: run it again
  }
}

namespace {

std::string spec_of(const SweepOptions& o, const SweepPoint& p) { return o.case_path + "@" + p.name; }

// Starts `ttdyn run CASE@point --out <folder> [overrides]` with its output in the log.
pid_t start_point(const SweepOptions& o, const SweepPointRun& r) {
  std::vector<std::string> args{o.program, "run", spec_of(o, r.point), "--out", r.folder};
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
    throw InputError(fmt::format("sweep: cannot start {}: {}", o.program, std::strerror(err)));
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

// Runs the pending points, `jobs` at a time; on SIGINT/SIGTERM passes the signal to the running
// ones, waits for them (they write their partial folders) and throws Interrupted.
void run_pending(const SweepOptions& o, std::vector<SweepPointRun*> pending, std::size_t total,
                 std::size_t& finished) {
  using clock = std::chrono::steady_clock;
  std::map<pid_t, std::pair<SweepPointRun*, clock::time_point>> running;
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
      SweepPointRun* r = pending[next++];
      running[start_point(o, *r)] = {r, clock::now()};
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    SweepPointRun& r = *it->second.first;
    r.exit_code = exit_code_of(status);
    r.wall_s = std::chrono::duration<double>(clock::now() - it->second.second).count();
    running.erase(it);
    ++finished;
    if (o.progress != nullptr) {
      *o.progress << fmt::format("sweep: [{}/{}] {} {} in {:.1f} s{}\n", finished, total,
                                 r.point.name, r.exit_code == 0 ? "done" : "FAILED", r.wall_s,
                                 r.exit_code == 0 ? "" : fmt::format(" (exit {}; see {})",
                                                                     r.exit_code, r.log));
      o.progress->flush();
    }
  }
  if (forwarded != 0)
    throw Interrupted(forwarded, fmt::format("{}: the running points were stopped and keep what "
                                             "they recorded; run the sweep again to finish it",
                                             signal_name(forwarded)));
}

}  // namespace

SweepRun run_sweep(const SweepOptions& o) {
  const LoadedCase base = load_case(o.case_path, o.overrides);
  if (base.sweep.empty())
    throw InputError(fmt::format("{}: the case declares no [sweep] (speeds_kmh = [...])", o.case_path));
  SweepRun out;
  out.case_id = base.base_id;
  out.folder = contained_path(o.out_root, base.base_id, "case id");
  create_output_folder(out.folder);
  std::vector<SweepPointRun*> pending;
  out.points.reserve(base.sweep.size());
  for (const auto& p : base.sweep) {
    const LoadedCase c = load_case(spec_of(o, p), o.overrides);
    validate_case(c);  // bad input stops the sweep before any point runs
    SweepPointRun r;
    r.point = p;
    r.folder = (fs::path(out.folder) / p.name).string();
    r.log = r.folder + ".log";
    r.reused = point_is_current(c, r.folder);
    out.points.push_back(r);
  }
  std::size_t finished = 0;
  for (auto& r : out.points)
    if (r.reused) ++finished;
    else pending.push_back(&r);
  if (o.progress != nullptr) {
    *o.progress << fmt::format("sweep {}: {} points, {} reused, {} to run with {} job{}\n",
                               out.case_id, out.points.size(), finished, pending.size(),
                               std::max(1, o.jobs), o.jobs > 1 ? "s" : "");
    o.progress->flush();
  }
  run_pending(o, pending, out.points.size(), finished);
  if (out.complete()) {
    out.table = (fs::path(out.folder) / "sweep.csv").string();
    write_file_atomically(out.table, sweep_table(base, out.folder));
  }
  return out;
}

std::string sweep_table(const LoadedCase& base, const std::string& folder) {
  std::string s = fmt::format(
      "# Sweep of {} ({}): the metrics of every point, one row per point and metric.\n"
      "# car: the car a metric belongs to (its name began carK.), - for the others.\n"
      "speed[km/h],cars,model,car,metric,unit,value\n",
      base.base_id, base.path);
  // Without sweep.cars every point has the case's own formation (one car unless it says more).
  const auto& formation = base.tree.entries();
  const auto f = formation.find("formation.cars");
  const int base_cars = f == formation.end() || !f->second.value.is_integer()
                            ? 1
                            : static_cast<int>(f->second.value.as_integer());
  for (const auto& p : base.sweep) {
    const auto m = read_channel_csv((fs::path(folder) / p.name / "metrics.csv").string());
    const int cars = p.cars > 0 ? p.cars : base_cars;
    for (const auto& ch : m.channels) {
      std::string car = "-", name = ch.name;
      if (ch.name.rfind("car", 0) == 0) {
        const auto dot = ch.name.find('.');
        const std::string digits = ch.name.substr(3, dot == std::string::npos ? 0 : dot - 3);
        if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos) {
          car = digits;
          name = ch.name.substr(dot + 1);
        }
      }
      s += fmt::format("{},{},{},{},{},{},{:.10e}\n", p.speed_kmh, cars, cars == 1 ? "VTM" : "TTM",
                       car, name, ch.unit.empty() ? "-" : ch.unit, ch.values.at(0));
    }
  }
  return s;
}

}  // namespace ttdyn::harness::study
