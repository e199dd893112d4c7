# ttdyn::harness: case and parameter files, channel files, golden comparison, report building.
file(GLOB_RECURSE TTDYN_HARNESS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(ttdyn_harness STATIC ${TTDYN_HARNESS_SOURCES})
target_include_directories(ttdyn_harness PUBLIC "$<BUILD_INTERFACE:${TTDYN_SOURCE_ROOT}>"
                                                 "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(ttdyn_harness
    PUBLIC ttdyn::model ttdyn::reference toml11::toml11 fmt::fmt Threads::Threads
           Boost::iostreams Boost::filesystem
    PRIVATE $<BUILD_INTERFACE:ttdyn::warnings>)
# Build facts for run.toml and the source root source_dir() falls back to; an installed consumer
# gets none of them (build tree only).
target_compile_definitions(ttdyn_harness PUBLIC
    $<BUILD_INTERFACE:TTDYN_SOURCE_DIR_DEFAULT="${TTDYN_SOURCE_ROOT}">
    $<BUILD_INTERFACE:TTDYN_BUILD_TYPE="${CMAKE_BUILD_TYPE}">
    "$<BUILD_INTERFACE:TTDYN_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\">")
# An installed program finds its data root from its own path: <bin>/<this>/ (case_file.cpp).
file(RELATIVE_PATH TTDYN_DATA_ROOT_FROM_BIN "/${CMAKE_INSTALL_BINDIR}" "/${TTDYN_INSTALL_DATA_ROOT}")
set_source_files_properties(case/case_file.cpp PROPERTIES
    COMPILE_DEFINITIONS TTDYN_DATA_ROOT_FROM_BIN="${TTDYN_DATA_ROOT_FROM_BIN}")
# The harness reads and writes files and compares tables around the time loop; -O2 is ample there
# and -O3's extra inlining and vectorisation are most of what its template-heavy translation units
# (toml11, fmt) cost to compile. The two files that drive the time loop (integ.step per step) keep
# the release -O3 (a source's options come after the target's, and the last -O wins).
target_compile_options(ttdyn_harness PRIVATE $<$<CONFIG:Release>:-O2>)
set_source_files_properties(run/quarter_car_case.cpp run/vehicle_case.cpp
    PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O3>)
set_target_properties(ttdyn_harness PROPERTIES EXPORT_NAME harness)
add_library(ttdyn::harness ALIAS ttdyn_harness)
if(TTDYN_FAST_BUILD)
  target_precompile_headers(ttdyn_harness PRIVATE ${TTDYN_HARNESS_PCH_HEADERS})
  # With the headers in another order gcc 12 inlines this file's push_back of a literal differently
  # and reports a false -Warray-bounds in <bits/char_traits.h>: compiled without the PCH.
  set_source_files_properties(report/quick_audit.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  # Alone: quick_audit.cpp (above); case_file.cpp, which has a definition of its own; and the two
  # files with a time loop (integ.step per step), whose code stays what it was.
  ttdyn_unity_by_folder(ttdyn_harness "${CMAKE_CURRENT_SOURCE_DIR}" ${TTDYN_HARNESS_UNITY_BATCH}
      ALONE report/quick_audit.cpp case/case_file.cpp run/quarter_car_case.cpp run/vehicle_case.cpp)
endif()
