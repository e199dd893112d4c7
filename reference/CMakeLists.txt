# Independent references: header-only closed forms (analytic/) and published data (data/).
# Nothing here includes model/ — a reference must not be produced by the model it checks.
add_library(ttdyn_reference INTERFACE)
target_include_directories(ttdyn_reference INTERFACE "$<BUILD_INTERFACE:${TTDYN_SOURCE_ROOT}>"
                                                   "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(ttdyn_reference INTERFACE Eigen3::Eigen)
# The data folder of the source tree, or of the installed package (cmake/ttdyn_install.cmake).
target_compile_definitions(ttdyn_reference INTERFACE
    "$<BUILD_INTERFACE:TTDYN_REFERENCE_DATA_DIR=\"${TTDYN_SOURCE_ROOT}/reference/data\">"
    "$<INSTALL_INTERFACE:TTDYN_REFERENCE_DATA_DIR=\"$<INSTALL_PREFIX>/${TTDYN_INSTALL_DATA_ROOT}/reference/data\">")
set_target_properties(ttdyn_reference PROPERTIES EXPORT_NAME reference)
add_library(ttdyn::reference ALIAS ttdyn_reference)
