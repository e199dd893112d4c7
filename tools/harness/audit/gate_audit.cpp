#include "tools/harness/audit/gate_audit.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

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

// Runs the case as written, judges it against its golden folder, and repeats it for determinism.
AuditedCase audit_case(const std::string& spec, const std::string& golden_root, bool repeat,
                       std::vector<DeterminismCheck>& determinism, std::ostream* progress) {
  AuditedCase out;
  out.spec = spec;
  const LoadedCase c = load_case(spec);
  out.id = c.id;
  out.kind = c.kind;
  const std::string gdir = golden::golden_dir(golden_root, c.id);
  RunOutput first;
  try {
    if (!std::filesystem::exists(std::filesystem::path(gdir) / "manifest.toml"))
      throw InputError(fmt::format("no golden folder {}", gdir));
    const golden::GoldenFolder g = golden::read_golden(gdir);
    first = run_case(c);
    const golden::Comparison cmp = golden::compare_with_golden(g, first);
    out.baseline_pass = cmp.passed();
    for (const auto& r : cmp.checks)
      if (!r.pass && out.baseline_message.empty()) out.baseline_message = r.message;
  } catch (const std::exception& e) {  // InputError or RunAwayError: the case cannot be a judge
    out.baseline_message = e.what();
    return out;
  }
  out.cost_s = first.info.wall_s;
  if (progress) *progress << fmt::format("audit: {} as written: {} ({:.2f} s)\n", c.id,
                                         out.baseline_pass ? "pass" : "FAIL", out.cost_s);
  if (!repeat) return out;
  const RunOutput second = run_case(load_case(spec));
  const std::string d2 = run_difference(first, second);
  determinism.push_back({c.id, "second run", d2.empty(), d2});
  // Only the vehicle runner has a car loop to thread (run.threads; results must not depend on it).
  // run.threads is optional (absent from the case files, so --set cannot reach it): it is added to
  // the resolved tree as a case file would.
  if (c.kind == "vehicle") {
    LoadedCase two = load_case(spec);
    ParamEntry threads;
    threads.value = toml::value(2);
    threads.file = "audit gate";
    if (!two.tree.has("run.threads")) two.tree.insert("run.threads", threads);
    else two.tree.set("run.threads", "2", "audit gate");
    const RunOutput threaded = run_case(two);
    const std::string d3 = run_difference(first, threaded);
    determinism.push_back({c.id, "run.threads=2", d3.empty(), d3});
  }
  return out;
}

// One perturbation through the judging cases, cheapest first, until one catches it.
Perturbation perturb(const GateParameter& param, double factor, const std::vector<AuditedCase>& cases,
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
    if (!cases[i].baseline_pass || !loaded[i].tree.has(key)) continue;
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
  return std::all_of(cases.begin(), cases.end(), [](const AuditedCase& c) { return c.baseline_pass; });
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
  for (const auto& spec : opt.case_specs)
    a.cases.push_back(audit_case(spec, root, opt.determinism, a.determinism, opt.progress));
  // Cheapest first: the measured wall time of the unperturbed run (a case that failed as written
  // judges nothing and sorts last).
  std::stable_sort(a.cases.begin(), a.cases.end(), [](const AuditedCase& x, const AuditedCase& y) {
    if (x.baseline_pass != y.baseline_pass) return x.baseline_pass;
    return x.cost_s != y.cost_s ? x.cost_s < y.cost_s : x.id < y.id;
  });
  std::vector<LoadedCase> loaded;
  for (const auto& c : a.cases) loaded.push_back(load_case(c.spec));
  // A key that is not a number fails fast, before any perturbed run.
  for (const auto& p : parameters)
    for (std::size_t i = 0; i < loaded.size(); ++i)
      if (loaded[i].tree.has(p.key)) {
        load_case(a.cases[i].spec, {{Override::Kind::scale, p.key, "1"}});
        break;
      }
  for (const auto& p : parameters)
    for (const double f : {1.0 + opt.step, 1.0 - opt.step})
      a.perturbations.push_back(perturb(p, f, a.cases, loaded, opt, root));
  a.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace ttdyn::harness::audit
