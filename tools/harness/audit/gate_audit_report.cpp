// The gate audit's table as markdown and JSON (gate_audit.hpp).
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/harness/audit/gate_audit.hpp"
#include "tools/harness/io/json_text.hpp"

namespace ttdyn::harness::audit {
namespace {

std::string signed_percent(double factor) { return fmt::format("{:+.3g} %", (factor - 1.0) * 100.0); }

std::string norm_text(const Perturbation& p) {
  if (p.worst_channel.empty()) return "—";
  const bool dimensionless =
      p.worst_norm == "rms-rel" || p.worst_norm == "max-rel" || p.worst_norm == "correlation";
  return fmt::format("{} {:.3g} (tol {:.3g}{})", p.worst_norm, p.worst_value, p.worst_tolerance,
                     dimensionless || p.unit.empty() ? "" : " " + p.unit);
}

std::string relative_text(const Perturbation& p) {
  if (p.worst_channel.empty() || !std::isfinite(p.relative_change)) return "—";
  return fmt::format("{:.3g}", p.relative_change);
}

double kill_rate_percent(const GateAudit& a) {
  return a.perturbations.empty() ? 100.0 : 100.0 * double(a.caught()) / double(a.perturbations.size());
}

}  // namespace

std::string gate_audit_markdown(const GateAudit& a) {
  std::string s =
      "| parameter | change | caught by | cases run | worst channel | norm value | rel. change |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& p : a.perturbations)
    s += fmt::format("| `{}`{} | {} | {} | {} | {} | {} | {} |\n", p.key,
                     p.also.empty() ? "" : fmt::format(" (with `{}`)", fmt::join(p.also, "`, `")),
                     signed_percent(p.factor),
                     p.escaped() ? "**ESCAPED**" : p.caught_by, p.cases_run,
                     p.worst_channel.empty() ? (p.note.empty() ? "—" : p.note) : p.worst_channel,
                     norm_text(p) + (p.note.empty() || p.worst_channel.empty() ? "" : "; " + p.note),
                     relative_text(p));
  s += fmt::format("\nKill rate: {} of {} perturbations caught ({:.1f} %).\n", a.caught(),
                   a.perturbations.size(), kill_rate_percent(a));
  s += "\nCases, cheapest first (estimated from a short probe run; measured: the run as written, "
       "made only for a case a repeat or a perturbation needs):\n\n";
  for (const auto& c : a.cases)
    s += fmt::format("- {} (estimated {:.2f} s; {}){}\n", c.id, c.estimate_s,
                     c.judged ? fmt::format("as written {:.2f} s", c.cost_s)
                              : std::string("not run: no repeat or perturbation needed it"),
                     !c.judged || c.baseline_pass
                         ? ""
                         : " — FAILS AS WRITTEN, judges nothing: " + c.baseline_message);
  s += "\nDeterminism (bit-identical series and metrics against the run as written; a vehicle case "
       "repeats with run.threads=2), on the cheapest case of each code path — runner kind, track "
       "model, formation, irregularity kind — not on every case:\n\n";
  if (a.determinism_skipped) s += "- SKIPPED (--no-determinism): this partial audit cannot pass\n";
  for (const auto& d : a.determinism)
    s += fmt::format("- {} {}: {}{}\n", d.case_id, d.repeat,
                     d.identical ? "identical" : "DIFFERS: " + d.difference,
                     d.covers.empty() ? "" : fmt::format(" (for {})", fmt::join(d.covers, ", ")));
  s += fmt::format("\nAudit wall time: {:.1f} s. Verdict: {}.\n", a.wall_s,
                   a.passed() ? "PASS" : "FAIL");
  return s;
}

std::string gate_audit_json(const GateAudit& a, const std::vector<GateParameter>& parameters) {
  auto family_of = [&](const std::string& key) {
    for (const auto& p : parameters)
      if (p.key == key) return p.family;
    return std::string();
  };
  std::string s = "{\n  \"perturbations\": [\n";
  for (std::size_t i = 0; i < a.perturbations.size(); ++i) {
    const auto& p = a.perturbations[i];
    s += fmt::format(
        "    {{\"key\": {}, \"family\": {}, \"factor\": {}, \"caught_by\": {}, \"cases_run\": {}, "
        "\"worst_channel\": {}, \"norm\": {}, \"unit\": {}, \"value\": {}, \"tolerance\": {}, "
        "\"relative_change\": {}, \"note\": {}}}{}\n",
        json_string(p.key), json_string(family_of(p.key)), json_number(p.factor),
        p.escaped() ? std::string("null") : json_string(p.caught_by), p.cases_run,
        json_string(p.worst_channel), json_string(p.worst_norm), json_string(p.unit),
        json_number(p.worst_value), json_number(p.worst_tolerance), json_number(p.relative_change),
        json_string(p.note),
        i + 1 < a.perturbations.size() ? "," : "");
  }
  s += "  ],\n  \"cases\": [\n";
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const auto& c = a.cases[i];
    s += fmt::format("    {{\"id\": {}, \"estimate_s\": {}, \"judged\": {}, \"cost_s\": {}, "
                     "\"baseline_pass\": {}, \"message\": {}}}{}\n",
                     json_string(c.id), json_number(c.estimate_s), c.judged ? "true" : "false",
                     json_number(c.cost_s), c.baseline_pass ? "true" : "false",
                     json_string(c.baseline_message), i + 1 < a.cases.size() ? "," : "");
  }
  s += "  ],\n  \"determinism\": [\n";
  for (std::size_t i = 0; i < a.determinism.size(); ++i) {
    const auto& d = a.determinism[i];
    std::string covers;
    for (const auto& p : d.covers) covers += (covers.empty() ? "" : ", ") + json_string(p);
    s += fmt::format("    {{\"case\": {}, \"repeat\": {}, \"covers\": [{}], \"identical\": {}, "
                     "\"difference\": {}}}{}\n",
                     json_string(d.case_id), json_string(d.repeat), covers,
                     d.identical ? "true" : "false", json_string(d.difference),
                     i + 1 < a.determinism.size() ? "," : "");
  }
  s += fmt::format("  ],\n  \"caught\": {}, \"perturbation_count\": {}, \"kill_rate_percent\": {}, "
                   "\"deterministic\": {}, \"determinism_skipped\": {}, \"wall_s\": {}, \"pass\": {}\n}}\n",
                   a.caught(), a.perturbations.size(), json_number(kill_rate_percent(a)),
                   a.deterministic() ? "true" : "false", a.determinism_skipped ? "true" : "false",
                   json_number(a.wall_s),
                   a.passed() ? "true" : "false");
  return s;
}

}  // namespace ttdyn::harness::audit
