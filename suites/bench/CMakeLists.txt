# Google Benchmark programs: one executable per file, label `bench` (never part of the CI gate).
# They are not part of the default build (the test command needs none of them): `ctest -L bench`
# builds them first through the fixture test bench.build, or build them with the target `benchmarks`.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_custom_target(benchmarks)
add_test(NAME bench.build
         COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target benchmarks)
set_tests_properties(bench.build PROPERTIES LABELS bench FIXTURES_SETUP bench_programs)
foreach(src ${bench_sources})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(bench_${name} EXCLUDE_FROM_ALL ${src})
  add_dependencies(benchmarks bench_${name})
  target_link_libraries(bench_${name} PRIVATE ttdyn::harness ttdyn::model ttdyn::reference
                        benchmark::benchmark benchmark::benchmark_main ttdyn::warnings)
  target_compile_definitions(bench_${name} PRIVATE TTDYN_SOURCE_DIR="${TTDYN_SOURCE_ROOT}")
  add_test(NAME bench.${name} COMMAND bench_${name} --benchmark_min_time=0.01
           WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
  set_tests_properties(bench.${name} PROPERTIES LABELS bench FIXTURES_REQUIRED bench_programs)
endforeach()
