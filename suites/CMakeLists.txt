find_package(GTest REQUIRED)
# Unity builds (cmake/ttdyn_build_speed.cmake): this file's namespace alias `ref` names another
# reference than its neighbours' `ref`, so it is compiled on its own.
set_source_files_properties(analytic/metrics/psd_closed_form_test.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/unit" unit)
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/analytic" analytic)
# Properties of whole case runs (e.g. that a metric does not depend on the output rate): they run
# cases, so they belong to the quick tier, not to the unit tier the sanitizer build also runs.
ttdyn_gtest_folder("${CMAKE_CURRENT_SOURCE_DIR}/integration" quick)
add_subdirectory(verification)
add_subdirectory(cli)
add_subdirectory(report_page)
add_subdirectory(fuzz)
add_subdirectory(package)
if(TTDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
