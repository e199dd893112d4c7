# `ttdyn check --junit FILE` (issue 14 "JUnit for CI servers"), read back by libxml2's xmllint
# (libxml2-utils, tools/setup/install-deps.sh): H0 as it is gives one passing <testcase>; H0 with
# its contact stiffness ×1.01 fails (exit 1) and its <testcase> carries one <failure> per failing
# check whose message names the channel, the norm against its tolerance and the worst sample
# (index, time, golden and new values). Included from suites/cli/CMakeLists.txt (label unit: two
# H0 runs, 0.01 s each).
foreach(variant pass fail)
  add_test(NAME cli.check_junit_${variant}
           COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE} -DVARIANT=${variant}
                   "-DOUT_DIR=${CMAKE_BINARY_DIR}/cli-out/check-junit-${variant}"
                   -P "${CLI_DIR}/run_check_junit.cmake"
           WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
  set_tests_properties(cli.check_junit_${variant} PROPERTIES LABELS unit)
endforeach()
# A JUnit file that cannot be written is an output error: exit 2, naming the path.
ttdyn_cli_test(check_junit_unwritable EXIT 2 MATCH "cannot create the folder /dev/null"
               COMMAND check ${H0} --out ${CMAKE_BINARY_DIR}/cli-out/check-junit-unwritable
                       --junit /dev/null/junit.xml)
