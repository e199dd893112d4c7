# The installed package (cmake/ttdyn_install.cmake, issue 14 "A CMake package"): this build tree
# is installed into a prefix under the build tree (nothing is rebuilt), then examples/consumer is
# configured, built and run against it with find_package(ttdyn CONFIG), and the installed `ttdyn`
# runs a case from another folder, reading the installed data. Label `unit` (CI runs it).
set(PKG_DIR "${CMAKE_BINARY_DIR}/package-test")
find_program(TTDYN_CCACHE ccache)
add_test(NAME package.consumer
         COMMAND "${CMAKE_COMMAND}"
                 "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DWORK_DIR=${PKG_DIR}"
                 "-DCONSUMER_DIR=${TTDYN_SOURCE_ROOT}/examples/consumer"
                 "-DGENERATOR=${CMAKE_GENERATOR}" "-DCXX=${CMAKE_CXX_COMPILER}"
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DLAUNCHER=${TTDYN_CCACHE}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake")
# The consumer's one translation unit compiles in ≈ 30 s without ccache; its run is 20 m of one car.
set_tests_properties(package.consumer PROPERTIES LABELS unit TIMEOUT 300)
