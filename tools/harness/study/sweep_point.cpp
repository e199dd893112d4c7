#include "tools/harness/study/sweep_point.hpp"

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/study/case_processes.hpp"

namespace ttdyn::harness::study {

SweepPointRun run_sweep_point(const SweepOptions& o, long long index) {
  const LoadedCase base = load_sweep_case(o);
  const auto n = static_cast<long long>(base.sweep.size());
  if (index < 0 || index >= n)
    throw InputError(fmt::format("--index {}: out of range: the sweep of {} ({}) has {} point{} "
                                 "(indices 0 to {})",
                                 index, base.base_id, o.case_path, n, n == 1 ? "" : "s", n - 1));
  const auto k = static_cast<std::size_t>(index);
  SweepLayout layout = sweep_layout(o, base);
  create_output_folder(layout.folder);
  std::vector<CaseProcess> one{layout.runs[k]};
  CaseProcessOptions po;
  po.program = o.program;
  po.overrides = o.overrides;
  po.progress = o.progress;
  po.label = fmt::format("sweep {} point {} of {}", base.base_id, index, n);
  run_case_processes(one, po);
  const CaseProcess& r = one.front();
  return {base.sweep[k], r.folder, r.log, r.reused, r.exit_code, r.wall_s};
}

}  // namespace ttdyn::harness::study
