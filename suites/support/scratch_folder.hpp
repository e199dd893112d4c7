#pragma once
// A scratch folder of its own for each test: <temp>/ttdyn-test-<pid>/<Suite.Test>[/<sub>].
// ctest runs every test case as its own process, several at once (-j), and two build trees may run
// their tests at the same time. A fixed name under /tmp is then shared: one test truncates the file
// while another reads it (seen in CI as "with_variants.toml: cannot read"). The process id and the
// test's name make the folder private to the test that asks for it.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace ttdyn::test {

inline std::filesystem::path scratch_root() {
  return std::filesystem::temp_directory_path() / ("ttdyn-test-" + std::to_string(::getpid()));
}

// Creates the folder if needed and returns it; `sub` separates several folders within one test.
inline std::filesystem::path scratch_folder(const std::string& sub = {}) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = "outside-a-test";
  if (info != nullptr) test = std::string(info->test_suite_name()) + "." + info->name();
  auto p = scratch_root() / test;
  if (!sub.empty()) p /= sub;
  std::filesystem::create_directories(p);
  return p;
}

// The same folder, emptied first: for tests that assert what a folder holds.
inline std::filesystem::path empty_scratch_folder(const std::string& sub = {}) {
  const auto p = scratch_folder(sub);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// The process's folder is removed when its tests have passed, and kept to be looked at when one failed.
struct ScratchCleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ignored;
    if (::testing::UnitTest::GetInstance()->Passed()) std::filesystem::remove_all(scratch_root(), ignored);
  }
};
inline const bool scratch_cleanup_registered =
    (::testing::AddGlobalTestEnvironment(new ScratchCleanup), true);  // gtest owns and deletes it

}  // namespace ttdyn::test
