// Runs that survive faults (issue 18): a signal is recorded and noticed by the time loop's
// progress callback, an output that cannot be written (file-size limit, a path under a regular
// file) throws OutputError naming it and leaves no temporary, and a folder is replaced as a whole
// or not at all. The reference is the file system itself: what is on disk before and after.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

#include "tools/harness/golden/golden_folder.hpp"
#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/atomic_folder.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/output_error.hpp"
#include "tools/harness/run/progress.hpp"
#include "tools/harness/run/run_case.hpp"
#include "suites/support/scratch_folder.hpp"

namespace interruption_test {

namespace fs = std::filesystem;
using namespace ttdyn;
using namespace ttdyn::harness;
using ::testing::HasSubstr;

fs::path interruption_scratch(const std::string& name) { return ttdyn::test::empty_scratch_folder(name); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file under `dir` (relative path → content): a byte-for-byte picture of a folder.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_text(e.path());
  return files;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

// RLIMIT_FSIZE lowered for the scope (what `ulimit -f` does to the ttdyn process), SIGXFSZ
// ignored as ttdyn's main() does, so a write beyond the limit fails with EFBIG.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ignore_file_size_signal();
    getrlimit(RLIMIT_FSIZE, &saved_);
    rlimit lower = saved_;
    lower.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lower);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved_); }

 private:
  rlimit saved_{};
};

// Limit and payload: the payload is 16× the limit, so the write must fail part-way.
constexpr rlim_t small_limit_bytes = 4096;
const std::string big_text(16 * small_limit_bytes, 'x');

TEST(AtomicFile, FileSizeLimitThrowsOutputErrorNamingTheFileAndKeepsTheOld) {
  const fs::path dir = interruption_scratch("fsize");
  const std::string path = (dir / "series.csv").string();
  write_file_atomically(path, "old complete file\n");
  try {
    const FileSizeLimit limit(small_limit_bytes);
    write_file_atomically(path, big_text);
    FAIL() << "a write beyond RLIMIT_FSIZE succeeded";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("File too large"));
  }
  EXPECT_EQ(read_text(path), "old complete file\n");
  EXPECT_FALSE(has_temporary(dir));
}

TEST(AtomicFile, PathUnderARegularFileThrowsOutputErrorNamingTheFolder) {
  // Fails for root as well (chmod does not stop root; a file cannot hold a folder).
  const fs::path dir = interruption_scratch("notdir");
  write_file_atomically((dir / "plain").string(), "a regular file\n");
  const std::string path = (dir / "plain" / "out" / "run.toml").string();
  try {
    write_file_atomically(path, "text");
    FAIL() << "wrote under a regular file";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "plain" / "out").string()));
    EXPECT_THAT(e.what(), HasSubstr("Not a directory"));
  }
}

TEST(AtomicFolder, CommitReplacesTheFolderAsAWhole) {
  const fs::path root = interruption_scratch("folder");
  const fs::path dir = root / "G1";
  fs::create_directories(dir);
  write_file_atomically((dir / "a.csv").string(), "old a\n");
  write_file_atomically((dir / "only-old.csv").string(), "old only\n");
  {
    AtomicFolder f(dir.string());
    write_file_atomically(f.temporary() + "/a.csv", "new a\n");
    EXPECT_EQ(read_text(dir / "a.csv"), "old a\n");  // nothing visible before commit
    f.commit();
  }
  const std::map<std::string, std::string> expected{{"a.csv", "new a\n"}};
  EXPECT_EQ(snapshot(dir), expected);  // the old folder's other file is gone with it
  EXPECT_FALSE(has_temporary(root));
}

TEST(AtomicFolder, WithoutCommitTheOldFolderIsUntouched) {
  const fs::path root = interruption_scratch("abandoned");
  const fs::path dir = root / "G1";
  fs::create_directories(dir);
  write_file_atomically((dir / "a.csv").string(), "old a\n");
  const auto before = snapshot(dir);
  {
    AtomicFolder f(dir.string());
    write_file_atomically(f.temporary() + "/a.csv", "new a\n");
  }  // an exception or a signal unwinding here
  EXPECT_EQ(snapshot(dir), before);
  EXPECT_FALSE(has_temporary(root));
}

// Two channels of n rows, all finite: what write_golden_folder accepts.
RunOutput synthetic_run(std::size_t rows) {
  RunOutput r;
  r.info.case_id = "S0-faults";
  r.info.case_path = "suites/cases/S0-faults.toml";
  r.info.dt = 1e-3;
  system::Channel t{"t", "s", {}}, x{"x", "m", {}};
  for (std::size_t k = 0; k < rows; ++k) {
    t.values.push_back(1e-3 * static_cast<double>(k));
    x.values.push_back(1e-3 * static_cast<double>(k % 7));
  }
  r.series.channels = {t, x};
  add_metric(r.metrics, "peak", "m", 6e-3);
  return r;
}

TEST(GoldenFolder, AFailedUpdateLeavesTheOldFolderByteIdentical) {
  const fs::path root = interruption_scratch("golden");
  golden::write_golden_folder(synthetic_run(10), root.string());
  const auto before = snapshot(root / "S0-faults");
  ASSERT_EQ(before.size(), 3u);  // manifest, series, metrics
  {
    const FileSizeLimit limit(small_limit_bytes);
    // 2000 rows × 2 columns × 17 characters ≈ 68 kB: series.csv fails, the manifest is not reached.
    EXPECT_THROW(golden::write_golden_folder(synthetic_run(2000), root.string()), OutputError);
  }
  EXPECT_EQ(snapshot(root / "S0-faults"), before);
  EXPECT_FALSE(has_temporary(root));
}

TEST(RunFolder, AFailedWriteLeavesNoRunToml) {
  const fs::path dir = interruption_scratch("run");
  write_run_folder(synthetic_run(10), dir.string());
  ASSERT_TRUE(fs::exists(dir / "run.toml"));
  {
    const FileSizeLimit limit(small_limit_bytes);
    EXPECT_THROW(write_run_folder(synthetic_run(2000), dir.string()), OutputError);
  }
  // The old run.toml is gone first: the folder never claims a run its series does not belong to.
  EXPECT_FALSE(fs::exists(dir / "run.toml"));
  EXPECT_FALSE(has_temporary(dir));
}

TEST(Interruption, TheHandlerRecordsTheFirstSignalOnly) {
  install_interruption_handlers();
  std::raise(SIGTERM);
  std::raise(SIGINT);  // a second signal during the cleanup changes nothing
  EXPECT_EQ(interruption_signal(), SIGTERM);
  try {
    throw_if_interrupted("before the case");
    FAIL() << "not interrupted";
  } catch (const Interrupted& e) {  // constructing it also tells the watchdog the work stops
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_STREQ(e.what(), "SIGTERM before the case");
  }
  EXPECT_EQ(interruption_exit_code(SIGINT), 130);   // the shell's 128 + signal
  EXPECT_EQ(interruption_exit_code(SIGTERM), 143);
  clear_interruption_for_tests();
}

TEST(Interruption, ProgressUpdateThrowsAtTheStepItNoticedTheSignal) {
  Progress p("case", 100, 0.1, false);
  p.update(1);
  request_interruption_for_tests(SIGINT);
  try {
    p.update(2);
    FAIL() << "update did not stop the loop";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_EQ(e.step(), 2);
    EXPECT_EQ(e.total_steps(), 100);
  }
  clear_interruption_for_tests();
}

TEST(Interruption, StopRequestedHandsOverTheRowsMarkedIncomplete) {
  Progress p("case", 100, 0.1, false);
  EXPECT_FALSE(p.stop_requested(1));
  RunOutput out = synthetic_run(3);
  p.throw_if_stopped(out);  // no signal: nothing happens
  EXPECT_TRUE(out.info.complete);
  request_interruption_for_tests(SIGINT);
  EXPECT_TRUE(p.stop_requested(2));
  out.info.steps = 2;
  out.info.simulated_s = 2e-3;
  try {
    p.throw_if_stopped(out);
    FAIL() << "throw_if_stopped did not throw";
  } catch (const RunInterrupted& e) {
    EXPECT_FALSE(e.partial.info.complete);
    EXPECT_EQ(e.partial.info.stopped, "SIGINT at t = 0.002 s");
    EXPECT_EQ(e.partial.series.rows(), 3u);  // the rows recorded up to the stop
  }
  clear_interruption_for_tests();
}

}  // namespace interruption_test
