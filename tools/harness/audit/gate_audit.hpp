#pragma once
// The gate, audited (mutation testing): does the golden gate catch a 1 % change of each declared
// model parameter, and is every case bit-for-bit deterministic?
//
//   1. Cost: each case spec (a case or one of its variants) is probed — built, statically solved and
//      run for a few hundred steps (RunOptions::probe_steps) — and its cost estimated as set-up time
//      plus the probe's time per step × the steps the case asks for. Cases are ordered by it,
//      cheapest first (ties by id).
//   2. Determinism, on representatives: the cheapest case of each code path not yet covered —
//      runner kind, track model, formation (one car or a train: only a train's car and connection
//      loops are threaded) and irregularity kind — runs as written and once more, a vehicle case
//      with run.threads = 2 (one repeat proves both: identical to the first run, and independent
//      of the thread count). Every series and metric value must be bit-identical to the first run.
//      With repeat_every_case, every case is repeated so.
//   3. Perturbations: each parameter is scaled by (1 + step) and (1 − step), one at a time, and the
//      cases that hold its key run against their goldens cheapest first; the first failing check
//      stops the search ("caught"). A case must pass its golden check as written before it judges
//      (else it could "catch" anything): that run is made the first time a case is needed, and a
//      case no perturbation and no repeat needs is not run at all (the golden gate runs it). A
//      case that refuses the perturbed input (InputError) or stops it (run-away) also fails the
//      gate, so it catches too. A perturbation no case catches is ESCAPED.
#include <ostream>
#include <string>
#include <vector>

#include "tools/harness/audit/gate_parameters.hpp"

namespace ttdyn::harness::audit {

struct GateAuditOptions {
  std::vector<std::string> case_specs;  // every case spec to audit (variants expanded)
  std::string golden_root;              // empty: <source>/golden
  double step = 0.01;                   // the relative perturbation (+ and −)
  bool determinism = true;              // false: skip the repeats (a partial audit, never a pass)
  bool repeat_every_case = false;       // repeat every case, not one per code path
  long probe_steps = 300;               // time-loop steps of the cost probe
  std::ostream* progress = nullptr;     // one line per run when set
};

struct AuditedCase {
  std::string spec, id, kind;
  std::vector<std::string> paths;  // the code paths it takes: "kind=…", "track=…", "formation=…", …
  double estimate_s = 0.0;   // from the cost probe
  bool judged = false;       // run as written and compared with its golden folder
  double cost_s = 0.0;       // wall time of that run
  bool baseline_pass = false;
  std::string baseline_message;  // the first failure when it does not pass
};

struct DeterminismCheck {
  std::string case_id, repeat;  // repeat: "second run" or "run.threads=2"
  std::vector<std::string> covers;  // the code paths it is the representative of
  bool identical = false;
  std::string difference;       // the first differing channel and sample, when not identical
};

struct Perturbation {
  std::string key;
  double factor = 1.0;
  std::vector<std::string> also;  // keys scaled with it (GateParameter::also)
  std::string caught_by;       // case id; empty = escaped
  std::string worst_channel, worst_norm, unit;  // the failed check with the largest value/tolerance
  double worst_value = 0.0, worst_tolerance = 0.0;  // when escaped: the closest check of all cases
  double relative_change = 0.0;  // of that check: rms-rel/max-rel value, or |new−golden|/|golden| of
                                 // a metric; NaN where the norm has none (max-abs, rms, band-db)
  std::size_t cases_run = 0;
  std::string note;            // "no case holds this key", "refused: …"
  bool escaped() const { return caught_by.empty(); }
};

struct GateAudit {
  std::vector<AuditedCase> cases;  // in cost order
  std::vector<DeterminismCheck> determinism;
  std::vector<Perturbation> perturbations;
  double wall_s = 0.0;
  bool determinism_skipped = false;
  std::size_t caught() const;
  bool deterministic() const;
  bool baselines_pass() const;  // of every case judged
  // Every perturbation caught, every repeat run and identical, every judged case passes as written.
  bool passed() const;
};

GateAudit run_gate_audit(const std::vector<GateParameter>& parameters, const GateAuditOptions& opt);

// The table as markdown (per parameter and sign: caught by, worst channel, its norm value), the kill
// rate, the determinism repeats and the cost order; and the same as JSON.
std::string gate_audit_markdown(const GateAudit& a);
std::string gate_audit_json(const GateAudit& a, const std::vector<GateParameter>& parameters);

}  // namespace ttdyn::harness::audit
