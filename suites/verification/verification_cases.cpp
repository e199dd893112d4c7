// Boost.Test verification runner (docs/model.md §11): `verification_cases -- --case FILE [--set k=v]…
// [--scale k=f]… [--golden DIR] [--out DIR]`. CTest registers it once per case file of
// suites/cases/ with the case's tags as labels (suites/verification/CMakeLists.txt). It runs the
// case and checks every (channel, norm) and metric of golden/<case-id>/manifest.toml with one
// BOOST_TEST each, so a failure prints the comparator's own message (case, channel, norm, worst
// sample with both values); diff CSVs and overlays land under reports/out/check/<case-id>/, as
// with `ttdyn check`, which judges a case by the same code (tools/harness/golden/check_case.hpp).
#define BOOST_TEST_MODULE ttdyn_verification
#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

#include "tools/harness/golden/check_case.hpp"
#include "tools/harness/params/param_tree.hpp"

namespace {

namespace g = ttdyn::harness::golden;

struct Arguments {
  std::string case_path;
  g::CaseCheckOptions options;
};

// Arguments after `--` (Boost.Test leaves them in master_test_suite().argv).
Arguments parse_arguments() {
  Arguments a;
  auto& suite = boost::unit_test::framework::master_test_suite();
  for (int i = 1; i < suite.argc; ++i) {
    const std::string arg = suite.argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= suite.argc) BOOST_FAIL(std::string(name) + " needs a value");
      return suite.argv[++i];
    };
    if (arg == "--case") {
      a.case_path = value("--case");
    } else if (arg == "--set" || arg == "--scale") {
      auto [k, v] = ttdyn::harness::split_assignment(value(arg.c_str()));
      a.options.overrides.push_back({arg == "--set" ? ttdyn::harness::Override::Kind::set
                                                    : ttdyn::harness::Override::Kind::scale,
                                     k, v});
    } else if (arg == "--golden") {
      a.options.golden_root = value("--golden");
    } else if (arg == "--out") {
      a.options.out_dir = value("--out");
    } else {
      BOOST_FAIL("unknown argument '" + arg +
                 "' (expected --case FILE [--set k=v] [--scale k=f] [--golden DIR] [--out DIR])");
    }
  }
  return a;
}

}  // namespace

BOOST_AUTO_TEST_CASE(case_matches_golden) {
  const Arguments a = parse_arguments();
  BOOST_TEST_REQUIRE(!a.case_path.empty(), "no case given: verification_cases -- --case FILE");
  BOOST_TEST_MESSAGE("case " << a.case_path);
  const g::CaseCheck c = g::check_case(a.case_path, a.options);
  BOOST_TEST_REQUIRE(!c.comparison.checks.empty(),
                     c.case_id << ": the golden manifest gates nothing (no channel, no metric)");
  for (const auto& r : c.comparison.checks) {
    BOOST_TEST_CONTEXT(r.case_id << " " << r.channel << " " << r.norm) {
      BOOST_TEST(r.pass, r.message);
    }
  }
  for (const auto& n : c.comparison.notes) BOOST_TEST_MESSAGE("note: " << n);
  for (const auto& d : c.diff_files) BOOST_TEST_MESSAGE("diff CSV: " << d);
  for (const auto& f : c.figures) BOOST_TEST_MESSAGE("figure: " << f.png);
}
