// The V2 claims of the report (tools/harness/report/v2_spectra.hpp) judge what they say: on folders
// written here with band levels ordered as the paper describes Figs. 11–12 every claim holds, and
// with the VTM below the train and the cars' order reversed the comparative claims fail. The four
// figures are drawn from the folders' series (a tone per channel) with one line per model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "suites/support/scratch_folder.hpp"
#include "tools/harness/report/v2_spectra.hpp"

namespace v2_spectra_test {

namespace fs = std::filesystem;
using ttdyn::harness::report::v2_spectra_section;

// Band levels [dB] of one model, in the order of the metric stems below.
struct Levels {
  double az_1_3, ay_below_4, az_peak, ay_peak, p_low, p_high, q_low, q_high;
};
using Models = std::map<int, Levels>;  // 0 = VTM, 1/4/8 = TTM cars

constexpr const char* kStems[8] = {
    "body.floor1.az.psd_1-3Hz_mean",     "body.floor1.ay.psd_0.25-4Hz_mean",
    "body.floor1.az.psd_0.25-20Hz_peak", "body.floor1.ay.psd_0.25-20Hz_peak",
    "ws1.L.P.psd_1-100Hz_mean",          "ws1.L.P.psd_100-2000Hz_mean",
    "ws1.L.Q.psd_1-100Hz_mean",          "ws1.L.Q.psd_100-2000Hz_mean"};

void write_metrics(const fs::path& dir, const std::vector<std::pair<int, Levels>>& cars) {
  std::string head, values;
  for (const auto& [car, l] : cars) {
    const double v[8] = {l.az_1_3, l.ay_below_4, l.az_peak, l.ay_peak,
                         l.p_low,  l.p_high,     l.q_low,   l.q_high};
    for (int i = 0; i < 8; ++i) {
      head += fmt::format("{}car{}.{}[dB]", head.empty() ? "" : ",", car, kStems[i]);
      values += fmt::format("{}{:.10e}", values.empty() ? "" : ",", v[i]);
    }
  }
  std::ofstream(dir / "metrics.csv") << head << "\n" << values << "\n";
}

// 2.6 s at 1 kHz (V2-quick's length; its 1 s Welch segments after 1.03 s need ≥ 2.03 s): a 2 Hz
// tone on the car body and a 50 Hz one on the wheel forces, so each figure has one line per model.
void write_series(const fs::path& dir, const std::vector<int>& cars) {
  std::ofstream out(dir / "series.csv");
  out << "t[s]";
  for (int c : cars)
    out << fmt::format(",car{0}.body.floor1.ay[m/s2],car{0}.body.floor1.az[m/s2],car{0}.ws1.L.P[N],"
                       "car{0}.ws1.L.Q[N]",
                       c);
  out << "\n";
  const double dt = 1e-3;
  for (int i = 0; i <= 2600; ++i) {
    const double t = i * dt;
    out << fmt::format("{:.10e}", t);
    for (int c : cars) {
      const double body = 0.01 * c * std::sin(2 * std::numbers::pi * 2.0 * t);
      const double wheel = 1e3 * c * std::sin(2 * std::numbers::pi * 50.0 * t);
      out << fmt::format(",{:.10e},{:.10e},{:.10e},{:.10e}", body, body, 6.5e4 + wheel, wheel);
    }
    out << "\n";
  }
}

ttdyn::harness::report::Report section_with(const Models& m) {
  const fs::path root = ttdyn::test::empty_scratch_folder("golden");
  const fs::path ttm = root / "V2-quick", vtm = root / "V2-quick@vtm";
  fs::create_directories(ttm);
  fs::create_directories(vtm);
  write_metrics(vtm, {{1, m.at(0)}});
  write_metrics(ttm, {{1, m.at(1)}, {4, m.at(4)}, {8, m.at(8)}});
  write_series(vtm, {1});
  write_series(ttm, {1, 4, 8});
  ttdyn::harness::report::SeriesSource source{root.string()};
  source.full_tier = false;  // the quick case's folders only
  return v2_spectra_section(ttdyn::test::empty_scratch_folder("out").string(), source);
}

TEST(V2Spectra, LevelsOrderedAsThePaperSaysSatisfyEveryClaim) {
  // VTM highest at low frequency and at high frequency; middle car lowest vertically; trailing
  // car's vertical peak and leading car's lateral peak the train's highest; forces within 1 dB.
  const Models m{{0, {-40, -38, -30, -28, 60.0, 40, 55.0, 35}},
                 {1, {-43, -40, -33, -29, 60.5, 37, 55.5, 32}},
                 {4, {-46, -41, -34, -31, 59.5, 36, 54.5, 31}},
                 {8, {-44, -42, -31, -32, 60.8, 38, 55.8, 33}}};
  const auto r = section_with(m);
  ASSERT_EQ(r.claims.size(), 1u);
  ASSERT_EQ(r.claims[0].rows.size(), 7u);
  for (const auto& row : r.claims[0].rows) EXPECT_TRUE(row.holds) << row.claim << ": " << row.our_value;
  EXPECT_EQ(r.figures.size(), 4u);
  for (const auto& n : r.notes) ADD_FAILURE() << "unexpected note: " << n;
}

TEST(V2Spectra, ATrainAboveTheSingleCarFailsTheComparisons) {
  // VTM below every car, middle car highest, leading car's vertical and trailing car's lateral
  // peaks the highest, car 8's forces 5 dB (beyond the 3 dB of "close") above the VTM's.
  const Models m{{0, {-50, -48, -40, -38, 60, 30, 55, 25}},
                 {1, {-45, -44, -30, -35, 61, 37, 56, 32}},
                 {4, {-42, -43, -36, -34, 59, 36, 54, 31}},
                 {8, {-46, -45, -35, -30, 65, 38, 60, 33}}};
  const auto r = section_with(m);
  ASSERT_EQ(r.claims.size(), 1u);
  const auto& rows = r.claims[0].rows;
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& row : rows) {
    EXPECT_FALSE(row.holds) << row.claim << ": " << row.our_value;
    EXPECT_NE(row.note.find("likely reasons"), std::string::npos) << row.claim;
  }
}

TEST(V2Spectra, AnAbsentFolderIsANoteNamingTheCommand) {
  const fs::path root = ttdyn::test::empty_scratch_folder("golden");
  ttdyn::harness::report::SeriesSource source{root.string()};
  source.full_tier = false;
  const auto r = v2_spectra_section(ttdyn::test::empty_scratch_folder("out").string(), source);
  EXPECT_TRUE(r.claims.empty());
  EXPECT_TRUE(r.figures.empty());
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("ttdyn golden update"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[1].find("@vtm"), std::string::npos) << r.notes[1];
}

}  // namespace v2_spectra_test
