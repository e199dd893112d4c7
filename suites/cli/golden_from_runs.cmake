# `ttdyn golden update --from-runs DIR` and metrics-only golden folders (issue 12; label unit: the
# quarter car, 0.01 s a run): a golden folder made from completed run folders without running, a
# metrics-only folder that passes `check` and fails it when a metric is 1 % off, and the refusals
# (exit 2, the folder named) of a stale, an incomplete and a missing run folder. Steps in
# run_golden_from_runs.cmake. Included from suites/cli/CMakeLists.txt.
add_test(NAME cli.golden_from_runs
         COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE}
                 "-DOUT_DIR=${CMAKE_BINARY_DIR}/cli-out/golden-from-runs"
                 -P "${CLI_DIR}/run_golden_from_runs.cmake"
         WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
set_tests_properties(cli.golden_from_runs PROPERTIES LABELS unit)
