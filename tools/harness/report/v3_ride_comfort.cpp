#include "tools/harness/report/v3_ride_comfort.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;
namespace {

// The paper's Fig. 13 at 400 km/h (lateral): VTM 2.53; TTM leading, middle, trailing 2.42, 2.28, 2.32.
constexpr double kPaperVtm400 = 2.53;
constexpr double kPaperTtm400[3] = {2.42, 2.28, 2.32};
// A value "matches" the paper's within 10 %: our track is synthesized from the spectrum (the
// paper's is a measured or its own synthesis), our inter-car parameters are estimates (§5).
constexpr double kValueTolerance = 0.10;
// "Close" between the models: within 5 % of the VTM's index (a ride class spans ≈ 0.5 of W).
constexpr double kCloseTolerance = 0.05;
constexpr int kCars[3] = {1, 4, 8};  // leading, middle, trailing

struct Ride {
  double lateral = NAN, vertical = NAN;
};
// speed → model ("VTM" or car number of the TTM) → indices
using Table = std::map<double, std::map<int, Ride>>;  // key 0 = VTM, k = TTM car k

std::optional<Table> read_points(const LoadedCase& base, const SeriesSource& source,
                                 std::vector<std::string>& notes) {
  Table t;
  for (const auto& p : base.sweep) {
    const fs::path f = fs::path(source.root) / (base.base_id + "@" + p.name) / "metrics.csv";
    if (!fs::exists(f)) {
      notes.push_back(fmt::format("V3: {} absent ({})", source.folder(base.base_id + "@" + p.name),
                                  source.remedy_for(base.path + "@" + p.name)));
      return std::nullopt;
    }
    const auto m = read_channel_csv(f.string());
    auto value = [&](const std::string& name) { return m.has(name) ? m[name].values.at(0) : NAN; };
    if (p.cars == 1) {
      t[p.speed_kmh][0] = {value("car1.sperling_lateral"), value("car1.sperling_vertical")};
    } else {
      for (int k : kCars)
        t[p.speed_kmh][k] = {value(fmt::format("car{}.sperling_lateral", k)),
                             value(fmt::format("car{}.sperling_vertical", k))};
    }
  }
  for (const auto& [v, models] : t)
    for (int key : {0, 1, 4, 8})
      if (!models.count(key)) {
        notes.push_back(fmt::format("V3: {} at {:g} km/h has no {} point: the section needs the VTM "
                                    "and an 8-car TTM at every speed",
                                    base.base_id, v, key == 0 ? "VTM" : "TTM"));
        return std::nullopt;
      }
  return t;
}

Figure speed_figure(const Table& t, bool lateral, const std::string& case_id) {
  Figure f;
  f.name = lateral ? "v3_sperling_lateral" : "v3_sperling_vertical";
  f.title = fmt::format("{} Sperling index against speed ({})", lateral ? "Lateral" : "Vertical",
                        case_id);
  f.xlabel = "speed [km/h]";
  f.ylabel = lateral ? "W_lat" : "W_vert";
  const std::pair<int, const char*> lines[] = {
      {0, "VTM"}, {1, "TTM leading (car 1)"}, {4, "TTM middle (car 4)"}, {8, "TTM trailing (car 8)"}};
  for (const auto& [key, title] : lines) {
    FigureSeries s;
    s.title = title;
    s.style = "linespoints";
    for (const auto& [v, models] : t)
      if (const auto it = models.find(key); it != models.end()) {
        s.x.push_back(v);
        s.y.push_back(lateral ? it->second.lateral : it->second.vertical);
      }
    f.series.push_back(s);
  }
  return f;
}

std::string numbers(const Ride& vtm, const std::map<int, Ride>& m, bool lateral) {
  auto w = [&](const Ride& r) { return lateral ? r.lateral : r.vertical; };
  return fmt::format("VTM {:.2f}; TTM {:.2f} / {:.2f} / {:.2f}", w(vtm), w(m.at(1)), w(m.at(4)),
                     w(m.at(8)));
}

std::vector<ClaimRow> claims(const Table& t, const std::string& provenance) {
  std::vector<ClaimRow> rows;
  bool above = true, middle_lowest = true, leading_highest = true, vertical_close = true;
  std::string all_lat, all_vert;
  for (const auto& [v, m] : t) {
    const Ride& vtm = m.at(0);
    const double l1 = m.at(1).lateral, l4 = m.at(4).lateral, l8 = m.at(8).lateral;
    above = above && vtm.lateral > std::max({l1, l4, l8});
    middle_lowest = middle_lowest && l4 < l1 && l4 < l8;
    leading_highest = leading_highest && l1 > l4 && l1 > l8;
    for (int k : kCars)
      vertical_close = vertical_close &&
                       std::abs(m.at(k).vertical - vtm.vertical) <= kCloseTolerance * vtm.vertical;
    all_lat += fmt::format("{}{:g} km/h: {}", all_lat.empty() ? "" : "; ", v, numbers(vtm, m, true));
    all_vert += fmt::format("{}{:g} km/h: {}", all_vert.empty() ? "" : "; ", v, numbers(vtm, m, false));
  }
  const std::string cars = "TTM cars 1 / 4 / 8 (leading / middle / trailing)";
  rows.push_back({"Lateral Sperling index of the VTM above the TTM's at every speed", "VTM > TTM",
                  all_lat, above, fmt::format("VTM against the largest of {}; {}", cars, provenance)});
  auto gap = [&](const std::map<int, Ride>& m) {
    return m.at(0).lateral - (m.at(1).lateral + m.at(4).lateral + m.at(8).lateral) / 3.0;
  };
  const double g_lo = gap(t.begin()->second), g_hi = gap(t.rbegin()->second);
  rows.push_back({"The lateral gap between VTM and TTM grows with speed", "grows",
                  fmt::format("{:+.3f} at {:g} km/h, {:+.3f} at {:g} km/h", g_lo, t.begin()->first,
                              g_hi, t.rbegin()->first),
                  g_hi > g_lo && g_hi > 0.0 && t.size() > 1,  // a gap of the VTM above
                  fmt::format("VTM minus the mean of {}; {}", cars, provenance)});
  rows.push_back({"The middle car has the lowest lateral index of the train", "car 4 lowest", all_lat,
                  middle_lowest, fmt::format("at every speed, among {}; {}", cars, provenance)});
  rows.push_back({"The leading car has the highest lateral index of the train", "car 1 highest",
                  all_lat, leading_highest,
                  fmt::format("at every speed, among {}; {}", cars, provenance)});
  if (const auto it = t.find(400.0); it != t.end()) {
    const auto& m = it->second;
    const double ours[4] = {m.at(0).lateral, m.at(1).lateral, m.at(4).lateral, m.at(8).lateral};
    const double paper[4] = {kPaperVtm400, kPaperTtm400[0], kPaperTtm400[1], kPaperTtm400[2]};
    bool within = true;
    for (int i = 0; i < 4; ++i) within = within && std::abs(ours[i] / paper[i] - 1.0) <= kValueTolerance;
    rows.push_back({"At 400 km/h the lateral indices are VTM 2.53, TTM 2.42 / 2.28 / 2.32",
                    "2.53; 2.42 / 2.28 / 2.32", numbers(m.at(0), m, true), within,
                    fmt::format("holds when each is within {:.0f} % of the paper's; {}",
                                100 * kValueTolerance, provenance)});
  }
  rows.push_back({"On tangent track the vertical indices of VTM and TTM are close", "close", all_vert,
                  vertical_close,
                  fmt::format("holds when every TTM car is within {:.0f} % of the VTM at every "
                              "speed; {}", 100 * kCloseTolerance, provenance)});
  return rows;
}

}  // namespace

Report v3_ride_comfort_section(const std::string& out_dir, const SeriesSource& source) {
  Report r;
  std::optional<Table> table;
  std::optional<LoadedCase> base;
  for (const char* id : {"V3-full", "V3-quick"}) {
    if (!(std::string(id) == "V3-quick" ? source.quick_tier : source.full_tier)) continue;
    const fs::path file = fs::path(source_dir()) / "suites" / "cases" / (std::string(id) + ".toml");
    if (!fs::exists(file)) continue;
    base = load_case(file.string());
    std::vector<std::string> notes;
    table = read_points(*base, source, notes);
    if (table) break;
    r.notes.insert(r.notes.end(), notes.begin(), notes.end());
  }
  if (!table || !base) return r;
  const std::string provenance = fmt::format(
      "{} ({}): the Sperling indices of its {} folders, the largest over both bogie ends and all "
      "5 s windows after the run-in, from the anti-aliased series",
      base->base_id, base->description, source.name);
  const std::string dir = (fs::path(out_dir) / "v3").string();
  fs::create_directories(dir);
  for (bool lateral : {true, false}) {
    const auto files = write_figure(speed_figure(*table, lateral, base->base_id), dir);
    r.figures.push_back({fmt::format("Fig. 13{}: {} Sperling index against speed", lateral ? "a" : "b",
                                     lateral ? "lateral" : "vertical"),
                         files.png, files.svg,
                         fmt::format("{}; VTM and the TTM's cars 1, 4, 8", provenance)});
  }
  ClaimsTable c;
  c.title = "V3 (Fig. 13): ride comfort against speed, VTM and TTM";
  c.source = "the paper §4 (Fig. 13) and its conclusions";
  c.rows = claims(*table, provenance);
  r.claims.push_back(c);
  return r;
}

}  // namespace ttdyn::harness::report
