#pragma once
// One point of a case's [sweep], run on its own: what a task of a job array does
// (`ttdyn sweep point CASE --index I`). It runs in the folder `sweep run` would give it
// (speed_sweep.hpp: <out_root>/<case-id>/<point>/ and <point>.log), as the same
// `ttdyn run CASE@<point>` process, so a later `sweep run` finds it complete and reuses it; a
// point already current is reused here too, so a job array submitted again redoes only what
// failed.
#include <cstddef>

#include "tools/harness/study/speed_sweep.hpp"

namespace ttdyn::harness::study {

// Runs point `index` (0-based, in `sweep list` order) of the sweep `options` names (its `jobs` is
// not used). Throws InputError when the case has no [sweep], the point does not validate or the
// index is out of range (the message names the case and its number of points); Interrupted on
// SIGINT/SIGTERM, the point keeping what it recorded.
SweepPointRun run_sweep_point(const SweepOptions& options, long long index);

}  // namespace ttdyn::harness::study
