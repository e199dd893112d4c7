#pragma once
// `ttdyn sweep submit CASE --slurm`: a sweep as a slurm job array and a merge job
// (slurm_array_script.hpp). The scripts go to <out>/<case-id>/slurm/ beside the points' folders,
// with the jobs' logs; written each whole or not at all, and only after the case and every point
// have been loaded and validated, so that bad input stops here and not on the cluster.
#include <cstddef>
#include <string>

#include "tools/harness/study/speed_sweep.hpp"

namespace ttdyn::harness::study {

struct SlurmSubmitOptions {
  SweepOptions sweep;     // case_path, overrides, out_root, program (jobs is not used)
  std::string partition;  // "" = the cluster's default
  std::string time;       // "" = the partition's default
};

struct SlurmSubmission {
  std::string case_id;
  std::size_t points = 0;
  std::string array_script, merge_script;  // absolute paths
  std::string table;                       // where the merge job writes sweep.csv
  std::string array_job, merge_job;        // job ids, once submitted
};

// Writes the two scripts; every path in them absolute. InputError on bad input (the case, a
// point, --partition, --time, --out), OutputError when a script cannot be written.
SlurmSubmission write_slurm_sweep_scripts(const SlurmSubmitOptions& options);

// The shell commands that submit the written scripts, the merge depending on the array.
std::string slurm_submit_commands(const SlurmSubmission& s);

// Submits the array, then the merge with --dependency=afterok:<array job>; sets the job ids.
// InputError when sbatch fails (the array's id is in the message when only the merge failed).
void submit_slurm_sweep(SlurmSubmission& s);

}  // namespace ttdyn::harness::study
