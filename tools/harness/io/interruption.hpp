#pragma once
// Stopping on SIGINT / SIGTERM without leaving a half-written file.
//
// The handler only records the first signal in an atomic (async-signal-safe, nothing else). The
// time loops poll it every step (through Progress, run/progress.hpp) and the commands poll it
// between cases (throw_if_interrupted); both unwind with Interrupted. Every output is written
// under a temporary name and renamed into place when complete (atomic_file.hpp,
// atomic_folder.hpp), so whatever a signal lands on leaves the old file or the new one, never a
// mix; a second signal during that cleanup only records nothing new and cannot cut a write short.
//
// Where nothing polls (a case's model set-up, the report's model figures) a watchdog thread keeps
// the promise to stop within a second: if the work has not noticed the signal stop_grace_s after
// it, the watchdog waits for the output being written to complete (OutputSection) and ends the
// process with 128 + signal. Files are then as they were before that output, or whole and new.
//
// A command that polls installs the handlers (install_interruption_handlers) at its start; a
// command that never polls keeps the default action, so Ctrl-C still stops it at once.
#include <atomic>
#include <mutex>
#include <string>

namespace ttdyn::harness {

namespace detail {
extern std::atomic<int> interruption_signal;  // the first SIGINT/SIGTERM received, 0: none
}  // namespace detail

// How long the work has to notice a signal before the watchdog ends the process: the time loops
// notice it within a step (≤ 1 ms), so this only ever acts on set-up phases that do not poll.
// Half a second leaves the other half of the promised second for the output being written.
inline constexpr double stop_grace_s = 0.5;

// SIGINT and SIGTERM record the signal (SA_RESTART: no read, write or wait fails with EINTR); the
// watchdog thread is started on the first call.
void install_interruption_handlers();

// While one lives (on any thread, nested freely), the watchdog does not end the process: a file or
// folder being written is completed (or its temporary removed) first. Held by AtomicFile's
// commit, an AtomicFolder's whole life and write_run_folder.
class OutputSection {
 public:
  OutputSection();
  ~OutputSection();
  OutputSection(const OutputSection&) = delete;
  OutputSection& operator=(const OutputSection&) = delete;

 private:
  std::unique_lock<std::recursive_mutex> lock_;
};

// SIGXFSZ ignored: a file beyond RLIMIT_FSIZE (`ulimit -f`) then fails its write with EFBIG, an
// error the writer reports with the file's name (exit 2), instead of killing the process with a
// half-written temporary left behind.
void ignore_file_size_signal();

// The first SIGINT/SIGTERM received since start (0: none). One relaxed load: cheap enough for
// every step of a time loop.
inline int interruption_signal() noexcept {
  return detail::interruption_signal.load(std::memory_order_relaxed);
}

// Tells the watchdog that the work has noticed the signal and is finishing its partial outputs
// (what constructing an Interrupted does), for a loop that stops on the signal and throws later:
// from then on the cleanup may take what it takes.
void acknowledge_interruption();

// "SIGINT", "SIGTERM", else "signal N".
std::string signal_name(int sig);

// The exit status the shell reports for a process stopped by signal `sig`: 128 + sig
// (130 for SIGINT, 143 for SIGTERM).
constexpr int interruption_exit_code(int sig) { return 128 + sig; }

// "SIGINT at t = 1.234 s": why a run stopped (run.toml stopped = …).
std::string interruption_reason(int sig, double t_s);

// The work abandoned on a signal. Deliberately not a std::exception: the handlers that turn one
// case's error into a failed row of a report (catch std::exception) must let it through, so an
// interruption stops the command instead of being recorded as a failed case.
class Interrupted {
 public:
  // Constructing one tells the watchdog that the work noticed the signal and is unwinding: from
  // then on it lets the cleanup (writing the partial outputs) finish, however long it takes.
  Interrupted(int sig, std::string message, long step = -1, long total_steps = -1);
  virtual ~Interrupted() = default;
  int signal() const { return signal_; }
  const char* what() const { return message_.c_str(); }
  // The time-loop step at which it was noticed (-1: outside a time loop).
  long step() const { return step_; }
  long total_steps() const { return total_steps_; }

 private:
  int signal_;
  std::string message_;
  long step_, total_steps_;
};

// Throws Interrupted("SIGINT " + where) once a signal was received; `where` says what was not
// started, e.g. "before case V1v-quick".
void throw_if_interrupted(const std::string& where);

// Tests only: records `sig` as the handler would (without the watchdog), and forgets it again.
void request_interruption_for_tests(int sig) noexcept;
void clear_interruption_for_tests() noexcept;

}  // namespace ttdyn::harness
