# Build time of a fresh build (issue 14, "A faster first build"). Most of it went into re-parsing the
# same third-party headers (GoogleTest/gmock, Eigen, toml11, fmt, CLI11) in ~200 translation units.
#  * Precompiled headers for the test programs (one PCH shared by all of them), the harness, ttdyn
#    and the model library.
#  * Unity builds for the test programs, the harness (one translation unit per folder) and ttdyn:
#    their sources are merged into a few translation units.
# The model library (model/) gets no unity build: merging its files would change inlining in the
# time loop. Its precompiled header changes parsing only: its object code stays what it was (objdump
# -dr of every model object compared, with and without; model/CMakeLists.txt names the files that
# are compiled without it, since their functions came out in another order).
option(TTDYN_FAST_BUILD "precompiled headers for all, unity builds for tests, harness and ttdyn" ON)

# Headers every test program's translation units parse (GoogleTest, gmock, Eigen via model/ and
# reference/, fmt and toml11 via the harness headers) and the standard headers around them.
set(TTDYN_TEST_PCH_HEADERS
    <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Dense> <fmt/format.h> <toml.hpp>
    <algorithm> <cmath> <filesystem> <fstream> <functional> <iostream> <limits> <map> <memory>
    <numbers> <random> <sstream> <stdexcept> <string> <vector>)
set(TTDYN_HARNESS_PCH_HEADERS
    <Eigen/Core> <Eigen/Dense> <fmt/format.h> <toml.hpp>
    <algorithm> <array> <cmath> <filesystem> <fstream> <iostream> <limits> <map> <memory>
    <optional> <sstream> <stdexcept> <string> <string_view> <vector>)
set(TTDYN_CLI_PCH_HEADERS <CLI/CLI.hpp> ${TTDYN_HARNESS_PCH_HEADERS})
# The model's own third-party and standard headers (Eigen and what most model files include).
set(TTDYN_MODEL_PCH_HEADERS
    <Eigen/Core> <Eigen/Dense>
    <algorithm> <array> <cmath> <complex> <cstddef> <limits> <memory> <numbers> <stdexcept>
    <string> <vector>)
# Test files merged per unity translation unit: a test folder of ≈ 10 files gives 2 translation
# units, so 2 cores stay busy on the last test program too.
set(TTDYN_TEST_UNITY_BATCH 6)
# ttdyn's cmd_*.cpp merged per unity translation unit: main.cpp and 20 commands give 2 of them.
set(TTDYN_CLI_UNITY_BATCH 11)
# Harness files merged per unity translation unit, taken folder by folder (a folder of more files
# gives several): files of one folder share most of their headers, and a name in one file's
# anonymous namespace only has to be unique within its folder.
set(TTDYN_HARNESS_UNITY_BATCH 7)

# ttdyn_unity_by_folder(<target> <root> <batch> [ALONE <file relative to root>...]): a unity build
# of <target> whose translation units each merge files of one folder below <root>, a folder of n
# files split evenly into ceil(n / <batch>) of them; the ALONE files stay translation units of their
# own.
function(ttdyn_unity_by_folder target root batch)
  cmake_parse_arguments(U "" "" "ALONE" ${ARGN})
  get_target_property(sources ${target} SOURCES)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(keys "")
  foreach(src ${sources})
    file(RELATIVE_PATH rel "${root}" "${src}")
    if(NOT rel IN_LIST U_ALONE)
      get_filename_component(folder "${rel}" DIRECTORY)
      string(MAKE_C_IDENTIFIER "folder_${folder}" key)
      list(APPEND keys ${key})
      list(APPEND files_${key} "${src}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES keys)
  foreach(key ${keys})
    list(LENGTH files_${key} n)
    math(EXPR parts "(${n} + ${batch} - 1) / ${batch}")
    set(i 0)
    foreach(src ${files_${key}})
      math(EXPR part "${i} * ${parts} / ${n}")
      math(EXPR i "${i} + 1")
      set_source_files_properties("${src}" TARGET_DIRECTORY ${target} PROPERTIES
          UNITY_GROUP "${key}_${part}")
    endforeach()
  endforeach()
endfunction()
