#include "tools/harness/report/sweep_metrics.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/io/channel_csv.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;

std::optional<SweepMetrics> read_sweep_metrics(const LoadedCase& base, const SeriesSource& source,
                                               const std::vector<std::string>& metrics,
                                               const std::string& section,
                                               std::vector<std::string>& notes) {
  SweepMetrics t;
  for (const auto& p : base.sweep) {
    const std::string id = base.base_id + "@" + p.name;
    const fs::path f = fs::path(source.root) / id / "metrics.csv";
    if (!fs::exists(f)) {
      notes.push_back(fmt::format("{}: {} absent ({})", section, source.folder(id),
                                  source.remedy_for(base.path + "@" + p.name)));
      return std::nullopt;
    }
    const auto m = read_channel_csv(f.string());
    auto read_car = [&](int car, int model) {
      for (const std::string& name : metrics) {
        const std::string key = fmt::format("car{}.{}", car, name);
        t[p.speed_kmh][model][name] = m.has(key) ? m[key].values.at(0) : NAN;
      }
    };
    if (p.cars == 1) {
      read_car(1, kVtm);
    } else {
      for (int k : kTtmCars) read_car(k, k);
    }
  }
  for (const auto& [v, models] : t)
    for (int key : {kVtm, kTtmCars[0], kTtmCars[1], kTtmCars[2]})
      if (!models.count(key)) {
        notes.push_back(fmt::format("{}: {} at {:g} km/h has no {} point: the section needs the VTM "
                                    "and an 8-car TTM at every speed",
                                    section, base.base_id, v, key == kVtm ? "VTM" : "TTM"));
        return std::nullopt;
      }
  return t;
}

std::optional<SweepSource> first_complete_sweep(const std::vector<std::string>& case_ids,
                                                const SeriesSource& source,
                                                const std::vector<std::string>& metrics,
                                                const std::string& section,
                                                std::vector<std::string>& notes) {
  for (const std::string& id : case_ids) {
    const bool quick = id.size() >= 6 && id.compare(id.size() - 6, 6, "-quick") == 0;
    if (!(quick ? source.quick_tier : source.full_tier)) continue;
    const fs::path file = fs::path(source_dir()) / "suites" / "cases" / (id + ".toml");
    if (!fs::exists(file)) continue;
    LoadedCase base = load_case(file.string());
    if (auto table = read_sweep_metrics(base, source, metrics, section, notes))
      return SweepSource{std::move(base), std::move(*table)};
  }
  return std::nullopt;
}

Figure sweep_speed_figure(const SweepMetrics& t, const std::string& metric, const std::string& name,
                          const std::string& title, const std::string& ylabel) {
  Figure f;
  f.name = name;
  f.title = title;
  f.xlabel = "speed [km/h]";
  f.ylabel = ylabel;
  const std::pair<int, const char*> lines[] = {{kVtm, "VTM"},
                                               {kTtmCars[0], "TTM leading (car 1)"},
                                               {kTtmCars[1], "TTM middle (car 4)"},
                                               {kTtmCars[2], "TTM trailing (car 8)"}};
  for (const auto& [key, line_title] : lines) {
    FigureSeries s;
    s.title = line_title;
    s.style = "linespoints";
    for (const auto& [v, models] : t)
      if (const auto it = models.find(key); it != models.end()) {
        s.x.push_back(v);
        s.y.push_back(it->second.at(metric));
      }
    f.series.push_back(s);
  }
  return f;
}

std::string vtm_and_ttm_numbers(const SweepModels& models, const std::string& metric) {
  auto w = [&](int key) { return models.at(key).at(metric); };
  return fmt::format("VTM {:.2f}; TTM {:.2f} / {:.2f} / {:.2f}", w(kVtm), w(kTtmCars[0]),
                     w(kTtmCars[1]), w(kTtmCars[2]));
}

}  // namespace ttdyn::harness::report
