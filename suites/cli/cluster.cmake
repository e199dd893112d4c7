# Sweeps on a cluster (issue 14): suites/cli/cluster/slurm_array.sh starts a single-node slurm
# (munged, slurmctld, slurmd of its own, in a temporary folder), runs the quick four-point sweep
# as a job array and a merge job (`ttdyn sweep submit --slurm --now`), compares the merged table
# with a local run, and stops what it started. Label `cluster`, in the CI filter
# (CMakePresets.json). It fails, not skips, without slurm and munge: CI must run it.
# Included by suites/cli/CMakeLists.txt.
find_program(TTDYN_BASH bash REQUIRED)
add_test(NAME cli.cluster.slurm_array
         COMMAND ${TTDYN_BASH} ${CLI_DIR}/cluster/slurm_array.sh ${TTDYN_EXE} ${TTDYN_SOURCE_ROOT})
# Two array tasks run at once on the node: the test takes two processors.
set_tests_properties(cli.cluster.slurm_array PROPERTIES LABELS cluster TIMEOUT 900 PROCESSORS 2)

