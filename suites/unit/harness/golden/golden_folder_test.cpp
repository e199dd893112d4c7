// Golden folder: manifest round trip and validation, the default tolerances and the overrides
// `golden update` keeps, and the whole-run comparison (missing channel, unit change, the gate on a
// 1 % change).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/golden/manifest.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "suites/support/scratch_folder.hpp"

namespace golden_folder_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;
using namespace ttdyn::harness::golden;
using ::testing::HasSubstr;

fs::path golden_scratch(const std::string& name) { return ttdyn::test::empty_scratch_folder(name); }

// A quarter-car-like run: body and wheel displacement (5 Hz and 50 Hz), a zero lateral channel,
// two metrics.
RunOutput synthetic_run(double gain = 1.0) {
  RunOutput r;
  r.info.case_id = "S0-synthetic";
  r.info.case_path = "suites/cases/S0-synthetic.toml";
  r.info.case_hash = "0123456789abcdef";
  r.info.params_hash = "fedcba9876543210";
  r.info.git_revision = "deadbeef";
  r.info.compiler = "GNU 12.2.0";
  r.info.build_type = "Release";
  r.info.dt = 1e-4;
  ttdyn::system::Channel t{"t", "s", {}}, zb{"body.z", "m", {}}, zw{"wheel.z", "m", {}},
      y{"wheel.y", "m", {}};
  for (int i = 0; i <= 500; ++i) {
    const double ti = 1e-3 * i;  // 10 solver steps per row
    t.values.push_back(ti);
    zb.values.push_back(gain * 2e-3 * std::sin(2 * M_PI * 5 * ti));
    zw.values.push_back(gain * 1e-4 * std::sin(2 * M_PI * 50 * ti + 0.3));
    y.values.push_back(0.0);
  }
  r.series.channels = {t, zb, zw, y};
  add_metric(r.metrics, "body.z.amplitude", "m", gain * 2e-3);
  add_metric(r.metrics, "wheel.P.max", "N", gain * 7.1e4);
  return r;
}

// Overrides built member by member: GCC 12 warns (-Wmaybe-uninitialized, a false positive) on
// the nested brace-initialised temporaries.
ChannelOverride channel_override(const std::string& name, Norm norm, double tolerance,
                                 const std::string& why,
                                 std::vector<std::pair<double, double>> bands = {},
                                 double significant = 0.1) {
  ChannelOverride o;
  o.tolerance.channel = name;
  o.tolerance.norm = norm;
  o.tolerance.tolerance = tolerance;
  o.tolerance.significant = significant;
  o.tolerance.bands = std::move(bands);
  o.reason = why;
  return o;
}

MetricOverride metric_override(const std::string& name, double abs, double rel,
                               const std::string& why) {
  MetricOverride o;
  o.tolerance.name = name;
  o.tolerance.abs = abs;
  o.tolerance.rel = rel;
  o.reason = why;
  return o;
}

TEST(Manifest, RoundTripIsExact) {
  GoldenManifest m = make_manifest(synthetic_run(), nullptr);
  EXPECT_TRUE(m.channels.empty());  // a new folder: every channel and metric at its default
  EXPECT_TRUE(m.metrics.empty());
  m.channels.push_back(
      channel_override("body.z", Norm::max_rel, 1.0 / 3.0, "a \"quoted\" why", {}, 0.2));
  m.channels.push_back(
      channel_override("wheel.z", Norm::band_db, 0.5, "bands", {{1.0, 2.5}, {2.5, 1e3}}));
  m.metrics.push_back(metric_override("body.z.amplitude", 1e-9, 0.0, "why"));
  m.metrics.push_back(metric_override("wheel.P.max", 0.0, 1e-4, "why not"));
  m.info.case_id = "quote\"and\\back";
  const GoldenManifest back = parse_manifest(manifest_text(m), "round-trip.toml");
  EXPECT_EQ(back.info.case_id, m.info.case_id);
  EXPECT_EQ(back.info.case_hash, m.info.case_hash);
  EXPECT_EQ(back.info.date, m.info.date);
  EXPECT_EQ(back.info.dt, m.info.dt);  // 17 digits: exact
  EXPECT_EQ(back.info.series_rows, 501);
  EXPECT_EQ(back.info.series_decimation, 10);
  EXPECT_NEAR(back.info.series_rate, 1000.0, 1e-9);
  ASSERT_EQ(back.channels.size(), m.channels.size());
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    const ChannelTolerance &b = back.channels[i].tolerance, &o = m.channels[i].tolerance;
    EXPECT_EQ(b.channel, o.channel);
    EXPECT_EQ(b.norm, o.norm);
    EXPECT_EQ(b.tolerance, o.tolerance);
    EXPECT_EQ(b.significant, o.significant);
    EXPECT_EQ(b.bands, o.bands);
    EXPECT_EQ(back.channels[i].reason, m.channels[i].reason);
  }
  ASSERT_EQ(back.metrics.size(), 2u);
  EXPECT_EQ(back.metrics[1].tolerance.name, "wheel.P.max");
  EXPECT_EQ(back.metrics[1].tolerance.abs, 0.0);
  EXPECT_EQ(back.metrics[1].tolerance.rel, 1e-4);
  EXPECT_EQ(back.metrics[1].reason, "why not");
}

TEST(Manifest, RecordsTheSchemeItWasMadeWithAndOlderFoldersReadAsZhai) {
  RunOutput run = synthetic_run();
  run.info.scheme = "modal-exact";
  const GoldenManifest m = make_manifest(run, nullptr);
  EXPECT_EQ(parse_manifest(manifest_text(m), "scheme.toml").info.scheme, "modal-exact");
  // A manifest from before the key: every golden folder then was made with Zhai's method.
  std::string older = manifest_text(m);
  const auto at = older.find("scheme = ");
  ASSERT_NE(at, std::string::npos);
  older.erase(at, older.find('\n', at) + 1 - at);
  EXPECT_EQ(parse_manifest(older, "older.toml").info.scheme, "zhai");
}

TEST(Manifest, DefaultsFollowTheDocumentedRule) {
  const ttdyn::system::ChannelTable& series = synthetic_run().series;
  const ChannelTolerance t = default_channel_tolerance(series, 0);
  EXPECT_EQ(t.channel, "t");
  EXPECT_EQ(t.norm, Norm::max_abs);
  // 1e-6 of the 1 ms interval + 1e-10 of the 0.5 s span (CSV rounding)
  EXPECT_NEAR(t.tolerance, 1e-6 * 1e-3 + 1e-10 * 0.5, 1e-18);
  EXPECT_EQ(default_channel_tolerance(series, 1).norm, Norm::rms_rel);
  EXPECT_EQ(default_channel_tolerance(series, 1).tolerance, 1e-6);
  const ChannelTolerance zero = default_channel_tolerance(series, 3);
  EXPECT_EQ(zero.channel, "wheel.y");  // identically zero → max-abs 1e-12
  EXPECT_EQ(zero.norm, Norm::max_abs);
  EXPECT_EQ(zero.tolerance, 1e-12);
}

TEST(Manifest, RoundOffChannelsAndSolverResidualsGetAbsoluteDefaults) {
  RunOutput r = synthetic_run();
  // Zero by symmetry but for round-off (as a lateral channel under a vertical defect): 1e-12 m.
  ttdyn::system::Channel noise{"body.y", "m", {}}, acc{"body.ay", "m/s2", {}};
  for (std::size_t i = 0; i < r.series.channels[0].values.size(); ++i) {
    noise.values.push_back(1e-12 * std::sin(0.37 * double(i)));
    acc.values.push_back(2e-6 * std::cos(0.11 * double(i)));  // below the 1e-5 m/s² floor
  }
  r.series.channels.push_back(noise);
  r.series.channels.push_back(acc);
  const ChannelTolerance physical = default_channel_tolerance(r.series, 1);
  EXPECT_EQ(physical.norm, Norm::rms_rel);  // a physical channel (2 mm) keeps rms-rel
  const ChannelTolerance y = default_channel_tolerance(r.series, 4);
  EXPECT_EQ(y.channel, "body.y");
  EXPECT_EQ(y.norm, Norm::max_abs);
  EXPECT_EQ(y.tolerance, 1e-9);
  EXPECT_EQ(default_channel_tolerance(r.series, 5).norm, Norm::max_abs);
  EXPECT_EQ(default_channel_tolerance(r.series, 5).tolerance, 1e-5);
  // An ordinary metric; a residual: the bound, at least; 10 × a larger residual.
  EXPECT_EQ(default_metric_tolerance("pinned_pinned_frequency", "Hz", 1.1e3).abs, default_metric_abs);
  EXPECT_EQ(default_metric_tolerance("pinned_pinned_frequency", "Hz", 1.1e3).rel, default_metric_rel);
  EXPECT_EQ(default_metric_tolerance("body.z.amplitude", "m", 2e-3).abs, 1e-9);
  // A metric with a unit gets its round-off floor as the absolute term (the force's 1e-3 N).
  EXPECT_EQ(default_metric_tolerance("wheel.P.max", "N", 7.1e4).abs, 1e-3);
  EXPECT_EQ(default_metric_tolerance("wheel.P.max", "N", 7.1e4).rel, default_metric_rel);
  // A dimensionless index: ΔP/P̄ of a symmetric case is round-off (5e-11) and moves by O(1).
  EXPECT_EQ(default_metric_tolerance("car1.dP_over_P_max", "-", 5.1e-11).abs, default_index_abs);
  EXPECT_EQ(default_metric_tolerance("static.car_relative_residual", "1", 4.6e-8).abs, 1e-6);
  EXPECT_EQ(default_metric_tolerance("static.car_relative_residual", "1", 4.6e-8).rel, 0.0);
  EXPECT_DOUBLE_EQ(default_metric_tolerance("static.track_relative_residual", "1", 3e-6).abs, 3e-5);
  EXPECT_EQ(round_off_floor("-"), 0.0);  // no floor for dimensionless channels
  // A dB level: a power change of 1e-6 relative (10·log10(1 + 1e-6) = 4.343e-6 dB) whatever the
  // level, so 0.11 dB and -80 dB are held alike.
  EXPECT_NEAR(default_metric_tolerance("psd_100-2000Hz_peak", "dB", 0.11).abs, 4.3429e-6, 1e-10);
  EXPECT_EQ(default_metric_tolerance("psd_100-2000Hz_peak", "dB", -80.0).rel, 0.0);
}

void expect_input_error(const std::string& text, const std::string& what) {
  try {
    parse_manifest(text, "bad.toml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(what)) << text;
  }
}

TEST(Manifest, BadManifestsAreRefusedWithFileLineAndKey) {
  const std::string head = "[golden]\ncase = \"c\"\ncase_hash = \"h\"\ndt = 1e-4\n";
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"l2\"\ntolerance = 1.0\n",
                     "bad.toml:8: channel[0].norm: unknown norm 'l2'");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = -1.0\n",
                     "bad.toml:9: channel[0].tolerance: must be > 0");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = 0\n",
                     "bad.toml:9: channel[0].tolerance: must be > 0");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = 1.0\n",
                     "bad.toml:6: channel[0].reason: missing: a listed tolerance overrides");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = 1.0\n"
                            "reason = \" \"\n",
                     "bad.toml:10: channel[0].reason: empty");
  expect_input_error(head + "\n[[metric]]\nname = \"m\"\nabs = 1e-6\n",
                     "bad.toml:6: metric[0].reason: missing");
  expect_input_error(head + "\n[[metric]]\nname = \"m\"\nabs = 0.0\nrel = 0.0\nreason = \"r\"\n",
                     "metric[0].abs: abs and rel are both 0");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = 1.0\n"
                            "tolerence = 2.0\n",
                     "bad.toml:10: channel[0].tolerence: unknown key");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"band-db\"\ntolerance = 1.0\n",
                     "band-db needs bands");
  expect_input_error(head + "\n[[channel]]\nname = \"z\"\nnorm = \"rms\"\ntolerance = \"tight\"\n",
                     "channel[0].tolerance: expected a number");
  expect_input_error("[golden]\ncase = \"c\"\ndt = 1e-4\n", "golden.case_hash: missing");
  expect_input_error(head + "dt = 2e-4\n", "bad.toml");  // duplicate key: TOML error, named file
  expect_input_error(head + "\n[[metric]]\nname = \"m\"\n", "metric[0].abs: a metric needs");
}

TEST(GoldenFolder, UpdateWritesAFolderThatComparesEqualAndKeepsOverrides) {
  const fs::path root = golden_scratch("update");
  const RunOutput run = synthetic_run();
  const std::string dir = write_golden_folder(run, root.string());
  EXPECT_EQ(dir, (root / "S0-synthetic").string());
  for (const char* f : {"manifest.toml", "series.csv", "metrics.csv"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;

  GoldenFolder g = read_golden(dir);
  EXPECT_TRUE(g.manifest.channels.empty());  // nothing but defaults
  EXPECT_TRUE(g.manifest.metrics.empty());
  const Comparison same = compare_with_golden(g, run);
  // 4 channels + 2 metrics; the %.10e round trip (≤ 5e-11 relative) is far inside 1e-6.
  EXPECT_EQ(same.checks.size(), 6u);
  EXPECT_TRUE(same.passed());
  for (const auto& c : same.checks) EXPECT_TRUE(c.pass) << c.message;

  // Overrides: body.z loosened and with a second norm, wheel.z "overridden" by its own default,
  // a channel the next run will not have, a metric loosened and one set to its default.
  GoldenManifest edited = g.manifest;
  edited.channels.push_back(channel_override("body.z", Norm::rms_rel, 5e-3, "loose"));
  edited.channels.push_back(channel_override("body.z", Norm::correlation, 1e-5, "shape"));
  edited.channels.push_back(channel_override("wheel.z", Norm::rms_rel, default_rms_rel, "same"));
  edited.channels.push_back(channel_override("wheel.y", Norm::max_abs, 1e-6, "gone next run"));
  edited.metrics.push_back(metric_override("body.z.amplitude", 1e-12, 1e-3, "amplitude"));
  const MetricTolerance p_default = default_metric_tolerance("wheel.P.max", "N", 0.0);
  edited.metrics.push_back(metric_override("wheel.P.max", p_default.abs, p_default.rel, "same"));
  write_file_atomically(dir + "/manifest.toml", manifest_text(edited));

  RunOutput next = run;
  next.series.channels.pop_back();  // wheel.y no longer recorded
  write_golden_folder(next, root.string());
  const GoldenManifest kept = read_manifest(dir + "/manifest.toml");
  const auto body = kept.channel_overrides("body.z");
  ASSERT_EQ(body.size(), 2u);
  EXPECT_EQ(body[0].tolerance.tolerance, 5e-3);
  EXPECT_EQ(body[0].reason, "loose");
  EXPECT_EQ(body[1].tolerance.norm, Norm::correlation);
  EXPECT_EQ(body[1].reason, "shape");
  EXPECT_TRUE(kept.channel_overrides("wheel.z").empty());  // equal to the default: dropped
  EXPECT_TRUE(kept.channel_overrides("wheel.y").empty());  // its channel is gone
  EXPECT_EQ(kept.channels.size(), 2u);
  ASSERT_NE(kept.metric_override("body.z.amplitude"), nullptr);
  EXPECT_EQ(kept.metric_override("body.z.amplitude")->tolerance.rel, 1e-3);
  EXPECT_EQ(kept.metric_override("body.z.amplitude")->reason, "amplitude");
  EXPECT_EQ(kept.metric_override("wheel.P.max"), nullptr);
  // The folder gates what it says: body.z by its two overrides, the rest at their defaults.
  const GoldenFolder h = read_golden(dir);
  ASSERT_EQ(h.channel_checks.size(), 4u);  // t, body.z twice, wheel.z
  EXPECT_EQ(h.channel_checks[1].tolerance, 5e-3);
  EXPECT_EQ(h.channel_checks[2].norm, Norm::correlation);
  EXPECT_EQ(h.channel_checks[3].tolerance, default_rms_rel);
  EXPECT_EQ(h.metric_checks[1].rel, default_metric_rel);
  // No temporary or old folder is left behind.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(root)) { (void)e; ++entries; }
  EXPECT_EQ(entries, 1u);
}

TEST(GoldenFolder, OnePercentChangeFailsTheGateAndMissingChannelIsNamed) {
  const fs::path root = golden_scratch("gate");
  const std::string dir = write_golden_folder(synthetic_run(), root.string());
  const GoldenFolder g = read_golden(dir);

  const Comparison moved = compare_with_golden(g, synthetic_run(1.01));
  EXPECT_FALSE(moved.passed());
  // body.z, wheel.z and both metrics move by 1 %; t and the zero channel do not.
  EXPECT_EQ(moved.failures(), 4u);

  RunOutput lacking = synthetic_run();
  lacking.series.channels.erase(lacking.series.channels.begin() + 2);  // wheel.z
  lacking.series.channels[1].unit = "mm";
  const Comparison c = compare_with_golden(g, lacking);
  EXPECT_EQ(c.failures(), 2u);
  bool saw_missing = false, saw_unit = false;
  for (const auto& r : c.checks) {
    if (r.channel == "wheel.z") {
      saw_missing = true;
      EXPECT_THAT(r.message, HasSubstr("missing from the new run"));
    }
    if (r.channel == "body.z") {
      saw_unit = true;
      EXPECT_FALSE(r.pass);
      EXPECT_THAT(r.message, HasSubstr("unit changed from [m] to [mm]"));
    }
  }
  EXPECT_TRUE(saw_missing && saw_unit);

  RunOutput extra = synthetic_run();
  extra.series.channels.push_back({"new.channel", "N", std::vector<double>(501, 1.0)});
  const Comparison e = compare_with_golden(g, extra);
  EXPECT_TRUE(e.passed());  // a new channel is not a regression, but it is reported
  ASSERT_FALSE(e.notes.empty());
  EXPECT_THAT(e.notes.back(), HasSubstr("new channel new.channel is not in the golden folder"));
}

TEST(GoldenFolder, MissingFolderAndNonFiniteRunAreInputErrors) {
  const fs::path root = golden_scratch("missing");
  EXPECT_THROW(read_golden((root / "nope").string()), InputError);
  RunOutput bad = synthetic_run();
  bad.series.channels[1].values[7] = std::nan("");
  EXPECT_THROW(write_golden_folder(bad, root.string()), InputError);
  EXPECT_FALSE(fs::exists(root / "S0-synthetic"));
}

// A metrics-only folder ([golden] series = false): no series.csv, the manifest says so, the gate
// compares the metrics alone — a new run whose series differs entirely passes, one whose metrics
// move by 1 % fails on exactly those two — and a series.csv put beside it is refused.
TEST(GoldenFolder, AMetricsOnlyFolderGatesItsMetricsAlone) {
  const fs::path root = golden_scratch("metrics-only");
  const std::string dir =
      write_golden_folder(synthetic_run(), root.string(), GoldenSeries::left_out);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "series.csv"));
  ASSERT_TRUE(fs::exists(fs::path(dir) / "metrics.csv"));
  const GoldenFolder g = read_golden(dir);
  EXPECT_FALSE(g.manifest.info.series);
  EXPECT_EQ(g.manifest.info.series_rows, 0);
  EXPECT_TRUE(g.channel_checks.empty());
  ASSERT_EQ(g.metric_checks.size(), 2u);

  RunOutput other_series = synthetic_run();
  for (double& v : other_series.series.channels[1].values) v *= 2.0;  // body.z doubled
  const Comparison same_metrics = compare_with_golden(g, other_series);
  EXPECT_TRUE(same_metrics.passed());
  EXPECT_EQ(same_metrics.checks.size(), 2u);  // the metrics, nothing of the series
  ASSERT_FALSE(same_metrics.notes.empty());
  EXPECT_THAT(same_metrics.notes.front(), HasSubstr("a metrics-only golden folder"));

  const Comparison moved = compare_with_golden(g, synthetic_run(1.01));
  EXPECT_EQ(moved.failures(), 2u);  // body.z.amplitude and wheel.P.max, 1 % ≫ rel 1e-6

  std::ofstream(fs::path(dir) / "series.csv") << "t[s]\n0.0\n";
  try {
    read_golden(dir);
    ADD_FAILURE() << "a metrics-only folder with a series.csv was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("manifest.toml:"));
    EXPECT_THAT(e.what(), HasSubstr("golden.series: a metrics-only folder (series = false), but"));
  }
}

}  // namespace golden_folder_test
