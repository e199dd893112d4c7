# The dynamics core. Every .cpp below model/ is part of ttdyn::model; headers are included as
# "model/<subsystem>/<name>.hpp". No file I/O here beyond what a solver needs.
file(GLOB_RECURSE TTDYN_MODEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(ttdyn_model STATIC ${TTDYN_MODEL_SOURCES})
target_include_directories(ttdyn_model PUBLIC "$<BUILD_INTERFACE:${TTDYN_SOURCE_ROOT}>"
                                               "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# The warnings are ours to see, not a consumer's: build tree only (cmake/ttdyn_install.cmake).
target_link_libraries(ttdyn_model PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:ttdyn::warnings>)
# The headers are C++20: a consumer gets the standard with the target.
target_compile_features(ttdyn_model PUBLIC cxx_std_20)
set_target_properties(ttdyn_model PROPERTIES EXPORT_NAME model)
add_library(ttdyn::model ALIAS ttdyn_model)
# The train's car and connection loops and the track's wheel-point kernels carry OpenMP annotations;
# their thread count is set by model/parallel/thread_count.hpp (default 1). libgomp comes with
# Debian's gcc.
# Eigen is kept serial (EIGEN_DONT_PARALLELIZE, for every user of the headers): with OpenMP on, its
# large products would otherwise take OpenMP's default of one thread per core, outside that count.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(ttdyn_model PUBLIC OpenMP::OpenMP_CXX)
target_compile_definitions(ttdyn_model PUBLIC EIGEN_DONT_PARALLELIZE)
# A precompiled header, never a unity build (cmake/ttdyn_build_speed.cmake). It must leave the object
# code as it was (objdump -dr of every model object compared, with and without it). The files below
# came out with their functions and constant labels in another order: they are compiled without it.
if(TTDYN_FAST_BUILD)
  target_precompile_headers(ttdyn_model PRIVATE ${TTDYN_MODEL_PCH_HEADERS})
  set_source_files_properties(
      contact/profile.cpp contact/rigid_wheelset.cpp excitation/measured_irregularity.cpp
      excitation/sampled_irregularity.cpp metrics/sperling.cpp metrics/sperling_filter.cpp
      metrics/wheel_rail_safety.cpp track/track_parameters.cpp
      PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
