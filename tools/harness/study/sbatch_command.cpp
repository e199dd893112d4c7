#include "tools/harness/study/sbatch_command.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/identifier.hpp"
#include "tools/harness/study/shell_word.hpp"

extern char** environ;

namespace ttdyn::harness::study {

namespace {

// Closes a pipe's ends however the call ends.
struct Pipe {
  int fd[2] = {-1, -1};
  ~Pipe() {
    for (int f : fd)
      if (f >= 0) close(f);
  }
  void close_end(int k) {
    close(fd[k]);
    fd[k] = -1;
  }
};

}  // namespace

std::string sbatch_parsable(const std::vector<std::string>& args) {
  std::vector<std::string> words{"sbatch", "--parsable"};
  words.insert(words.end(), args.begin(), args.end());
  std::string shown;
  for (const auto& w : words) {  // appended piecewise: "" + std::string trips a false
    if (!shown.empty()) shown += ' ';  // -Wstringop-overflow in GCC 12 when inlined
    shown += shell_word(w);
  }
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  Pipe out;
  if (pipe(out.fd) != 0)
    throw InputError(fmt::format("{}: cannot make a pipe: {}", shown, std::strerror(errno)));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out.fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&fa, out.fd[0]);
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, "sbatch", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0)
    throw InputError(fmt::format("cannot start sbatch: {} (is slurm's client on PATH? without "
                                 "--now, submit the scripts where it is)",
                                 std::strerror(err)));
  out.close_end(1);
  std::string printed;
  char buf[256];
  for (;;) {
    const ssize_t n = read(out.fd[0], buf, sizeof buf);
    if (n > 0) printed.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(fmt::format("{}: {} (its message above)", shown,
                                 WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status))
                                                   : fmt::format("signal {}", WTERMSIG(status))));
  const std::string id = printed.substr(0, printed.find_first_of(";\r\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(fmt::format("{}: printed no job id: '{}'", shown, printable(printed)));
  return id;
}

}  // namespace ttdyn::harness::study
