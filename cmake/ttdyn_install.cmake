# `cmake --install <build> --prefix P`: the libraries, their headers, the ttdyn command and the data
# it reads, with a CMake package so that another project writes
#   find_package(ttdyn CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE ttdyn::harness)   # or ttdyn::model alone
# Layout under P:
#   lib/libttdyn_model.a, lib/libttdyn_harness.a
#   include/model/…, include/tools/harness/…, include/reference/analytic/… (the same include
#     paths as in the source tree: #include "model/contact/hertz.hpp")
#   bin/ttdyn
#   share/ttdyn/reference/data/…, share/ttdyn/suites/cases/*.toml (the data root: an installed
#     program reads cases by id and parameter sets, profiles and spectra from here)
#   lib/cmake/ttdyn/ttdynConfig.cmake, ttdynConfigVersion.cmake, ttdynTargets*.cmake
include(CMakePackageConfigHelpers)

set(TTDYN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/ttdyn")

install(TARGETS ttdyn_model ttdyn_harness ttdyn_reference
        EXPORT ttdynTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(TARGETS ttdyn RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

foreach(dir model tools/harness reference/analytic)
  install(DIRECTORY "${TTDYN_SOURCE_ROOT}/${dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/${dir}"
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(DIRECTORY "${TTDYN_SOURCE_ROOT}/reference/data/"
        DESTINATION "${TTDYN_INSTALL_DATA_ROOT}/reference/data")
install(DIRECTORY "${TTDYN_SOURCE_ROOT}/suites/cases/"
        DESTINATION "${TTDYN_INSTALL_DATA_ROOT}/suites/cases")

install(EXPORT ttdynTargets NAMESPACE ttdyn:: DESTINATION "${TTDYN_INSTALL_CMAKEDIR}")
configure_package_config_file(
    "${CMAKE_CURRENT_LIST_DIR}/ttdynConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/ttdynConfig.cmake"
    INSTALL_DESTINATION "${TTDYN_INSTALL_CMAKEDIR}"
    PATH_VARS TTDYN_INSTALL_DATA_ROOT)
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(
    "${CMAKE_CURRENT_BINARY_DIR}/ttdynConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ttdynConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/ttdynConfigVersion.cmake"
        DESTINATION "${TTDYN_INSTALL_CMAKEDIR}")
