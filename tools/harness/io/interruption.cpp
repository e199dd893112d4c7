#include "tools/harness/io/interruption.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <fmt/format.h>
#include <unistd.h>

namespace ttdyn::harness {

namespace detail {
std::atomic<int> interruption_signal{0};
}  // namespace detail

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

namespace {

std::atomic<bool> acknowledged{false};  // an Interrupted was constructed: the work is unwinding

// Never destroyed: the watchdog may still hold it while static destructors run at exit.
std::recursive_mutex& output_mutex() {
  static auto* m = new std::recursive_mutex;
  return *m;
}

bool noticed() { return acknowledged.load() || interruption_signal() == 0; }  // 0: a test cleared it

// Sleeps until a signal arrives; then gives the work stop_grace_s to notice it, and otherwise
// ends the process as soon as no output is being written.
[[noreturn]] void watchdog() {
  using namespace std::chrono;
  constexpr auto poll = milliseconds(10);
  for (;;) {
    while (interruption_signal() == 0) std::this_thread::sleep_for(poll);
    const int sig = interruption_signal();
    const auto deadline = steady_clock::now() + duration<double>(stop_grace_s);
    while (!noticed() && steady_clock::now() < deadline) std::this_thread::sleep_for(poll);
    if (!noticed()) {
      const std::lock_guard<std::recursive_mutex> no_output_half_written(output_mutex());
      if (!noticed()) {
        std::fflush(nullptr);
        std::fprintf(stderr, "ttdyn: interrupted: %s during work that does not poll for it; "
                             "every output is as it was or whole\n", signal_name(sig).c_str());
        std::fflush(stderr);
        ::_exit(interruption_exit_code(sig));
      }
    }
    while (interruption_signal() != 0) std::this_thread::sleep_for(poll);  // the work stops it
  }
}

// Only the first signal is kept: the reason written to run.toml is the one that stopped the run.
extern "C" void record_signal(int sig) {
  int none = 0;
  detail::interruption_signal.compare_exchange_strong(none, sig, std::memory_order_relaxed);
}

void install(int sig, void (*handler)(int), int flags) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = flags;
  sigaction(sig, &sa, nullptr);
}

}  // namespace

void install_interruption_handlers() {
  static const bool watching = [] {
    std::thread(watchdog).detach();
    return true;
  }();
  (void)watching;
  install(SIGINT, record_signal, SA_RESTART);
  install(SIGTERM, record_signal, SA_RESTART);
}

OutputSection::OutputSection() : lock_(output_mutex()) {}
OutputSection::~OutputSection() = default;

void acknowledge_interruption() { acknowledged.store(true); }

Interrupted::Interrupted(int sig, std::string message, long step, long total_steps)
    : signal_(sig), message_(std::move(message)), step_(step), total_steps_(total_steps) {
  acknowledged.store(true);
}

void ignore_file_size_signal() { install(SIGXFSZ, SIG_IGN, 0); }

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return fmt::format("signal {}", sig);
  }
}

std::string interruption_reason(int sig, double t_s) {
  return fmt::format("{} at t = {:.6g} s", signal_name(sig), t_s);
}

void throw_if_interrupted(const std::string& where) {
  if (const int sig = interruption_signal(); sig != 0)
    throw Interrupted(sig, signal_name(sig) + " " + where);
}

void request_interruption_for_tests(int sig) noexcept { record_signal(sig); }

void clear_interruption_for_tests() noexcept {
  detail::interruption_signal.store(0);
  acknowledged.store(false);
}

}  // namespace ttdyn::harness
