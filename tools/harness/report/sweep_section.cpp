#include "tools/harness/report/sweep_section.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;

Report sweep_section(const std::string& out_dir, const SeriesSource& source,
                     const SweepSectionSpec& spec) {
  Report r;
  std::vector<std::string> metrics;
  for (const SweepPanel& p : spec.panels) metrics.push_back(p.metric);
  const auto sweep = first_complete_sweep(spec.case_ids, source, metrics, spec.section, r.notes);
  if (!sweep) return r;
  const LoadedCase& base = sweep->base;
  const std::string provenance = fmt::format("{} ({}): {} of its {} folders", base.base_id,
                                             base.description, spec.what, source.name);
  std::string sub = spec.section;
  std::transform(sub.begin(), sub.end(), sub.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::string dir = (fs::path(out_dir) / sub).string();
  fs::create_directories(dir);
  for (const SweepPanel& p : spec.panels) {
    const Figure f = sweep_speed_figure(sweep->table, p.metric, p.figure_name,
                                        fmt::format("{} ({})", p.title, base.base_id), p.ylabel);
    const auto files = write_figure(f, dir);
    r.figures.push_back({p.caption, files.png, files.svg,
                         fmt::format("{}; VTM and the TTM's cars 1, 4, 8", provenance)});
  }
  ClaimsTable c;
  c.title = spec.claims_title;
  c.source = spec.claims_source;
  c.rows = spec.claims(sweep->table, provenance);
  r.claims.push_back(c);
  return r;
}

std::string numbers_at_every_speed(const SweepMetrics& t, const std::string& metric,
                                   double min_speed_kmh) {
  std::string s;
  for (const auto& [v, m] : t)
    if (v > min_speed_kmh)
      s += fmt::format("{}{:g} km/h: {}", s.empty() ? "" : "; ", v, vtm_and_ttm_numbers(m, metric));
  return s;
}

bool at_every_speed(const SweepMetrics& t,
                    const std::function<bool(double speed_kmh, const SweepModels&)>& holds) {
  return std::all_of(t.begin(), t.end(), [&](const auto& e) { return holds(e.first, e.second); });
}

}  // namespace ttdyn::harness::report
