# The ttdyn command. Each subcommand lives in its own cmd_<name>.cpp and registers itself
# (command_registry.hpp), so adding a subcommand needs no edit here or in main.cpp.
file(GLOB TTDYN_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(ttdyn ${TTDYN_CLI_SOURCES})
target_link_libraries(ttdyn PRIVATE ttdyn::harness CLI11::CLI11 ttdyn::warnings)
# Option parsing and dispatch: -O2, as the harness (tools/harness/CMakeLists.txt says why).
target_compile_options(ttdyn PRIVATE $<$<CONFIG:Release>:-O2>)
if(TTDYN_FAST_BUILD)
  target_precompile_headers(ttdyn PRIVATE ${TTDYN_CLI_PCH_HEADERS})
  # Each cmd_*.cpp keeps its names in a namespace of its own (command_registry.hpp), so they merge;
  # main() sorts the commands by name, so the order of registration does not show.
  set_target_properties(ttdyn PROPERTIES
      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${TTDYN_CLI_UNITY_BATCH})
endif()
