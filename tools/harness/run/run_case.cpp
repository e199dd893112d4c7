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
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/json_text.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/io/text_quoting.hpp"
#include "tools/harness/run/case_kinds.hpp"
#include "tools/harness/run/channel_glob.hpp"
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

// What is known of a run whose loop stopped on a signal without keeping its rows
// (Progress::update): the step it reached and so the time, no series and no metrics.
RunOutput interrupted_without_rows(const LoadedCase& c, const Interrupted& e) {
  RunOutput out;
  auto& i = out.info;
  i.complete = false;
  if (e.step() < 0) {
    i.stopped = fmt::format("{} before the time loop", signal_name(e.signal()));
    return out;
  }
  i.steps = e.step();
  i.dt = c.tree.has("run.dt") ? c.tree.number("run.dt", Range::positive()) : 0.0;
  i.simulated_s = static_cast<double>(e.step()) * i.dt;
  i.stopped = fmt::format("{} (step {} of {}; this runner keeps no rows of an interrupted run)",
                          interruption_reason(e.signal(), i.simulated_s), e.step(), e.total_steps());
  return out;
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
  } catch (RunInterrupted& e) {  // SIGINT/SIGTERM: the rows recorded up to then, as recorded
    keep_channels(c.tree, e.partial.series);
    fill_provenance(c, t0, e.partial.info);
    throw;
  } catch (const Interrupted& e) {
    RunOutput partial = interrupted_without_rows(c, e);
    fill_provenance(c, t0, partial.info);
    const Interrupted stop(e.signal(), partial.info.stopped, e.step(), e.total_steps());
    throw RunInterrupted(stop, std::move(partial));
  }
  if (opt.probe_steps > 0) {  // a cost probe: an incomplete run, never post-processed
    fill_provenance(c, t0, out.info);
    return out;
  }
  post_process(c.tree, out.series, out.full_rate_safety, out.metrics);
  keep_channels(c.tree, out.series);
  c.tree.require_all_used();
  fill_provenance(c, t0, out.info);
  return out;
}

namespace {

std::string run_toml_text(const RunInfo& i) {
  std::string diagnostics;
  if (!i.diagnostics.empty()) {
    diagnostics = "\n[diagnostics]\n";
    for (const auto& [key, value] : i.diagnostics) diagnostics += key + " = " + value + "\n";
  }
  return fmt::format("# Provenance of this run (written by ttdyn run)\n"
                     "[run]\ncase_id = \"{}\"\ncase_path = {}\ncase_hash = \"{}\"\n"
                     "params_hash = \"{}\"\ngit_revision = \"{}\"\ncompiler = \"{}\"\n"
                     "build_type = \"{}\"\ndt = {:.10e}\nscheme = \"{}\"\nsteps = {}\nsimulated_s = {:.10e}\n"
                     "wall_s = {:.6f}\ncomplete = {}\n{}{}",
                     i.case_id, json_string(i.case_path), i.case_hash, i.params_hash,
                     i.git_revision, i.compiler, i.build_type, i.dt, i.scheme, i.steps, i.simulated_s,
                     i.wall_s, i.complete,
                     i.complete ? std::string()
                                // JSON's string escapes are TOML basic-string escapes
                                : "stopped = " + json_string(i.stopped) + "\n",
                     i.decimation.empty() ? std::string()
                                          : "series_decimation = " + json_string(i.decimation) + "\n") +
         diagnostics;
}

}  // namespace

void write_run_folder(const RunOutput& run, const std::string& dir) {
  // run.toml is removed first and written last: whatever stops the writing in between (a full
  // disk, a file-size limit) leaves no run.toml beside series or metrics of another run. Each
  // file is written atomically; the folder itself is the user's (--out) and is never replaced.
  // A stop deadline waits for all three (io/interruption.hpp).
  const OutputSection writing;
  create_output_folder(dir);
  remove_output_file(dir + "/run.toml");
  // A run interrupted before it kept any rows has neither: the previous run's files go too.
  for (const auto& [name, table] : {std::pair{"/series.csv", &run.series},
                                    std::pair{"/metrics.csv", &run.metrics}}) {
    if (run.series.channels.empty())
      remove_output_file(dir + name);
    else
      write_channel_csv(dir + name, *table);
  }
  write_file_atomically(dir + "/run.toml", run_toml_text(run.info));
}

}  // namespace ttdyn::harness
