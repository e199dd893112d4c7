#pragma once
// The two batch scripts of a sweep on a slurm cluster (`ttdyn sweep submit CASE --slurm`):
//   array.sbatch  a job array, one task per point: `ttdyn sweep point CASE --index
//                 $SLURM_ARRAY_TASK_ID`, each into the point's folder under the sweep's folder;
//   merge.sbatch  submitted to depend on the array (--dependency=afterok:<array job>): `ttdyn
//                 sweep run CASE`, which finds every point current and only writes sweep.csv.
// The dependency is given to sbatch when the merge is submitted, since only then is the array's
// job id known; the merge says --kill-on-invalid-dep=yes, so that a failed point cancels it
// instead of leaving it pending for ever.
//
// The out folder and the overrides come from the user, so every string is quoted for the reader
// it goes to: /bin/sh on the command line (shell_quoted, text_quoting.hpp), sbatch's own reader
// in #SBATCH lines (sbatch_quoted) and slurm's file name patterns in the log paths
// (slurm_literal_filename).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tools/harness/case/case_file.hpp"

namespace ttdyn::harness::study {

struct SlurmSweepJob {
  std::string program;     // the ttdyn executable (absolute)
  std::string case_path;   // the case file (absolute)
  std::string out_root;    // the sweeps folder (absolute): the sweep's is <out_root>/<case_id>/
  std::vector<Override> overrides;  // --set/--scale, passed to every command
  std::string case_id;
  std::size_t points = 0;  // the array's tasks: 0 … points - 1
  std::string partition;   // "" = the cluster's default partition
  std::string time;        // wall-time limit of each job in slurm's format; "" = the partition's
  std::string log_folder;  // (absolute) point-<array job>_<task>.log, merge-<job>.log
};

// The scripts' text. Throw InputError naming --partition, --time or --out when a value cannot be
// written safely (check_slurm_job).
std::string slurm_array_script(const SlurmSweepJob& job);
std::string slurm_merge_script(const SlurmSweepJob& job);

// --partition: slurm partition names, comma-separated ([A-Za-z0-9_.-]); --time: minutes,
// minutes:seconds, hours:minutes:seconds, days-hours[:minutes[:seconds]], or unlimited/infinite;
// the paths: no control character (it would end an #SBATCH line) and no backslash (which turns a
// slurm file name pattern off and is dropped from it). InputError naming the option otherwise.
void check_slurm_job(const SlurmSweepJob& job);

// A value for an #SBATCH line as sbatch reads it: in double quotes, which keep spaces and '#',
// with '"' and '\' escaped by a backslash. InputError naming `what` for a control character.
std::string sbatch_quoted(std::string_view s, const std::string& what);

// A literal path as a slurm file name pattern: '%' doubled. InputError naming `what` for a
// backslash, which no pattern can hold.
std::string slurm_literal_filename(std::string_view path, const std::string& what);

}  // namespace ttdyn::harness::study
