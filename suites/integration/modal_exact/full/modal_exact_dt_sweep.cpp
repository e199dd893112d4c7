// The largest Δt of the modal-exact scheme's accuracy gate (docs/model.md §8), per case family: a
// program, not a test. It runs the case once with Zhai at the paper's Δt = 1.4e-5 s, then with the
// modal-exact scheme at each given Δt (the time-step guard set to warn, so that Δt past its limit
// can be measured too), and prints one row per Δt: whether every gate quantity holds and the errors.
// A Δt written zhai:DT runs Zhai's method instead: the reference's own error against a smaller step.
// With --out DIR first, every run's folder is written to DIR/<scheme>-<dt>/ (series.csv and the rest)
// for a closer look, e.g. with `ttdyn psd`.
// Usage: modal_exact_dt_sweep [--out DIR] CASE-ID [zhai:]DT... (case ids as in ../gate_comparison.hpp)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "suites/integration/modal_exact/gate_comparison.hpp"
#include "tools/harness/run/run_case.hpp"

using namespace modal_exact_gate;

namespace {

// The time-step guard's limit on the case: its refusal of a far too large Δt names the bounding
// element and the largest Δt it accepts.
constexpr double kFarBeyondAnyLimit = 1e-4;  // s, below the output rate's 5e-4 s

void keep(const std::string& out, const std::string& scheme, double dt,
          const ttdyn::harness::RunOutput& run) {
  if (out.empty()) return;
  char name[64];
  std::snprintf(name, sizeof name, "/%s-%.4g", scheme.c_str(), dt);
  ttdyn::harness::write_run_folder(run, out + name);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  if (argc > 2 && std::string(argv[1]) == "--out") {
    out = argv[2];
    argc -= 2;
    argv += 2;
  }
  if (argc < 3) {
    std::fprintf(stderr, "usage: modal_exact_dt_sweep [--out DIR] CASE-ID [zhai:]DT...\n");
    return 2;
  }
  const std::string case_id = argv[1];
  try {
    std::printf("%s: guard: %s\n", case_id.c_str(),
                guard_refusal(case_id, "modal-exact", kFarBeyondAnyLimit).c_str());
    const auto ref = run_scheme(case_id, "zhai", kPaperDt);
    keep(out, "zhai", kPaperDt, ref);
    std::printf("%s: zhai at %.3g s, %.1f s wall\n", case_id.c_str(), kPaperDt, ref.info.wall_s);
    for (int k = 2; k < argc; ++k) {
      const std::string arg = argv[k];
      const bool zhai = arg.rfind("zhai:", 0) == 0;
      const double dt = std::atof(arg.c_str() + (zhai ? 5 : 0));
      try {
        const auto now = run_scheme(case_id, zhai ? "zhai" : "modal-exact", dt, "warn");
        keep(out, zhai ? "zhai" : "modal-exact", dt, now);
        const GateErrors e = compare_runs(ref, now);
        std::printf("%s dt = %.4g s (%.1f s wall): %s: %s\n", zhai ? "zhai" : "modal-exact", dt, now.info.wall_s,
                    e.holds() ? "holds" : "FAILS", e.summary().c_str());
      } catch (const std::exception& e) {
        std::printf("dt = %.4g s: stopped: %s\n", dt, e.what());
      }
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "modal_exact_dt_sweep: %s\n", e.what());
    return 2;
  }
  return 0;
}
