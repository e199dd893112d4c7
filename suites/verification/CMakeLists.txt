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
  # The tests below are read from the file's tags, variants and sweep: an edit re-configures.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${case_file}")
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
  file(STRINGS "${case_file}" sweep_header REGEX "^\\[sweep\\]")
  if(NOT sweep_header)  # a sweep case stands for its points (below)
    add_test(NAME verification.${case_id}
             COMMAND verification_cases --log_level=test_suite -- --case "${case_file}"
             WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
    set(cost 0)
    if(case_id MATCHES "^TTM-|^V2-")  # trains: minutes (see the sweep points below)
      set(cost 160)
    endif()
    set_tests_properties(verification.${case_id} PROPERTIES LABELS "${labels}" COST ${cost})
  endif()
  file(STRINGS "${case_file}" variant_lines REGEX "^\\[variants\\.[A-Za-z0-9_-]+\\]")
  foreach(variant_line ${variant_lines})
    string(REGEX REPLACE "^\\[variants\\.([A-Za-z0-9_-]+)\\].*" "\\1" variant "${variant_line}")
    add_test(NAME verification.${case_id}@${variant}
             COMMAND verification_cases --log_level=test_suite -- --case "${case_file}@${variant}"
             WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
    set_tests_properties(verification.${case_id}@${variant} PROPERTIES LABELS "${labels}")
  endforeach()
  # A [sweep]'s points are variants too (tools/harness/case/sweep_points.hpp): v<speed>-c<cars>, or
  # v<speed> without `cars`, the speed as its shortest decimal ("200", "237.5"). A name written
  # here that the harness does not produce fails as "no variant", so the two cannot drift apart.
  file(STRINGS "${case_file}" speed_line REGEX "^speeds_kmh[ \t]*=")
  file(STRINGS "${case_file}" cars_line REGEX "^cars[ \t]*=[ \t]*\\[")
  string(REGEX REPLACE "#.*$" "" speed_line "${speed_line}")
  string(REGEX REPLACE "#.*$" "" cars_line "${cars_line}")
  if(speed_line)
    string(REGEX MATCHALL "[0-9.]+" speeds "${speed_line}")
    set(formations "")
    if(cars_line)
      string(REGEX MATCHALL "[0-9]+" formations "${cars_line}")
    endif()
    if(NOT formations)
      set(formations "-")
    endif()
    foreach(cars ${formations})
      foreach(speed ${speeds})
        string(REGEX REPLACE "(\\.[0-9]*[1-9])0+$" "\\1" speed "${speed}")
        string(REGEX REPLACE "\\.0*$" "" speed "${speed}")
        if(cars STREQUAL "-")
          set(point "v${speed}")
        else()
          set(point "v${speed}-c${cars}")
        endif()
        add_test(NAME verification.${case_id}@${point}
                 COMMAND verification_cases --log_level=test_suite -- --case "${case_file}@${point}"
                 WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
        # A train's points take minutes: queued first when CTest has no timings (a fresh clone).
        set(cost 0)
        if(NOT cars STREQUAL "-" AND cars GREATER 1)
          math(EXPR cost "20 * ${cars}")
        endif()
        set_tests_properties(verification.${case_id}@${point} PROPERTIES LABELS "${labels}"
                             COST ${cost})
      endforeach()
    endforeach()
  endif()
endforeach()
