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
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/post_processing.hpp"

namespace ttdyn::harness {

std::string git_revision() {
  static const std::string rev = [] {
    const std::string cmd = "git -C '" + source_dir() + "' rev-parse --short=12 HEAD 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
    if (!p) return std::string("unknown");
    std::array<char, 64> buf{};
    std::string out;
    while (fgets(buf.data(), static_cast<int>(buf.size()), p.get())) out += buf.data();
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.empty() ? std::string("unknown") : out;
  }();
  return rev;
}

namespace {

// '*' matches any run of characters (including dots); everything else literally.
bool glob_match(const char* p, const char* s) {
  if (*p == '\0') return *s == '\0';
  if (*p == '*') return glob_match(p + 1, s) || (*s != '\0' && glob_match(p, s + 1));
  return *s == *p && glob_match(p + 1, s + 1);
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
  write_file_atomically(
      dir + "/run.toml",
      fmt::format("# Provenance of this run (written by ttdyn run)\n"
                  "[run]\ncase_id = \"{}\"\ncase_path = \"{}\"\ncase_hash = \"{}\"\n"
                  "params_hash = \"{}\"\ngit_revision = \"{}\"\ncompiler = \"{}\"\n"
                  "build_type = \"{}\"\ndt = {:.10e}\nsteps = {}\nsimulated_s = {:.10e}\n"
                  "wall_s = {:.6f}\ncomplete = {}\n{}",
                  i.case_id, i.case_path, i.case_hash, i.params_hash, i.git_revision, i.compiler,
                  i.build_type, i.dt, i.steps, i.simulated_s, i.wall_s, i.complete,
                  i.complete ? std::string()
                             // JSON's string escapes are TOML basic-string escapes
                             : "stopped = " + json_string(i.stopped) + "\n"));
}

}  // namespace ttdyn::harness
