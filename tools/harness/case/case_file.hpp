#pragma once
// A case file (suites/cases/*.toml, schema in suites/cases/README.md) resolved into one
// parameter tree: the case's own keys, plus each parameter set it names in [parameter_sets]
// (reference/data/params/<name>.toml) under the slot's prefix, with the case's tables of the same
// slot name overriding single keys of the set. Then the variant's settings (if one is asked for)
// and the --set / --scale overrides are applied, in that order.
//
// Variants (docs/model.md §11 "one folder per case variant"): a case file may declare
//   [variants.<name>]
//   description = "…"
//   set = ["track.model=equivalent", …]   # the same key=value form as --set
// A case spec "<file>@<name>" (or "<id>@<name>" where a case id is accepted) loads that variant;
// its id is "<case-id>@<name>" (so its golden folder is golden/<case-id>@<name>/). The [variants]
// tables never reach the model's tree. The points of a [sweep] (sweep_points.hpp) load the same
// way, "<file>@v300-c8", and neither does [sweep]. A sweep case stands for its points: where a case
// is expanded to its variants (check, golden update, the quick audit) its base is left out.
//
// What the case's golden folders keep (tools/harness/golden/README.md): by default series.csv,
// metrics.csv and the manifest;
//   [golden]
//   series = false      # metrics.csv and the manifest only (a full sweep's points)
// Like [sweep], [golden] never reaches the model's tree (nor the parameter hash).
#include <string>
#include <vector>

#include "tools/harness/case/sweep_points.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace ttdyn::harness {

struct Override {
  enum class Kind { set, scale } kind;
  std::string key;
  std::string value;  // text for set, factor for scale
};

struct LoadedCase {
  std::string path;        // the case file (without any @variant)
  std::string id;          // case.id (defaults to the file's stem), + "@<variant>" for a variant
  std::string base_id;     // case.id without the variant
  std::string variant;     // the variant loaded ("" = the case as written)
  std::vector<std::string> variants;  // every variant the file declares, in file order
  std::vector<SweepPoint> sweep;      // the points of its [sweep] (sweep_points.hpp), CASE@<point>
  std::string kind;        // case.kind: which runner builds it ("quarter-car", ...)
  std::string description;
  std::vector<std::string> tags;
  bool golden_series = true;  // [golden] series: whether its golden folders keep series.csv
  std::string case_hash;   // FNV-1a 64 of the case file's bytes, hex
  std::string params_hash; // FNV-1a 64 of the resolved tree's canonical text, hex
  ParamTree tree;
};

// Directory of reference data: $TTDYN_DATA_DIR, else <source>/reference/data.
std::string reference_data_dir();
// The data root: a source tree, or an installed <prefix>/share/ttdyn (the same layout for
// suites/cases/ and reference/data/). In order: $TTDYN_SOURCE_DIR; the folder given to
// use_data_root(); <prefix>/share/ttdyn when the running program is <prefix>/bin/…; else the
// configured source root.
std::string source_dir();
// Makes `dir` this process's data root unless $TTDYN_SOURCE_DIR is set. For programs linking the
// installed package (its ttdynConfig.cmake gives the folder as ttdyn_DATA_DIR).
void use_data_root(const std::string& dir);

// `spec` is a case file path, optionally followed by "@<variant>".
LoadedCase load_case(const std::string& spec, const std::vector<Override>& overrides = {});

// A case spec split into its file and variant ("" when none). A path that exists as a file is
// never split (file names may hold '@').
struct CaseSpec {
  std::string path, variant;
  std::string text() const { return variant.empty() ? path : path + "@" + variant; }
};
CaseSpec split_case_spec(const std::string& spec);

// The spec itself when it names a variant; else the case as written followed by each of its
// variants (what `ttdyn check FILE` and `ttdyn golden update FILE` work through).
std::vector<std::string> expand_variants(const std::string& spec);

// 64-bit FNV-1a as 16 hex digits (stable across machines; not cryptographic).
std::string fnv1a_hex(const std::string& bytes);

}  // namespace ttdyn::harness
