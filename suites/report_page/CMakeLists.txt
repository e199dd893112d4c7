# The report page (issue 14): its layout as unit tests, `report --case` on bad input, and the page
# of a small report loaded in a headless browser.
ttdyn_add_gtest(unit_report_page unit ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.cpp)

# report_page_bad_input(<name> <regex> <args…>): exit 2 with the message, before anything runs.
function(report_page_bad_input name match)
  add_test(NAME report_page.${name}
           COMMAND "${CMAKE_COMMAND}" -DEXE=$<TARGET_FILE:ttdyn> "-DARGS=${ARGN}" -DEXPECT_EXIT=2
                   "-DMATCH=${match}" -P "${TTDYN_SOURCE_ROOT}/suites/cli/run_cli.cmake"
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

# Label quick: it runs two cases (≈ 20 s). CI installs the browser (tools/setup/install-deps.sh);
# without it the test fails rather than skips, so a missing browser cannot hide a broken page.
find_program(TTDYN_BASH bash REQUIRED)
add_test(NAME report_page.headless_browser
         COMMAND ${TTDYN_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/report_page.sh $<TARGET_FILE:ttdyn>
                 ${TTDYN_SOURCE_ROOT} ${CMAKE_BINARY_DIR}/report-page-out)
set_tests_properties(report_page.headless_browser PROPERTIES LABELS quick TIMEOUT 300)
