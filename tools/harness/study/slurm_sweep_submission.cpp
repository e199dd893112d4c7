#include "tools/harness/study/slurm_sweep_submission.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/study/sbatch_command.hpp"
#include "tools/harness/study/shell_word.hpp"
#include "tools/harness/study/slurm_array_script.hpp"

namespace ttdyn::harness::study {
namespace fs = std::filesystem;

namespace {

// The jobs may start in another working directory (or on another node that mounts the same
// folders): every path they use is absolute.
std::string absolute(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().string();
}

std::string absolute_case_spec(const std::string& spec) {
  CaseSpec s = split_case_spec(spec);
  s.path = absolute(s.path);
  return s.text();
}

}  // namespace

SlurmSubmission write_slurm_sweep_scripts(const SlurmSubmitOptions& o) {
  SweepOptions so = o.sweep;
  so.case_path = absolute_case_spec(so.case_path);
  so.out_root = absolute(so.out_root);
  so.program = absolute(so.program);
  const LoadedCase base = load_sweep_case(so);
  const SweepLayout layout = sweep_layout(so, base);
  for (const auto& r : layout.runs) validate_case(load_case(r.spec, so.overrides));

  SlurmSweepJob job;
  job.program = so.program;
  job.case_path = so.case_path;
  job.out_root = so.out_root;
  job.overrides = so.overrides;
  job.case_id = base.base_id;
  job.points = layout.runs.size();
  job.partition = o.partition;
  job.time = o.time;
  job.log_folder = (fs::path(layout.folder) / "slurm").string();
  const std::string array_text = slurm_array_script(job);
  const std::string merge_text = slurm_merge_script(job);

  SlurmSubmission s;
  s.case_id = base.base_id;
  s.points = job.points;
  s.array_script = job.log_folder + "/array.sbatch";
  s.merge_script = job.log_folder + "/merge.sbatch";
  s.table = (fs::path(layout.folder) / "sweep.csv").string();
  // slurm opens the logs in this folder but does not create it.
  create_output_folder(job.log_folder);
  write_file_atomically(s.array_script, array_text);
  try {
    write_file_atomically(s.merge_script, merge_text);
  } catch (const OutputError&) {
    remove_output_file(s.array_script);  // one script without the other would submit half a sweep
    throw;
  }
  return s;
}

std::string slurm_submit_commands(const SlurmSubmission& s) {
  // --parsable prints "<job id>" or "<job id>;<cluster>"; the dependency needs the id alone.
  return fmt::format("array=$(sbatch --parsable {}) &&\n  sbatch --dependency=afterok:\"${{array%%;*}}\" {}\n",
                     shell_word(s.array_script), shell_word(s.merge_script));
}

void submit_slurm_sweep(SlurmSubmission& s) {
  s.array_job = sbatch_parsable({s.array_script});
  try {
    s.merge_job = sbatch_parsable({"--dependency=afterok:" + s.array_job, s.merge_script});
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}; the array job {} was submitted, the merge was not: submit it "
                                 "with sbatch --dependency=afterok:{} {}",
                                 e.what(), s.array_job, s.array_job, shell_word(s.merge_script)));
  }
}

}  // namespace ttdyn::harness::study
