#pragma once
// golden/<case-id>/manifest.toml: provenance of a golden folder and the tolerances that differ from
// the documented defaults (golden_folder.hpp, tools/harness/golden/README.md), each with its reason;
// every channel of series.csv and metric of metrics.csv the manifest does not list is gated at its
// default (docs/model.md §11). Example:
//
//   [golden]
//   case = "H0-quarter-car"
//   case_path = "suites/cases/H0-quarter-car.toml"
//   case_hash = "9b1c..."        # FNV-1a 64 of the case file (tools/harness/case/case_file.hpp)
//   params_hash = "77e0..."      # FNV-1a 64 of the resolved parameter tree
//   git_revision = "f1dd1f2..."  # model revision that produced it
//   compiler = "GNU 12.2.0"
//   build_type = "Release"
//   date = "2026-12-13T10:21:22Z"
//   dt = 1.0e-4                  # solver step [s]
//   scheme = "zhai"              # run.scheme that made it (docs/model.md §8); absent: "zhai"
//   series_rows = 2001
//   series_rate = 1000.0         # rows per unit of the abscissa [1/s]
//   series_decimation = 10       # solver steps per row
//   series_filter = "anti-aliased: …"  # how the rows were taken from the steps (docs/model.md §17)
//   series = false               # only in a metrics-only folder (the case's [golden] series = false):
//                                # no series.csv, the gate compares the metrics alone
//
//   [[channel]]                  # an override: replaces the channel's default; a channel may have
//   name = "body.z"              # several entries (one per norm), together they replace it
//   norm = "correlation"         # max-abs | max-rel | rms | rms-rel | correlation | band-db
//   tolerance = 1.0e-4           # > 0
//   reason = "…"                 # required: the physics or numerics that need it
//   # significant = 0.1          # max-rel: fraction of the golden peak that is "significant"
//   # bands = [[1.0, 2.0], [2.0, 4.0]]   # band-db: [lo, hi) in abscissa units
//
//   [[metric]]                   # an override of a metric's default
//   name = "static.car_relative_residual"
//   abs = 1.0e-5                 # metric units
//   rel = 0.0                    # abs and rel >= 0, not both 0
//   reason = "…"
#include <map>
#include <string>
#include <vector>

#include "tools/harness/golden/norms.hpp"

namespace ttdyn::harness::golden {

struct GoldenInfo {
  std::string case_id, case_path, case_hash, params_hash, git_revision, compiler, build_type;
  std::string date;  // ISO 8601, UTC
  double dt = 0.0;
  // The integration scheme the golden run used (run.scheme, docs/model.md §8): a folder keeps the
  // scheme it was made with. Manifests written before the key existed were all made with "zhai".
  std::string scheme = "zhai";
  long series_rows = 0;
  double series_rate = 0.0;
  long series_decimation = 0;
  std::string series_filter;  // ChannelRecorder::describe; "" in manifests older than the filter
  // false: a metrics-only folder (no series.csv; series_rows 0); absent from the text when true.
  bool series = true;
};

// A manifest entry: a tolerance other than the default, and why it is needed.
struct ChannelOverride {
  ChannelTolerance tolerance;
  std::string reason;
};
struct MetricOverride {
  MetricTolerance tolerance;
  std::string reason;
};

struct GoldenManifest {
  GoldenInfo info;
  std::vector<ChannelOverride> channels;
  std::vector<MetricOverride> metrics;
  // Where each read key stood, for the checks made after reading (a channel the series lacks):
  // "channel[k].name", "metric[k].name", "golden.<key>" → line in `file`.
  std::string file;
  std::map<std::string, long> key_lines;
  // "file:line: key" of a read key ("file: key" when it was not in the file).
  std::string place(const std::string& key) const;
  // The overrides of one channel / metric (empty, nullptr: it is gated at its default).
  std::vector<ChannelOverride> channel_overrides(const std::string& name) const;
  const MetricOverride* metric_override(const std::string& name) const;
};

// Reads and validates a manifest. Throws InputError naming file:line and the key on an unknown
// key, a wrong type, an unknown norm, a tolerance that is not > 0, an entry without a reason, a
// duplicate metric, or a band-db entry without bands. Whether the named channels and metrics exist
// is checked against the series by read_golden.
GoldenManifest read_manifest(const std::string& path);
GoldenManifest parse_manifest(const std::string& text, const std::string& name);

// The manifest as TOML text (read_manifest(manifest_text(m)) == m up to float round trip,
// which is exact: numbers are written with 17 significant digits).
std::string manifest_text(const GoldenManifest& m);

}  // namespace ttdyn::harness::golden
