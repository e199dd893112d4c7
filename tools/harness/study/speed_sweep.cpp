#include "tools/harness/study/speed_sweep.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/io/contained_path.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/study/case_processes.hpp"

namespace ttdyn::harness::study {
namespace fs = std::filesystem;

bool SweepRun::complete() const {
  for (const auto& p : points)
    if (p.exit_code != 0) return false;
  return !points.empty();
}

LoadedCase load_sweep_case(const SweepOptions& o) {
  LoadedCase base = load_case(o.case_path, o.overrides);
  if (base.sweep.empty())
    throw InputError(fmt::format("{}: the case declares no [sweep] (speeds_kmh = [...])", o.case_path));
  return base;
}

SweepLayout sweep_layout(const SweepOptions& o, const LoadedCase& base) {
  SweepLayout l;
  l.folder = contained_path(o.out_root, base.base_id, "case id");
  for (const auto& p : base.sweep) {
    const std::string folder = (fs::path(l.folder) / p.name).string();
    l.runs.push_back({o.case_path + "@" + p.name, p.name, folder, folder + ".log"});
  }
  return l;
}

SweepRun run_sweep(const SweepOptions& o) {
  const LoadedCase base = load_sweep_case(o);
  SweepLayout layout = sweep_layout(o, base);
  SweepRun out;
  out.case_id = base.base_id;
  out.folder = layout.folder;
  create_output_folder(out.folder);
  std::vector<CaseProcess>& runs = layout.runs;
  CaseProcessOptions po;
  po.program = o.program;
  po.overrides = o.overrides;
  po.jobs = o.jobs;
  po.progress = o.progress;
  po.label = "sweep " + base.base_id;
  run_case_processes(runs, po);
  for (std::size_t k = 0; k < runs.size(); ++k)
    out.points.push_back({base.sweep[k], runs[k].folder, runs[k].log, runs[k].reused,
                          runs[k].exit_code, runs[k].wall_s});
  if (out.complete()) {
    out.table = (fs::path(out.folder) / "sweep.csv").string();
    write_file_atomically(out.table, sweep_table(base, out.folder));
  }
  return out;
}

std::string sweep_table(const LoadedCase& base, const std::string& folder) {
  std::string s = fmt::format(
      "# Sweep of {} ({}): the metrics of every point, one row per point and metric.\n"
      "# car: the car a metric belongs to (its name began carK.), - for the others.\n"
      "speed[km/h],cars,model,car,metric,unit,value\n",
      base.base_id, base.path);
  // Without sweep.cars every point has the case's own formation (one car unless it says more).
  const auto& formation = base.tree.entries();
  const auto f = formation.find("formation.cars");
  const int base_cars = f == formation.end() || !f->second.value.is_integer()
                            ? 1
                            : static_cast<int>(f->second.value.as_integer());
  for (const auto& p : base.sweep) {
    const auto m = read_channel_csv((fs::path(folder) / p.name / "metrics.csv").string());
    const int cars = p.cars > 0 ? p.cars : base_cars;
    for (const auto& ch : m.channels) {
      std::string car = "-", name = ch.name;
      if (ch.name.rfind("car", 0) == 0) {
        const auto dot = ch.name.find('.');
        const std::string digits = ch.name.substr(3, dot == std::string::npos ? 0 : dot - 3);
        if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos) {
          car = digits;
          name = ch.name.substr(dot + 1);
        }
      }
      s += fmt::format("{},{},{},{},{},{},{:.10e}\n", p.speed_kmh, cars, cars == 1 ? "VTM" : "TTM",
                       car, name, ch.unit.empty() ? "-" : ch.unit, ch.values.at(0));
    }
  }
  return s;
}

}  // namespace ttdyn::harness::study
