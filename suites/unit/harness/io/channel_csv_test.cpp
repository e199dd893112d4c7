// Channel CSV files: round trip at %.10e, bad rows refused with file:line, atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "suites/support/scratch_folder.hpp"

namespace channel_csv_test {

using namespace ttdyn;
namespace fs = std::filesystem;

fs::path tmpdir() { return ttdyn::test::scratch_folder(); }

TEST(ChannelCsv, RoundTripKeepsTenSignificantDigitsAndUnits) {
  system::ChannelTable table;
  table.channels = {{"t", "s", {}}, {"car1.ws1.L.Q", "N", {}}};
  for (long n = 0; n < 5; ++n) {
    table.channels[0].values.push_back(static_cast<double>(n) * 2e-3);
    table.channels[1].values.push_back(std::sin(0.6 * static_cast<double>(n)) * 6.47e4);
  }
  const auto path = (tmpdir() / "rt.csv").string();
  harness::write_channel_csv(path, table);
  const auto back = harness::read_channel_csv(path);
  ASSERT_EQ(back.channels.size(), 2u);
  EXPECT_EQ(back.channels[1].header(), "car1.ws1.L.Q[N]");
  ASSERT_EQ(back.rows(), 5u);
  for (std::size_t r = 0; r < 5; ++r)
    EXPECT_NEAR(back.channels[1].values[r], table.channels[1].values[r],
                1e-10 * 6.47e4);  // %.10e: 11 significant digits
}

TEST(ChannelCsv, BadRowsAreRefusedWithFileAndLine) {
  const auto path = (tmpdir() / "bad.csv").string();
  std::ofstream(path) << "t[s],x[m]\n0.0,1.0\n0.1,abc\n";
  try {
    harness::read_channel_csv(path);
    FAIL();
  } catch (const harness::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.csv:3"), std::string::npos) << m;
    EXPECT_NE(m.find("x[m]"), std::string::npos) << m;
  }
  std::ofstream(path) << "t[s],x[m]\n0.0,1.0,2.0\n";
  EXPECT_THROW(harness::read_channel_csv(path), harness::InputError);
  std::ofstream(path) << "t[s],x[m]\n0.0,nan\n";
  EXPECT_THROW(harness::read_channel_csv(path), harness::InputError);
}

TEST(AtomicFile, NothingAppearsUntilCommit) {
  const auto path = (tmpdir() / "atomic.txt").string();
  fs::remove(path);
  {
    harness::AtomicFile f(path);
    f.stream() << "partial";
    EXPECT_FALSE(fs::exists(path));
  }  // destroyed without commit: an interrupted write leaves nothing
  EXPECT_FALSE(fs::exists(path));
  harness::write_file_atomically(path, "complete");
  std::ifstream in(path);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "complete");
}

}  // namespace channel_csv_test
