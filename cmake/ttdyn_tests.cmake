# Test registration helpers. Every test folder is globbed, so adding a file needs no CMake edit.
#
# ttdyn_gtest_folder(<dir> <label>): each subfolder <dir>/<name>/ (or <dir> itself when it holds
#   *.cpp directly) becomes one GoogleTest executable <label>_<name>; its tests are discovered and
#   carry the CTest label <label>.
include(GoogleTest)

# Links and definitions of every GoogleTest program; the shared precompiled header is built with
# the same, so that each program can reuse it (gcc rejects a PCH built with other flags).
function(ttdyn_gtest_usage target)
  target_link_libraries(${target} PRIVATE ttdyn::harness ttdyn::model ttdyn::reference
                        GTest::gtest GTest::gtest_main GTest::gmock ttdyn::warnings)
  target_compile_definitions(${target} PRIVATE
      TTDYN_SOURCE_DIR="${TTDYN_SOURCE_ROOT}" TTDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # The test programs' own code (assertions, fixtures, reference loops) is compiled at -O1 in a
  # release build: it is most of the first build's compile time, and -O3 buys it nothing. The model,
  # reference and harness libraries the tests call keep the release -O3, so the tests exercise the
  # same object code that runs the cases. No -ffast-math anywhere: -O1 and -O3 give the same IEEE
  # results for the test code's own arithmetic.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  # GCC 12 at -O1 misreads the inlined std::string operator+(string&&, const char*) of
  # `std::string(TTDYN_SOURCE_DIR) + "/…"` as an access past the 16-byte small-string buffer
  # (-Warray-bounds and -Wstringop-overflow, inside libstdc++'s char_traits) wherever the test code
  # builds a path that way; at -O3 it does not. The test programs' memory accesses are checked by
  # the ASan + UBSan tier instead.
  target_compile_options(${target} PRIVATE
      "$<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU>>:-Wno-array-bounds;-Wno-stringop-overflow>")
endfunction()

# The owner of the test programs' precompiled header (cmake/ttdyn_build_speed.cmake): created once.
function(ttdyn_test_pch_owner)
  if(TARGET ttdyn_test_pch)
    return()
  endif()
  set(anchor "${CMAKE_BINARY_DIR}/ttdyn_test_pch_anchor.cpp")
  file(CONFIGURE OUTPUT "${anchor}" CONTENT "// owner of the test programs' precompiled header\n")
  add_library(ttdyn_test_pch OBJECT "${anchor}")
  ttdyn_gtest_usage(ttdyn_test_pch)
  target_precompile_headers(ttdyn_test_pch PRIVATE ${TTDYN_TEST_PCH_HEADERS})
endfunction()

function(ttdyn_add_gtest target label)
  set(sources ${ARGN})
  add_executable(${target} ${sources})
  ttdyn_gtest_usage(${target})
  if(TTDYN_FAST_BUILD)
    ttdyn_test_pch_owner()
    target_precompile_headers(${target} REUSE_FROM ttdyn_test_pch)
    set_target_properties(${target} PROPERTIES
        UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${TTDYN_TEST_UNITY_BATCH})
  endif()
  # COST orders CTest's queue (the most costly first) when it has no timings of its own, as on
  # a fresh clone: the long tests start early instead of leaving one core idle at the end.
  set(cost 0)
  if(DEFINED ttdyn_gtest_cost)
    set(cost ${ttdyn_gtest_cost})
  endif()
  gtest_discover_tests(${target}
      WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}"
      PROPERTIES LABELS "${label}" COST ${cost}
      DISCOVERY_TIMEOUT 60)
endfunction()

function(ttdyn_gtest_folder dir label)
  file(GLOB subdirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${dir}/*")
  foreach(sub ${subdirs})
    if(IS_DIRECTORY "${sub}")
      file(GLOB srcs CONFIGURE_DEPENDS "${sub}/*.cpp")
      if(srcs)
        get_filename_component(name "${sub}" NAME)
        ttdyn_add_gtest(${label}_${name} ${label} ${srcs})
      endif()
    endif()
  endforeach()
endfunction()
