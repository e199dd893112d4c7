# Runs that survive faults (issue 18): bash scripts in suites/cli/faults/ that send SIGINT/SIGTERM
# to `ttdyn run`, `check` and `golden update`, fill the disk with `ulimit -f`, and point outputs
# at unwritable folders; each checks the exit code, the message naming the path, that no partial
# or temporary file is left and that golden folders are untouched. Included by
# suites/cli/CMakeLists.txt; label `unit`. A script exits 77 to be reported as skipped.
find_program(TTDYN_BASH bash REQUIRED)
set(FAULTS_DIR ${CLI_DIR}/faults)

# ttdyn_fault_test(<name> <script> [args…]): runs <script> EXE SRC WORK [args…].
function(ttdyn_fault_test name script)
  add_test(NAME cli.faults.${name}
           COMMAND ${TTDYN_BASH} ${FAULTS_DIR}/${script} ${TTDYN_EXE} ${TTDYN_SOURCE_ROOT}
                   ${CMAKE_BINARY_DIR}/cli-out/faults/${name} ${ARGN})
  set_tests_properties(cli.faults.${name} PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60)
endfunction()

ttdyn_fault_test(interrupt interrupt.sh)
ttdyn_fault_test(disk_full disk_full.sh)
ttdyn_fault_test(unwritable_under_file unwritable.sh under-file)
ttdyn_fault_test(unwritable_read_only unwritable.sh read-only)
# Speed sweeps: byte-identical tables for any --jobs, reuse of complete points, SIGINT and resume.
ttdyn_fault_test(sweep sweep.sh)
set_tests_properties(cli.faults.sweep PROPERTIES TIMEOUT 300)
