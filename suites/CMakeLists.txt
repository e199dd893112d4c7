find_package(GTest REQUIRED)
# Unity builds (cmake/ttdyn_build_speed.cmake): this file's namespace alias `ref` names another
# reference than its neighbours' `ref`, so it is compiled on its own.
set_source_files_properties(analytic/metrics/psd_closed_form_test.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/unit" unit)
# suites/unit/harness/ mirrors tools/harness/ folder by folder (case/, golden/, io/, params/, ...)
# and is one test program, unit_harness, like every other suites/unit/<name>/. ttdyn_gtest_folder
# takes only the *.cpp directly inside each folder, so the subfolders are collected here (keep no
# *.cpp directly in unit/harness/: ttdyn_gtest_folder would then define unit_harness a second time).
file(GLOB_RECURSE ttdyn_unit_harness_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/unit/harness/*.cpp")
ttdyn_add_gtest(unit_harness unit ${ttdyn_unit_harness_sources})
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/analytic" analytic)
# Properties of whole case runs (e.g. that a metric does not depend on the output rate): they run
# cases, so they belong to the quick tier, not to the unit tier the sanitizer build also runs.
# They take 10–160 s each: queued first (cmake/ttdyn_tests.cmake, COST).
set(ttdyn_gtest_cost 60)
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/integration" quick)
unset(ttdyn_gtest_cost)
include("${CMAKE_CURRENT_SOURCE_DIR}/integration/modal_exact/full/targets.cmake")
add_subdirectory(verification)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(package)
if(TTDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
