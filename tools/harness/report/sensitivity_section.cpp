#include "tools/harness/report/sensitivity_section.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace ttdyn::harness::report {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

}  // namespace

Report sensitivity_section(const std::string& out_dir) {
  Report r;
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "sensitivity";
  std::ifstream in(dir / "ride_sensitivity.csv");
  if (!in) return r;
  DataTable t;
  t.title = "Inter-car parameters: sensitivity of the ride quantities";
  t.header = {"run", "car", "P_lat 0.5–4 Hz [(m/s²)²]", "× baseline", "P_vert 0.5–4 Hz [(m/s²)²]",
              "× baseline", "W_lat", "W_vert"};
  std::string line, provenance;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      provenance += (provenance.empty() ? "" : " ") + line.substr(line.size() > 1 ? 2 : 1);
      continue;
    }
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    const auto c = split_csv(line);
    if (c.size() < 11) continue;
    if (!c[10].empty()) {
      t.rows.push_back({c[0], "–", "did not complete: " + c[10], "", "", "", "", ""});
      continue;
    }
    t.rows.push_back({c[0], c[3], c[4], c[8], c[5], c[9], c[6], c[7]});
  }
  if (t.rows.empty()) return r;
  t.caption = provenance + ". Made by `ttdyn sensitivity` (not rerun by the report).";
  r.tables.push_back(t);
  const auto png = dir / "ride_sensitivity_lateral.png";
  if (std::filesystem::exists(png))
    r.figures.push_back(FigureRef{"Inter-car sensitivity: lateral band power relative to the baseline",
                                  png.string(), (dir / "ride_sensitivity_lateral.svg").string(),
                                  "runs in the order of the sensitivity table (0 = baseline)"});
  return r;
}

}  // namespace ttdyn::harness::report
