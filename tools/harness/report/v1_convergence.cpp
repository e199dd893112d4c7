#include "tools/harness/report/v1_convergence.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;

Report v1_convergence_section(const SeriesSource& source) {
  Report r;
  const std::string& golden_root = source.root;
  ClaimsTable table;
  table.title = "V1 convergence: time step and rail modes (full cases, 420 m window)";
  table.source = fmt::format(
      "peaks of the {} series of V1v-full / V1l-full against their @dt-half (0.7e−5 s) and "
      "@modes-2000 variants; converged when the peak moves by at most {:g} %",
      source.name, 100.0 * kConvergedPeakChange);
  struct Refinement {
    std::string variant, what;
  };
  const Refinement refinements[] = {{"dt-half", "Δt 1.4e−5 → 0.7e−5 s"},
                                    {"modes-2000", "modes 1000 → 2000"}};
  for (const bool vertical : {true, false}) {
    const std::string base = vertical ? "V1v-full" : "V1l-full";
    const fs::path ref = fs::path(golden_root) / base / "series.csv";
    if (!fs::exists(ref)) {
      r.notes.push_back(fmt::format("V1 convergence: {} absent ({})", source.folder(base),
                                    source.remedy_for(base)));
      continue;
    }
    const auto reference = read_channel_csv(ref.string());
    const std::string d = vertical ? "z" : "y", f = vertical ? "P" : "Q";
    const std::string dir = vertical ? "vertical" : "lateral";
    const std::vector<std::string> forces = {"car1.ws1.L." + f, "car1.ws1.R." + f};
    const PeakQuantity quantities[] = {
        {"wheelset 1 " + dir + " displacement", {"car1.ws1." + d}, "m", 0.0},
        {"wheelset 1 wheel–rail force " + f + " (unfiltered series)", forces, "N", 0.0},
        {"wheelset 1 wheel–rail force " + f + " (30 Hz low-passed)", forces, "N", 30.0},
    };
    for (const auto& ref_step : refinements) {
      const std::string id = base + "@" + ref_step.variant;
      const fs::path p = fs::path(golden_root) / id / "series.csv";
      if (!fs::exists(p)) {
        r.notes.push_back(fmt::format("V1 convergence: {} absent ({})", source.folder(id),
                                      source.remedy_for(id)));
        continue;
      }
      const auto refined = read_channel_csv(p.string());
      for (const auto& q : quantities) {
        const double a = peak_magnitude(reference, q);
        const double b = peak_magnitude(refined, q);
        const double rel = a > 0.0 ? b / a - 1.0 : std::nan("");
        const double scale = q.unit == "m" ? 1e3 : 1e-3;
        ClaimRow row;
        row.claim = fmt::format("{}: peak {} converged under {}", base, q.label, ref_step.what);
        row.paper_value = "Δt = 1.4e−5 s, 1000 modes";
        row.our_value = fmt::format("{:.4g} → {:.4g} {} ({:+.2f} %)", a * scale, b * scale,
                                    q.unit == "m" ? "mm" : "kN", 100.0 * rel);
        row.holds = std::isfinite(rel) && std::abs(rel) <= kConvergedPeakChange;
        row.note = fmt::format("{} vs {}", source.folder(base), source.folder(id));
        table.rows.push_back(row);
      }
    }
  }
  if (!table.rows.empty()) r.claims.push_back(table);
  return r;
}

}  // namespace ttdyn::harness::report
