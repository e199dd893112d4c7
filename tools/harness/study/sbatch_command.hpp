#pragma once
// Submitting a batch script: `sbatch --parsable [ARGS…] SCRIPT`, which prints the job id (and
// ";<cluster>" on a federation). sbatch's own messages go to this program's stderr unchanged.
#include <string>
#include <vector>

namespace ttdyn::harness::study {

// Runs `sbatch --parsable <args…>` (found on PATH) and returns the job id it printed. Throws
// InputError when sbatch cannot be started, exits non-zero or prints no job id.
std::string sbatch_parsable(const std::vector<std::string>& args);

}  // namespace ttdyn::harness::study
