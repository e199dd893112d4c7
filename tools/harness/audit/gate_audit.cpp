#include "tools/harness/audit/gate_audit.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/run_case.hpp"

namespace ttdyn::harness::audit {
namespace {

using golden::CheckResult;

// The first difference between two tables, bit for bit ("" when identical): a refactoring that
// reorders floating-point operations changes the last bit, so nothing looser is asked.
std::string first_difference(const system::ChannelTable& a, const system::ChannelTable& b,
                             const std::string& what) {
  if (a.channels.size() != b.channels.size())
    return fmt::format("{}: {} vs {} channels", what, a.channels.size(), b.channels.size());
  for (std::size_t k = 0; k < a.channels.size(); ++k) {
    const auto& ca = a.channels[k];
    const auto& cb = b.channels[k];
    if (ca.header() != cb.header())
      return fmt::format("{}: channel {} is {} vs {}", what, k, ca.header(), cb.header());
    if (ca.values.size() != cb.values.size())
      return fmt::format("{}: {}: {} vs {} samples", what, ca.name, ca.values.size(),
                         cb.values.size());
    for (std::size_t i = 0; i < ca.values.size(); ++i)
      if (std::bit_cast<std::uint64_t>(ca.values[i]) != std::bit_cast<std::uint64_t>(cb.values[i]))
        return fmt::format("{}: {} sample {}: {:.17g} vs {:.17g}", what, ca.name, i, ca.values[i],
                           cb.values[i]);
  }
  return "";
}

std::string run_difference(const RunOutput& a, const RunOutput& b) {
  std::string d = first_difference(a.series, b.series, "series");
  return d.empty() ? first_difference(a.metrics, b.metrics, "metrics") : d;
}

// How far a check is from failing: value / tolerance (∞ for a check that could not be computed).
double severity(const CheckResult& r) {
  if (!std::isfinite(r.value)) return std::numeric_limits<double>::infinity();
  if (r.tolerance > 0.0) return r.value / r.tolerance;
  return r.value > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

void record_worst(Perturbation& p, const CheckResult& r) {
  p.worst_channel = r.channel;
  p.worst_norm = r.norm;
  p.unit = r.unit;
  p.worst_value = r.value;
  p.worst_tolerance = r.tolerance;
  if (r.is_metric)
    p.relative_change = r.golden_value != 0.0 ? std::abs(r.new_value - r.golden_value) /
                                                    std::abs(r.golden_value)
                                              : std::numeric_limits<double>::quiet_NaN();
  else if (r.norm == "rms-rel" || r.norm == "max-rel")
    p.relative_change = r.value;
  else
    p.relative_change = std::numeric_limits<double>::quiet_NaN();
}

// The code paths a case takes, each a "name=value" the determinism repeat must cover once:
// the runner, and for a vehicle case its track model and formation (a train's car and connection
// loops are the threaded code, run.threads), and the irregularity generator.
std::vector<std::string> code_paths(const LoadedCase& c) {
  const ParamTree& t = c.tree;
  std::vector<std::string> p{"kind=" + c.kind};
  if (c.kind == "vehicle") {
    p.push_back("track=" + t.text_or("track.model", "rigid"));
    const bool train = t.has("formation.cars") && t.integer("formation.cars", Range::positive()) > 1;
    p.push_back(train ? "formation=train" : "formation=one car");
  }
  if (t.has("irregularity.kind")) p.push_back("irregularity=" + t.text("irregularity.kind"));
  return p;
}

// Loads the case and estimates its cost from a short probe: set-up and static solution as in the
// real run, then the time loop's cost per step over probe_steps extrapolated to the steps the case
// asks for. A case that cannot even be probed is judged (failed) here: it judges nothing.
AuditedCase probe_case(const std::string& spec, long probe_steps, std::ostream* progress) {
  AuditedCase out;
  out.spec = spec;
  const LoadedCase c = load_case(spec);
  out.id = c.id;
  out.kind = c.kind;
  out.paths = code_paths(c);
  try {
    RunOptions o;
    o.probe_steps = probe_steps;
    const RunInfo i = run_case(load_case(spec), o).info;
    out.estimate_s = i.wall_s;
    if (i.steps > 0 && i.planned_steps > i.steps)
      out.estimate_s += i.loop_s * double(i.planned_steps - i.steps) / double(i.steps);
  } catch (const std::exception& e) {  // InputError or RunAwayError: the case cannot be a judge
    out.judged = true;
    out.baseline_message = e.what();
    out.estimate_s = std::numeric_limits<double>::infinity();
  }
  if (progress) *progress << fmt::format("audit: {} probed: {:.2f} s estimated\n", c.id, out.estimate_s);
  return out;
}

// Runs the case as written and judges it against its golden folder: only a case that passes may
// judge a perturbation. Returns the run (empty when it could not be made).
RunOutput judge_as_written(AuditedCase& out, const std::string& golden_root, std::ostream* progress) {
  out.judged = true;
  RunOutput first;
  try {
    const std::string gdir = golden::golden_dir(golden_root, out.id);
    if (!std::filesystem::exists(std::filesystem::path(gdir) / "manifest.toml"))
      throw InputError(fmt::format("no golden folder {}", gdir));
    const golden::GoldenFolder g = golden::read_golden(gdir);
    first = run_case(load_case(out.spec));
    const golden::Comparison cmp = golden::compare_with_golden(g, first);
    out.baseline_pass = cmp.passed();
    for (const auto& r : cmp.checks)
      if (!r.pass && out.baseline_message.empty()) out.baseline_message = r.message;
  } catch (const std::exception& e) {  // InputError or RunAwayError: the case cannot be a judge
    out.baseline_message = e.what();
    return RunOutput{};
  }
  out.cost_s = first.info.wall_s;
  if (progress) *progress << fmt::format("audit: {} as written: {} ({:.2f} s)\n", out.id,
                                         out.baseline_pass ? "pass" : "FAIL", out.cost_s);
  return first;
}

// The repeat of a case's run as written: a vehicle case with run.threads = 2 (identical bits then
// prove the repeat and the thread independence at once), any other once more as written.
// run.threads is optional (absent from the case files, so --set cannot reach it): it is added to
// the resolved tree as a case file would.
DeterminismCheck repeat_run(const AuditedCase& c, const RunOutput& first) {
  LoadedCase again = load_case(c.spec);
  std::string repeat = "second run";
  if (c.kind == "vehicle") {
    ParamEntry threads;
    threads.value = toml::value(2);
    threads.file = "audit gate";
    if (!again.tree.has("run.threads")) again.tree.insert("run.threads", threads);
    else again.tree.set("run.threads", "2", "audit gate");
    repeat = "run.threads=2";
  }
  try {
    const std::string d = run_difference(first, run_case(again));
    return {c.id, repeat, {}, d.empty(), d};
  } catch (const std::exception& e) {  // a repeat that stops where the first run did not differs
    return {c.id, repeat, {}, false, fmt::format("the repeat stopped: {}", e.what())};
  }
}

// Determinism on representatives: cheapest first, a case is repeated when it takes a code path no
// earlier repeat took (every case with repeat_every_case). A case whose run as written could not
// be made covers nothing, so the next case on its paths is repeated instead.
void repeat_representatives(GateAudit& a, const GateAuditOptions& opt, const std::string& root) {
  std::set<std::string> covered;
  for (auto& c : a.cases) {
    std::vector<std::string> fresh;
    for (const auto& p : c.paths)
      if (!covered.count(p)) fresh.push_back(p);
    if ((fresh.empty() && !opt.repeat_every_case) || c.judged) continue;
    const RunOutput first = judge_as_written(c, root, opt.progress);
    if (first.series.channels.empty()) continue;
    covered.insert(fresh.begin(), fresh.end());
    DeterminismCheck d = repeat_run(c, first);
    d.covers = fresh;
    if (opt.progress)
      *opt.progress << fmt::format("audit: {} {}: {}\n", d.case_id, d.repeat,
                                   d.identical ? "identical" : "DIFFERS");
    a.determinism.push_back(std::move(d));
  }
}

// One perturbation through the judging cases, cheapest first, until one catches it.
Perturbation perturb(const GateParameter& param, double factor, std::vector<AuditedCase>& cases,
                     const std::vector<LoadedCase>& loaded, const GateAuditOptions& opt,
                     const std::string& golden_root) {
  const std::string& key = param.key;
  Perturbation p;
  p.key = key;
  p.factor = factor;
  p.also = param.also;
  const std::string factor_text = fmt::format("{}", factor);  // shortest round-trip text
  double closest = -1.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!loaded[i].tree.has(key)) continue;
    if (!cases[i].judged) judge_as_written(cases[i], golden_root, opt.progress);
    if (!cases[i].baseline_pass) continue;
    ++p.cases_run;
    golden::CaseCheckOptions co;
    co.overrides = {{Override::Kind::scale, key, factor_text}};
    for (const auto& k : param.also)
      if (loaded[i].tree.has(k)) co.overrides.push_back({Override::Kind::scale, k, factor_text});
    co.golden_root = golden_root;
    co.write_artifacts = false;
    try {
      const golden::CaseCheck r = golden::check_case(cases[i].spec, co);
      double worst = -1.0;
      for (const auto& c : r.comparison.checks) {
        const double s = severity(c);
        const bool counts = r.passed() ? s > closest : (!c.pass && s > worst);
        if (!counts) continue;
        (r.passed() ? closest : worst) = s;
        record_worst(p, c);
      }
      if (!r.passed()) p.caught_by = cases[i].id;
    } catch (const std::exception& e) {  // refused input or a run-away: the gate does not pass
      p.caught_by = cases[i].id;
      p.worst_channel.clear();  // not a check's verdict: the note says what stopped it
      p.note = fmt::format("refused: {}", e.what());
    }
    if (opt.progress)
      *opt.progress << fmt::format("audit: {} ×{}: {} {}\n", key, factor_text, cases[i].id,
                                   p.escaped() ? "passes" : "CATCHES");
    if (!p.escaped()) return p;
  }
  if (p.cases_run == 0) p.note = "no audited case holds this key";
  return p;
}

}  // namespace

std::size_t GateAudit::caught() const {
  return static_cast<std::size_t>(std::count_if(perturbations.begin(), perturbations.end(),
                                                [](const Perturbation& p) { return !p.escaped(); }));
}
bool GateAudit::deterministic() const {
  return std::all_of(determinism.begin(), determinism.end(),
                     [](const DeterminismCheck& d) { return d.identical; });
}
bool GateAudit::baselines_pass() const {
  return std::all_of(cases.begin(), cases.end(),
                     [](const AuditedCase& c) { return !c.judged || c.baseline_pass; });
}
bool GateAudit::passed() const {
  return caught() == perturbations.size() && !determinism_skipped && deterministic() &&
         baselines_pass();
}

GateAudit run_gate_audit(const std::vector<GateParameter>& parameters, const GateAuditOptions& opt) {
  if (!(opt.step > 0.0 && opt.step < 1.0))
    throw InputError(fmt::format("audit: --step {}: must lie in (0, 1)", opt.step));
  const auto t0 = std::chrono::steady_clock::now();
  const std::string root = opt.golden_root.empty() ? golden::default_golden_root() : opt.golden_root;
  GateAudit a;
  a.determinism_skipped = !opt.determinism;
  // A key that is not a number fails fast, before any run.
  for (const auto& p : parameters)
    for (const auto& spec : opt.case_specs)
      if (load_case(spec).tree.has(p.key)) {
        load_case(spec, {{Override::Kind::scale, p.key, "1"}});
        break;
      }
  for (const auto& spec : opt.case_specs)
    a.cases.push_back(probe_case(spec, opt.probe_steps, opt.progress));
  // Cheapest first by the probe's estimate (a case that could not be probed sorts last).
  std::stable_sort(a.cases.begin(), a.cases.end(), [](const AuditedCase& x, const AuditedCase& y) {
    return x.estimate_s != y.estimate_s ? x.estimate_s < y.estimate_s : x.id < y.id;
  });
  std::vector<LoadedCase> loaded;
  for (const auto& c : a.cases) loaded.push_back(load_case(c.spec));
  if (opt.determinism) repeat_representatives(a, opt, root);
  for (const auto& p : parameters)
    for (const double f : {1.0 + opt.step, 1.0 - opt.step})
      a.perturbations.push_back(perturb(p, f, a.cases, loaded, opt, root));
  a.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace ttdyn::harness::audit
