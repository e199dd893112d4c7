#pragma once
// The gate as a GoogleTest check (quick and full tiers): both runs of the case, every gate quantity
// expected within its tolerance (naming the channel of its largest error), the errors printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "suites/integration/modal_exact/gate_comparison.hpp"

namespace modal_exact_gate {

inline void gate(const std::string& case_id, double dt) {
  const auto ref = run_scheme(case_id, "zhai", kPaperDt);
  const auto now = run_scheme(case_id, "modal-exact", dt);
  const GateErrors e = compare_runs(ref, now);
  EXPECT_LE(e.displacement.value, kDisplacementPeak) << e.displacement.where;
  EXPECT_LE(e.force.value, kForcePeak) << e.force.where;
  EXPECT_LE(e.band_db.value, kBandLevelDb) << e.band_db.where;
  EXPECT_LE(e.sperling.value, kSperling) << e.sperling.where;
  EXPECT_LE(e.safety.value, kSafety) << e.safety.where;
  std::printf("%s: modal-exact at dt = %.3g s (%.1f s) vs zhai at %.3g s (%.1f s): %s\n", case_id.c_str(),
              dt, now.info.wall_s, kPaperDt, ref.info.wall_s, e.summary().c_str());
}

}  // namespace modal_exact_gate
