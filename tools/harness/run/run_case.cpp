#include "tools/harness/run/run_case.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/io/text_quoting.hpp"
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/post_processing.hpp"

namespace ttdyn::harness {

namespace {

// First line of a shell command's standard output ("" when it fails).
std::string command_line_output(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return {};
  std::array<char, 64> buf{};
  std::string out;
  while (fgets(buf.data(), static_cast<int>(buf.size()), p.get())) out += buf.data();
  if (const auto nl = out.find_first_of("\r\n"); nl != std::string::npos) out.resize(nl);
  return out;
}

}  // namespace

std::string git_revision() {
  static const std::string rev = [] {
    const std::string git = "git -C " + shell_quoted(source_dir());
    const std::string head = command_line_output(git + " rev-parse --short=12 HEAD 2>/dev/null");
    if (head.empty()) return std::string("unknown");
    // Outputs made from a working tree with uncommitted changes to tracked files say so, the way
    // `git describe --dirty` does: the revision alone would not reproduce them. The golden and
    // report folders are outputs, not inputs: a `golden update` that has written some folders
    // does not make the next case's outputs dirty.
    const std::string changed = command_line_output(
        git + " status --porcelain --untracked-files=no -- . ':!golden' ':!reports' 2>/dev/null");
    return changed.empty() ? head : head + "-dirty";
  }();
  return rev;
}

namespace {

// '*' matches any run of characters (including dots); everything else literally. Iterative with
// one backtrack point (the last '*'), so a pattern from a case file costs O(|p|·|s|) at worst,
// never the exponential time of the recursive form.
bool glob_match(const char* p, const char* s) {
  const char* star = nullptr;  // position after the last '*' seen in p
  const char* resume = nullptr;  // where in s that '*' would next extend to
  while (*s) {
    if (*p == '*') {
      star = ++p;
      resume = s;
    } else if (*p == *s) {
      ++p;
      ++s;
    } else if (star) {
      p = star;
      s = ++resume;
    } else {
      return false;
    }
  }
  while (*p == '*') ++p;
  return *p == '\0';
}

// output.channels (optional): the channels of series.csv to keep, as glob patterns; the abscissa
// is always kept. Applied after post-processing, which may use any channel.
std::vector<std::string> channel_patterns(const ParamTree& t) {
  return t.has("output.channels") ? t.texts("output.channels") : std::vector<std::string>{};
}

void keep_channels(const ParamTree& t, system::ChannelTable& series) {
  const auto patterns = channel_patterns(t);
  if (patterns.empty() || series.channels.empty()) return;
  std::vector<system::Channel> kept{series.channels.front()};
  for (std::size_t i = 1; i < series.channels.size(); ++i)
    for (const auto& p : patterns)
      if (glob_match(p.c_str(), series.channels[i].name.c_str())) {
        kept.push_back(std::move(series.channels[i]));
        break;
      }
  if (kept.size() == 1)
    throw InputError(fmt::format("{}: no output channel matches these patterns",
                                 t.where("output.channels")));
  series.channels = std::move(kept);
}

const CaseKind& kind_of(const LoadedCase& c) {
  for (const auto& k : case_kinds())
    if (c.kind == k.name) return k;
  std::string known;
  for (const auto& k : case_kinds()) known += (known.empty() ? "" : " | ") + std::string(k.name);
  throw InputError(fmt::format("{}: unknown case kind '{}' (known: {})", c.tree.where("case.kind"),
                               c.kind, known));
}

}  // namespace

void validate_case(const LoadedCase& c) {
  kind_of(c).validate(c);
  validate_post_processing(c.tree);
  (void)channel_patterns(c.tree);
  c.tree.require_all_used();
}

namespace {

void fill_provenance(const LoadedCase& c, std::chrono::steady_clock::time_point t0, RunInfo& i) {
  i.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  i.case_id = c.id;
  i.case_path = c.path;
  i.case_hash = c.case_hash;
  i.params_hash = c.params_hash;
  i.git_revision = git_revision();
  i.compiler = TTDYN_COMPILER;
  i.build_type = TTDYN_BUILD_TYPE;
}

}  // namespace

RunOutput run_case(const LoadedCase& c, const RunOptions& opt) {
  const CaseKind& k = kind_of(c);
  const auto t0 = std::chrono::steady_clock::now();
  RunOutput out;
  try {
    out = k.run(c, opt);
  } catch (RunAwayError& e) {
    // What was recorded up to the run-away, as recorded: post-processing (filters, metrics over
    // the output window) is not applied to an incomplete series; the kept channels are.
    keep_channels(c.tree, e.partial.series);
    fill_provenance(c, t0, e.partial.info);
    throw;
  }
  post_process(c.tree, out.series, out.metrics);
  keep_channels(c.tree, out.series);
  c.tree.require_all_used();
  fill_provenance(c, t0, out.info);
  return out;
}

void write_run_folder(const RunOutput& run, const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_channel_csv(dir + "/series.csv", run.series);
  write_channel_csv(dir + "/metrics.csv", run.metrics);
  const auto& i = run.info;
  std::string diagnostics;
  if (!i.diagnostics.empty()) {
    diagnostics = "\n[diagnostics]\n";
    for (const auto& [key, value] : i.diagnostics) diagnostics += key + " = " + value + "\n";
  }
  write_file_atomically(
      dir + "/run.toml",
      fmt::format("# Provenance of this run (written by ttdyn run)\n"
                  "[run]\ncase_id = \"{}\"\ncase_path = {}\ncase_hash = \"{}\"\n"
                  "params_hash = \"{}\"\ngit_revision = \"{}\"\ncompiler = \"{}\"\n"
                  "build_type = \"{}\"\ndt = {:.10e}\nsteps = {}\nsimulated_s = {:.10e}\n"
                  "wall_s = {:.6f}\ncomplete = {}\n{}",
                  i.case_id, json_string(i.case_path), i.case_hash, i.params_hash, i.git_revision,
                  i.compiler, i.build_type, i.dt, i.steps, i.simulated_s, i.wall_s, i.complete,
                  i.complete ? std::string()
                             // JSON's string escapes are TOML basic-string escapes
                             : "stopped = " + json_string(i.stopped) + "\n") +
          diagnostics);
}

}  // namespace ttdyn::harness
