#include "tools/harness/report/paper_report.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/io/utc_time.hpp"
#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/v1_convergence.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/report/v2_spectra.hpp"
#include "tools/harness/report/v3_ride_comfort.hpp"
#include "tools/harness/report/v4_curve_safety.hpp"
#include "tools/harness/report/v5_small_curve.hpp"
#include "tools/harness/run/run_case.hpp"
#include "tools/harness/study/case_processes.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;
namespace {

enum class PaperSection { none, v1, v2, v3, v4, v5 };

struct Part {
  std::string title;                // "Figs. 9–10: V1, …"
  std::vector<std::string> cases;   // case ids (files under suites/cases/), each with its variants
  PaperSection section = PaperSection::none;  // the report section that draws it
};

std::vector<Part> parts(bool quick) {
  const std::string tier = quick ? "quick" : "full";
  return {
      {"Figs. 9–10: V1, flexible against equivalent track", {"V1v-" + tier, "V1l-" + tier},
       PaperSection::v1},
      {"Figs. 11–12: V2, car-body and wheel–rail force spectra", {"V2-" + tier}, PaperSection::v2},
      {"Fig. 13: V3, ride comfort against speed", {"V3-" + tier}, PaperSection::v3},
      {"Fig. 14: V4, safety on the 9000 m curve", {"V4-" + tier}, PaperSection::v4},
      {"Fig. 15: V5, the 600 m curve", {"V5-" + tier}, PaperSection::v5},
  };
}

// The runs of one part: every case and variant (a sweep case: its points).
std::vector<study::CaseProcess> part_runs(const Part& p, const std::string& runs_dir,
                                          std::vector<std::string>& notes) {
  std::vector<study::CaseProcess> out;
  for (const auto& id : p.cases) {
    const fs::path file = fs::path(source_dir()) / "suites" / "cases" / (id + ".toml");
    if (!fs::exists(file)) {
      notes.push_back(fmt::format("{}: no case {} (suites/cases/{}.toml)", p.title, id, id));
      continue;
    }
    for (const auto& spec : expand_variants(file.string())) {
      const LoadedCase c = load_case(spec);
      const std::string folder = (fs::path(runs_dir) / c.id).string();
      out.push_back({spec, c.id, folder, folder + ".log"});
    }
  }
  return out;
}

}  // namespace

PaperResult build_paper(const PaperOptions& o) {
  PaperResult result;
  const std::string paper_dir = (fs::path(o.out_dir) / "paper").string();
  const std::string runs_dir = (fs::path(paper_dir) / "runs").string();
  create_output_folder(runs_dir);
  SeriesSource source{runs_dir, "paper-run",
                      o.quick ? "`ttdyn paper --quick`" : "`ttdyn paper`"};
  source.quick_tier = o.quick;
  source.full_tier = !o.quick;
  Report rep;
  rep.title = fmt::format("ttdyn paper — Ling et al., Figs. 9–15 and the claims of §4 ({} tier)",
                          o.quick ? "quick" : "full");
  rep.header_lines.push_back(fmt::format("git revision {}, compiler {}, build type {}, written {}",
                                         git_revision(), TTDYN_COMPILER, TTDYN_BUILD_TYPE,
                                         utc_now_readable()));
  rep.header_lines.push_back(
      "Every figure and claim below is drawn from the run folders under runs/ made by this "
      "command (each case's run.toml gives its case hash, parameter hash and revision), not from "
      "the golden folders.");
  DataTable runs_table;
  runs_table.title = "The runs behind this page";
  runs_table.header = {"part", "case", "run", "wall time [s]"};
  for (const Part& part : parts(o.quick)) {
    const auto t0 = std::chrono::steady_clock::now();
    auto runs = part_runs(part, runs_dir, rep.notes);
    study::CaseProcessOptions po;
    po.program = o.program;
    po.jobs = o.jobs;
    po.progress = o.progress;
    po.label = "paper";
    study::run_case_processes(runs, po);
    for (const auto& r : runs) {
      ++result.runs;
      if (r.exit_code != 0) ++result.failed_runs;
      const std::string how = r.reused          ? "reused"
                              : r.exit_code == 0 ? "ran"
                                                 : fmt::format("FAILED (exit {}, {})", r.exit_code, r.log);
      runs_table.rows.push_back(
          {part.title, r.name, how, r.reused ? "–" : fmt::format("{:.1f}", r.wall_s)});
    }
    if (part.section == PaperSection::v1) {
      rep.append(v1_track_comparison_section(paper_dir, source));
      if (!o.quick) rep.append(v1_convergence_section(source));
    } else if (part.section == PaperSection::v2) {
      rep.append(v2_spectra_section(paper_dir, source));
    } else if (part.section == PaperSection::v3) {
      rep.append(v3_ride_comfort_section(paper_dir, source));
    } else if (part.section == PaperSection::v4) {
      rep.append(v4_curve_safety_section(paper_dir, source));
    } else if (part.section == PaperSection::v5) {
      rep.append(v5_small_curve_section(paper_dir, source));
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.part_wall_s.emplace_back(part.title, wall);
    rep.header_lines.push_back(fmt::format("{}: {:.0f} s", part.title, wall));
  }
  rep.tables.push_back(runs_table);
  result.index_html = write_html_report(rep, paper_dir);
  return result;
}

}  // namespace ttdyn::harness::report
