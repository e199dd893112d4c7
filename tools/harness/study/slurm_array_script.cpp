#include "tools/harness/study/slurm_array_script.hpp"

#include <regex>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/identifier.hpp"
#include "tools/harness/io/text_quoting.hpp"

namespace ttdyn::harness::study {

namespace {

bool has_control_character(std::string_view s) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  return false;
}

// `program sweep <verb> case …`: the command line a job runs, every word quoted for /bin/sh.
std::string command_line(const SlurmSweepJob& j, const std::string& verb,
                         const std::string& extra) {
  std::string s = "exec " + shell_quoted(j.program) + " sweep " + verb + " " +
                  shell_quoted(j.case_path) + extra + " --out " + shell_quoted(j.out_root);
  for (const auto& o : j.overrides)
    s += (o.kind == Override::Kind::set ? " --set " : " --scale ") + shell_quoted(o.key + "=" + o.value);
  return s + "\n";
}

// The #SBATCH lines both jobs share: name, log, and the partition and time limit when given.
std::string common_directives(const SlurmSweepJob& j, const std::string& name,
                              const std::string& log_pattern) {
  std::string s = fmt::format("#SBATCH --job-name={}\n", sbatch_quoted(name, "case id"));
  s += fmt::format("#SBATCH --output={}\n",
                   sbatch_quoted(slurm_literal_filename(j.log_folder + "/", "--out") + log_pattern,
                                 "--out"));
  s += "#SBATCH --ntasks=1\n";
  if (!j.partition.empty())
    s += fmt::format("#SBATCH --partition={}\n", sbatch_quoted(j.partition, "--partition"));
  if (!j.time.empty()) s += fmt::format("#SBATCH --time={}\n", sbatch_quoted(j.time, "--time"));
  return s;
}

}  // namespace

std::string sbatch_quoted(std::string_view s, const std::string& what) {
  if (has_control_character(s))
    throw InputError(fmt::format("{} '{}': a control character cannot be written into a batch "
                                 "script's #SBATCH line",
                                 what, printable(s)));
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string slurm_literal_filename(std::string_view path, const std::string& what) {
  if (path.find('\\') != std::string_view::npos)
    throw InputError(fmt::format("{} '{}': slurm cannot write a log under a path with a backslash "
                                 "(it turns its file name pattern off and drops the backslash)",
                                 what, printable(path)));
  std::string out;
  for (const char c : path) {
    if (c == '%') out += '%';
    out += c;
  }
  return out;
}

void check_slurm_job(const SlurmSweepJob& j) {
  static const std::regex partition(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  static const std::regex time(R"(([0-9]+-)?[0-9]+(:[0-9]+){0,2}|unlimited|infinite)",
                               std::regex::icase);
  if (!j.partition.empty() && !std::regex_match(j.partition, partition))
    throw InputError(fmt::format("--partition '{}': not a slurm partition name (letters, digits, "
                                 "_ . -; several separated by commas)",
                                 printable(j.partition)));
  if (!j.time.empty() && !std::regex_match(j.time, time))
    throw InputError(fmt::format("--time '{}': not a slurm time limit (minutes, minutes:seconds, "
                                 "hours:minutes:seconds, days-hours[:minutes[:seconds]], unlimited)",
                                 printable(j.time)));
  if (j.points == 0) throw InputError(fmt::format("sweep {}: no points to submit", j.case_id));
  // The log folder goes on #SBATCH lines; the other paths and the overrides only on the command
  // line, where shell_quoted holds any character.
  (void)sbatch_quoted(slurm_literal_filename(j.log_folder, "--out"), "--out");
}

std::string slurm_array_script(const SlurmSweepJob& j) {
  check_slurm_job(j);
  std::string s = "#!/bin/sh\n";
  s += fmt::format("# Sweep {}: one task of this job array per point ({}), each `ttdyn sweep point`\n"
                   "# into the point's folder; the merge job (merge.sbatch) then writes sweep.csv.\n",
                   j.case_id, j.points);
  s += common_directives(j, "ttdyn-sweep-" + j.case_id, "point-%A_%a.log");
  s += fmt::format("#SBATCH --array=0-{}\n", j.points - 1);
  s += command_line(j, "point",
                    " --index \"${SLURM_ARRAY_TASK_ID:?not set: submit this script with sbatch}\"");
  return s;
}

std::string slurm_merge_script(const SlurmSweepJob& j) {
  check_slurm_job(j);
  std::string s = "#!/bin/sh\n";
  s += fmt::format("# Sweep {}: after every task of the array (submitted with "
                   "--dependency=afterok:<array job>),\n"
                   "# `ttdyn sweep run` finds the {} points current and writes sweep.csv.\n",
                   j.case_id, j.points);
  s += common_directives(j, "ttdyn-merge-" + j.case_id, "merge-%j.log");
  s += "#SBATCH --kill-on-invalid-dep=yes\n";
  s += command_line(j, "run", " --jobs 1");
  return s;
}

}  // namespace ttdyn::harness::study
