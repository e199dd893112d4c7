# The report page (issue 14): `report --case` on bad input, and the page of a small report loaded
# in a headless browser (its layout's unit tests: suites/unit/harness/report/report_layout_test.cpp).
# Included by suites/cli/CMakeLists.txt.

# report_page_bad_input(<name> <regex> <args…>): exit 2 with the message, before anything runs.
function(report_page_bad_input name match)
  add_test(NAME report_page.${name}
           COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE} "-DARGS=${ARGN}" -DEXPECT_EXIT=2
                   "-DMATCH=${match}" -P "${CLI_DIR}/run_cli.cmake"
           WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
  set_tests_properties(report_page.${name} PROPERTIES LABELS unit)
endfunction()
set(BAD_OUT "${CMAKE_BINARY_DIR}/cli-out/report-page-bad")
report_page_bad_input(unknown_case "no-such-case: no such case file"
                      report --case no-such-case --out ${BAD_OUT})
report_page_bad_input(unknown_variant "V1v-quick.toml: no variant 'nope'"
                      report --case H0-quarter-car --case V1v-quick@nope --out ${BAD_OUT})
report_page_bad_input(case_and_tier "--tier excludes --case"
                      report --case H0-quarter-car --tier quick --out ${BAD_OUT})

find_program(TTDYN_BASH bash REQUIRED)
# Label quick: it runs two cases (≈ 20 s). CI installs the browser (tools/setup/install-deps.sh);
# without it the test fails rather than skips, so a missing browser cannot hide a broken page.
add_test(NAME report_page.headless_browser
         COMMAND ${TTDYN_BASH} ${CLI_DIR}/report_page/report_page.sh ${TTDYN_EXE}
                 ${TTDYN_SOURCE_ROOT} ${CMAKE_BINARY_DIR}/report-page-out)
set_tests_properties(report_page.headless_browser PROPERTIES LABELS quick TIMEOUT 300)
