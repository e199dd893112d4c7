# Boost.Test verification suite: every case file in suites/cases/ becomes one CTest test that runs
# the case and checks it against golden/<case-id>/. The case's `tags` become the CTest labels
# (quick / full / ...), so `ctest -L quick` runs exactly the quick cases. Each `[variants.<name>]`
# table of a case file adds the test verification.<case-id>@<name> (golden/<case-id>@<name>/) with
# the case's labels.
file(GLOB verification_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT verification_sources)
  return()
endif()
add_executable(verification_cases ${verification_sources})
target_link_libraries(verification_cases PRIVATE ttdyn::harness ttdyn::model
                      Boost::unit_test_framework ttdyn::warnings)
target_compile_definitions(verification_cases PRIVATE BOOST_TEST_DYN_LINK
    TTDYN_SOURCE_DIR="${TTDYN_SOURCE_ROOT}")

file(GLOB case_files CONFIGURE_DEPENDS "${TTDYN_SOURCE_ROOT}/suites/cases/*.toml")
foreach(case_file ${case_files})
  get_filename_component(case_id "${case_file}" NAME_WE)
  file(STRINGS "${case_file}" tag_line REGEX "^tags[ \t]*=")
  set(labels "")
  if(tag_line)
    string(REGEX MATCHALL "\"[A-Za-z0-9_-]+\"" quoted "${tag_line}")
    foreach(q ${quoted})
      string(REPLACE "\"" "" q "${q}")
      list(APPEND labels "${q}")
    endforeach()
  endif()
  if(NOT labels)
    set(labels full)
  endif()
  add_test(NAME verification.${case_id}
           COMMAND verification_cases --log_level=test_suite -- --case "${case_file}"
           WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
  set_tests_properties(verification.${case_id} PROPERTIES LABELS "${labels}")
  file(STRINGS "${case_file}" variant_lines REGEX "^\\[variants\\.[A-Za-z0-9_-]+\\]")
  foreach(variant_line ${variant_lines})
    string(REGEX REPLACE "^\\[variants\\.([A-Za-z0-9_-]+)\\].*" "\\1" variant "${variant_line}")
    add_test(NAME verification.${case_id}@${variant}
             COMMAND verification_cases --log_level=test_suite -- --case "${case_file}@${variant}"
             WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
    set_tests_properties(verification.${case_id}@${variant} PROPERTIES LABELS "${labels}")
  endforeach()
endforeach()
