// A manifest lists only overrides (docs/model.md §11): with none, every channel of series.csv and
// every metric of metrics.csv is still gated at its default; an override replaces the default of its
// own channel only; an override without its reason, or naming a channel the series lacks, is bad
// input naming the manifest's file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/input_error.hpp"
#include "suites/support/scratch_folder.hpp"

namespace default_tolerances_test {

namespace fs = std::filesystem;
using namespace ttdyn::harness;
using namespace ttdyn::harness::golden;
using ::testing::HasSubstr;

// Ten times the default rms-rel (1e-6): must fail (a 1 % stiffness change moves the weakest H0
// channel by 1.4e-5, README.md there). A tenth of it: must pass (the default is not tighter than
// documented; the CSV's rounding adds ≤ 5e-11).
constexpr double caught_change = 1e-5;
constexpr double tolerated_change = 1e-7;

RunOutput synthetic_run() {
  RunOutput r;
  r.info.case_id = "S1-defaults";
  r.info.case_path = "suites/cases/S1-defaults.toml";
  r.info.case_hash = "0123456789abcdef";
  r.info.dt = 1e-4;
  ttdyn::system::Channel t{"t", "s", {}}, zb{"body.z", "m", {}}, zw{"wheel.z", "m", {}},
      y{"wheel.y", "m", {}};
  for (int i = 0; i <= 400; ++i) {
    const double ti = 1e-3 * i;
    t.values.push_back(ti);
    zb.values.push_back(2e-3 * std::sin(2 * M_PI * 5 * ti));
    zw.values.push_back(1e-4 * std::sin(2 * M_PI * 50 * ti + 0.3));
    y.values.push_back(0.0);
  }
  r.series.channels = {t, zb, zw, y};
  add_metric(r.metrics, "body.z.amplitude", "m", 2e-3);
  return r;
}

RunOutput scaled(const std::string& channel, double by) {
  RunOutput r = synthetic_run();
  for (double& v : r.series.channels[r.series.index(channel)].values) v *= by;
  return r;
}

// A new golden folder of synthetic_run() whose manifest gets `overrides` appended.
std::string folder_with(const std::string& overrides) {
  static int made = 0;
  const fs::path root = ttdyn::test::scratch_folder("golden-" + std::to_string(made++));
  const std::string dir = write_golden_folder(synthetic_run(), root.string());
  std::ofstream(dir + "/manifest.toml", std::ios::app) << overrides;
  return dir;
}

std::vector<CheckResult> failures(const Comparison& c) {
  std::vector<CheckResult> out;
  std::copy_if(c.checks.begin(), c.checks.end(), std::back_inserter(out),
               [](const CheckResult& r) { return !r.pass; });
  return out;
}

TEST(DefaultTolerances, AManifestWithoutEntriesChecksEveryChannelAtItsDefault) {
  const GoldenFolder g = read_golden(folder_with(""));
  ASSERT_TRUE(g.manifest.channels.empty());
  ASSERT_EQ(g.channel_checks.size(), 4u);  // t, body.z, wheel.z, wheel.y
  ASSERT_EQ(g.metric_checks.size(), 1u);
  EXPECT_EQ(compare_with_golden(g, synthetic_run()).failures(), 0u);
  EXPECT_EQ(compare_with_golden(g, scaled("wheel.z", 1 + tolerated_change)).failures(), 0u);

  const RunOutput moved = scaled("wheel.z", 1 + caught_change);
  const auto failed = failures(compare_with_golden(g, moved));
  ASSERT_EQ(failed.size(), 1u);
  const CheckResult& r = failed.front();
  EXPECT_EQ(r.channel, "wheel.z");
  EXPECT_EQ(r.norm, "rms-rel");
  EXPECT_NEAR(r.value, caught_change, 1e-3 * caught_change);
  // The worst sample is one of the golden peaks of |wheel.z| (several are equal up to the CSV's
  // rounding), where the scaled run moves most; the message names it and both values.
  const auto& golden = g.series["wheel.z"].values;
  const auto& moved_z = moved.series["wheel.z"].values;
  double peak = 0.0;
  for (double v : golden) peak = std::max(peak, std::abs(v));
  ASSERT_GE(r.worst_index, 0);
  const auto worst = static_cast<std::size_t>(r.worst_index);
  EXPECT_NEAR(std::abs(golden[worst]), peak, 1e-9 * peak);
  EXPECT_EQ(r.golden_value, golden[worst]);
  EXPECT_EQ(r.new_value, moved_z[worst]);
  EXPECT_THAT(r.message, HasSubstr("FAIL S1-defaults: channel wheel.z[m]: rms-rel = "));
  EXPECT_THAT(r.message, HasSubstr(fmt::format("worst sample {} at t[s] = {:.6g}: golden = {:.6g}, "
                                               "new = {:.6g}",
                                               worst, g.series["t"].values[worst], golden[worst],
                                               moved_z[worst])));

  // The zero channel and the metric are gated too, at their absolute defaults.
  RunOutput lateral = synthetic_run();
  lateral.series.channels[lateral.series.index("wheel.y")].values[7] = 10 * default_zero_channel_abs;
  const auto y = failures(compare_with_golden(g, lateral));
  ASSERT_EQ(y.size(), 1u);
  EXPECT_EQ(y.front().channel, "wheel.y");
  EXPECT_EQ(y.front().worst_index, 7);
  RunOutput metric = synthetic_run();
  metric.metrics.channels[0].values[0] *= 1 + caught_change;  // body.z.amplitude
  EXPECT_EQ(compare_with_golden(g, metric).failures(), 1u);
}

TEST(DefaultTolerances, AnOverrideLoosensOnlyItsChannel) {
  const GoldenFolder g = read_golden(folder_with(
      "\n[[channel]]\nname = \"wheel.z\"\nnorm = \"rms-rel\"\ntolerance = 1e-4\n"
      "reason = \"test: ten times the change below\"\n"));
  ASSERT_EQ(g.channel_checks.size(), 4u);  // the override replaces wheel.z's default
  EXPECT_EQ(g.channel_checks[2].tolerance, 1e-4);
  EXPECT_EQ(compare_with_golden(g, scaled("wheel.z", 1 + caught_change)).failures(), 0u);
  const auto failed = failures(compare_with_golden(g, scaled("body.z", 1 + caught_change)));
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed.front().channel, "body.z");
  EXPECT_EQ(failed.front().tolerance, default_rms_rel);
  EXPECT_THAT(checks_text(g), HasSubstr("channel wheel.z rms-rel 0.0001 override: test: ten times"));
  EXPECT_THAT(checks_text(g), HasSubstr("channel body.z rms-rel 1e-06 default"));
}

long lines_of(const std::string& path) {
  std::ifstream in(path);
  return static_cast<long>(std::count(std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>(), '\n'));
}

// `line` counts from the start of `overrides` (1: its first line).
void expect_refused(const std::string& overrides, long line, const std::string& what) {
  const std::string dir = folder_with(overrides);
  const std::string manifest = dir + "/manifest.toml";
  const long header =
      lines_of(manifest) - static_cast<long>(std::count(overrides.begin(), overrides.end(), '\n'));
  try {
    read_golden(dir);
    ADD_FAILURE() << "accepted: " << overrides;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("{}:{}: {}", manifest, header + line, what)))
        << overrides;
  }
}

TEST(DefaultTolerances, AnOverrideWithoutReasonOrForAnUnknownChannelIsRefused) {
  // Lines 2 and 3 of each: the table's header and its name.
  expect_refused("\n[[channel]]\nname = \"wheel.z\"\nnorm = \"rms-rel\"\ntolerance = 1e-4\n", 2,
                 "channel[0].reason: missing");
  expect_refused("\n[[metric]]\nname = \"body.z.amplitude\"\nrel = 1e-4\n", 2,
                 "metric[0].reason: missing");
  expect_refused("\n[[channel]]\nname = \"wheel.x\"\nnorm = \"rms-rel\"\ntolerance = 1e-4\n"
                 "reason = \"r\"\n",
                 3, "channel[0].name: channel 'wheel.x' is in the manifest but not in");
  expect_refused("\n[[metric]]\nname = \"body.z.peak\"\nrel = 1e-4\nreason = \"r\"\n", 3,
                 "metric[0].name: metric 'body.z.peak' is in the manifest but not in");
}

}  // namespace default_tolerances_test
