# The modal-exact accuracy gate's programs besides quick_modal_exact (label quick, globbed from
# suites/integration/modal_exact/ by ttdyn_gtest_folder; this folder is not globbed):
#   full_modal_exact (label full): the gate on V1v-full and V1l-full;
#   modal_exact_dt_sweep: not a test, the program that measures the largest Δt per case family
#     (docs/model.md §8).
set(ttdyn_modal_exact_dir "${CMAKE_CURRENT_LIST_DIR}/..")
ttdyn_add_gtest(full_modal_exact full
                "${ttdyn_modal_exact_dir}/full/accuracy_gate_full_test.cpp"
                "${ttdyn_modal_exact_dir}/gate_comparison.cpp")
add_executable(modal_exact_dt_sweep
               "${ttdyn_modal_exact_dir}/full/modal_exact_dt_sweep.cpp"
               "${ttdyn_modal_exact_dir}/gate_comparison.cpp")
target_link_libraries(modal_exact_dt_sweep PRIVATE ttdyn::harness ttdyn::model ttdyn::warnings)
target_compile_definitions(modal_exact_dt_sweep PRIVATE
    TTDYN_SOURCE_DIR="${TTDYN_SOURCE_ROOT}" TTDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
