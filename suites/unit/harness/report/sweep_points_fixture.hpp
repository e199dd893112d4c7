#pragma once
// Sweep-point folders written by a test, for the report's speed-sweep sections (V3, V4, V5): a
// metrics.csv per point holding "car<k>.<metric>" for each car, the way the sweep's runs write them
// (tools/harness/report/sweep_metrics.hpp reads them back).
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <fmt/format.h>

#include "suites/support/scratch_folder.hpp"

namespace ttdyn::test {

// metric → value, per model key: 0 = the VTM, 1 / 4 / 8 = the TTM's cars.
using ModelMetrics = std::map<int, std::map<std::string, double>>;

// Writes <root>/<case_id>@<point>/metrics.csv for a point of `cars` cars: the VTM's values for a
// 1-car point, car k's for an 8-car point (a car with no entry gets `filler` for every metric).
inline void write_sweep_point(const std::filesystem::path& root, const std::string& case_id,
                              const std::string& point, const ModelMetrics& m, int cars,
                              double filler) {
  const std::filesystem::path dir = root / (case_id + "@" + point);
  std::filesystem::create_directories(dir);
  const auto& names = m.begin()->second;
  std::string head, values;
  for (int k = 1; k <= cars; ++k) {
    const auto it = m.find(cars == 1 ? 0 : k);
    for (const auto& [name, unused] : names) {
      const double v = it == m.end() ? filler : it->second.at(name);
      head += fmt::format("{}car{}.{}[-]", head.empty() ? "" : ",", k, name);
      values += fmt::format("{}{:.10e}", values.empty() ? "" : ",", v);
    }
  }
  std::ofstream(dir / "metrics.csv") << head << "\n" << values << "\n";
}

// The four points of a quick VTM/TTM sweep at two speeds ("v<lo>-c1", "v<hi>-c8", …) in a fresh
// scratch folder, returned.
inline std::filesystem::path write_two_speed_sweep(const std::string& case_id, int lo_kmh,
                                                   const ModelMetrics& lo, int hi_kmh,
                                                   const ModelMetrics& hi, double filler) {
  const std::filesystem::path root = empty_scratch_folder("golden");
  for (int cars : {1, 8}) {
    write_sweep_point(root, case_id, fmt::format("v{}-c{}", lo_kmh, cars), lo, cars, filler);
    write_sweep_point(root, case_id, fmt::format("v{}-c{}", hi_kmh, cars), hi, cars, filler);
  }
  return root;
}

}  // namespace ttdyn::test
