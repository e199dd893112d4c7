// The synthesized track's file (what `ttdyn irregularity --out` writes): same seed → the same bytes,
// another seed → another file, and the file reads back as a measured irregularity with the values
// of the table (to the %.10e rounding of the text).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model/excitation/random_track.hpp"
#include "tools/harness/excitation/measured_irregularity_csv.hpp"
#include "tools/harness/excitation/random_track_csv.hpp"
#include "suites/support/scratch_folder.hpp"

namespace random_track_csv_test {

namespace ex = ttdyn::excitation;
namespace hn = ttdyn::harness;

std::string text_for(std::uint64_t seed, const char* spectrum = "german-high") {
  ex::RandomTrackSettings st;
  st.length = 512.0;  // = the period: the last row wraps to s = 0
  st.seed = seed;
  const auto s = ex::make_track_spectrum(spectrum);
  return hn::random_track_csv_text(ex::RandomTrack(*s, st), spectrum);
}

TEST(RandomTrackCsv, SameSeedSameBytesOtherSeedOtherFile) {
  const std::string a = text_for(77), b = text_for(77), c = text_for(78);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a.find("seed 77"), std::string::npos);
  EXPECT_NE(a.find("2b·θ_c"), std::string::npos);  // German: cross_level is 2b·θ_c, said in the file
  EXPECT_EQ(text_for(1, "chinese-hsr").find("2b·θ_c"), std::string::npos);
}

TEST(RandomTrackCsv, ReadsBackAsMeasuredData) {
  ex::RandomTrackSettings st;
  st.length = 512.0;
  st.seed = 5;
  const ex::ChineseHsrSpectrum spec;
  const ex::RandomTrack track(spec, st);
  const auto path = (ttdyn::test::scratch_folder() / "random-track.csv").string();
  std::ofstream(path) << hn::random_track_csv_text(track, "chinese-hsr");
  const auto d = hn::read_measured_irregularity_csv(path);
  ASSERT_EQ(d.s.size(), 2049u);  // 0 … 512 m at 0.25 m
  EXPECT_EQ(d.s.back(), 512.0);
  for (std::size_t j = 0; j < d.s.size(); j += 97) {
    const auto& n = track.table().nodes()[j % track.table_size()];
    // %.10e keeps 11 significant digits: relative 5e-11.
    EXPECT_NEAR(d.left_vertical[j], n.z_left, 1e-10 * std::abs(n.z_left) + 1e-300);
    EXPECT_NEAR(d.right_lateral[j], n.y_right, 1e-10 * std::abs(n.y_right) + 1e-300);
  }
  EXPECT_NEAR(d.left_vertical.back(), d.left_vertical.front(), 1e-16);  // periodic wrap
}

}  // namespace random_track_csv_test
