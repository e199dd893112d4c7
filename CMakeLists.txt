cmake_minimum_required(VERSION 3.25)
project(ttdyn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamics of a high-speed train coupled with a flexible ballast track")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TTDYN_BUILD_TESTS "Build the test suites under suites/" ON)
option(TTDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs under suites/bench" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The test programs, the harness and ttdyn use precompiled headers (cmake/ttdyn_build_speed.cmake);
  # ccache caches a compile that uses one only with these sloppiness settings (ccache manual,
  # "Precompiled headers"), else it compiles every such file uncached.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      "${CMAKE_COMMAND};-E;env;CCACHE_SLOPPINESS=pch_defines,time_macros;${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem unit_test_framework)

include(GNUInstallDirs)
# Installed data root (cases and reference data, laid out as in the source tree), relative to the
# install prefix: what source_dir() is for an installed ttdyn (cmake/ttdyn_install.cmake).
set(TTDYN_INSTALL_DATA_ROOT "${CMAKE_INSTALL_DATADIR}/ttdyn")

include(cmake/ttdyn_warnings.cmake)
include(cmake/ttdyn_build_speed.cmake)
include(cmake/ttdyn_tests.cmake)

# Source tree root is the include root: #include "model/track/rail_modal.hpp".
set(TTDYN_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(reference)
add_subdirectory(model)
add_subdirectory(tools)
include(cmake/ttdyn_install.cmake)

if(TTDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(suites)
endif()
