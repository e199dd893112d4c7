# Build time of a fresh build (issue 14, "A faster first build"). Most of it went into re-parsing the
# same third-party headers (GoogleTest/gmock, Eigen, toml11, fmt, CLI11) in ~200 translation units.
#  * Precompiled headers for the test programs (one PCH shared by all of them), the harness and ttdyn.
#  * Unity builds for the test programs only: their sources are merged into a few translation units.
# The model library (model/) gets neither: its object code must stay exactly what it was, since
# merging its files would change inlining in the time loop.
option(TTDYN_FAST_BUILD "precompiled headers and unity builds for tests, harness and ttdyn" ON)

# Headers every test program's translation units parse (GoogleTest, gmock, Eigen via model/ and
# reference/, fmt and toml11 via the harness headers) and the standard headers around them.
set(TTDYN_TEST_PCH_HEADERS
    <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Dense> <fmt/format.h> <toml.hpp>
    <algorithm> <cmath> <filesystem> <fstream> <functional> <iostream> <limits> <map> <memory>
    <numbers> <random> <sstream> <stdexcept> <string> <vector>)
set(TTDYN_HARNESS_PCH_HEADERS
    <Eigen/Core> <Eigen/Dense> <fmt/format.h> <toml.hpp>
    <algorithm> <array> <cmath> <filesystem> <fstream> <iostream> <limits> <map> <memory>
    <optional> <sstream> <stdexcept> <string> <string_view> <vector>)
set(TTDYN_CLI_PCH_HEADERS <CLI/CLI.hpp> ${TTDYN_HARNESS_PCH_HEADERS})
# Test files merged per unity translation unit: a test folder of ≈ 10 files gives 2 translation
# units, so 2 cores stay busy on the last test program too.
set(TTDYN_TEST_UNITY_BATCH 6)
