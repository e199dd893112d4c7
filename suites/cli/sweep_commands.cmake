# `sweep point` and `sweep submit` without a cluster (issue 14; label unit): one point runs into the
# folder `sweep run` gives it; an index out of range, a missing engine and a bad time limit are bad
# input; without --now the scripts are written and the commands printed. The same on a real slurm:
# cluster.cmake. Included by suites/cli/CMakeLists.txt.
set(SWEEP_CASE suites/cli/sweep/quarter-car-sweep.toml)
ttdyn_cli_test(sweep_point_runs_one_point EXIT 0
               MATCH "point v250 \\(index 1\\): wrote .*/quarter-car-sweep/v250"
               OUT_DIR sweep-point
               FILE_MATCH quarter-car-sweep/v250/run.toml "complete = true\n"
               COMMAND sweep point ${SWEEP_CASE} --index 1 --out @OUT_DIR@)
ttdyn_cli_test(sweep_point_index_out_of_range EXIT 2
               MATCH "--index 4: out of range: the sweep of quarter-car-sweep \\([^)]*\\) has 4 points \\(indices 0 to 3\\)"
               OUT_DIR sweep-point-range
               COMMAND sweep point ${SWEEP_CASE} --index 4 --out @OUT_DIR@)
ttdyn_cli_test(sweep_submit_needs_an_engine EXIT 2
               MATCH "sweep submit: name the engine to submit to; supported: --slurm"
               COMMAND sweep submit ${SWEEP_CASE})
ttdyn_cli_test(sweep_submit_bad_time EXIT 2 MATCH "--time 'ten': not a slurm time limit"
               OUT_DIR sweep-submit-bad-time
               COMMAND sweep submit ${SWEEP_CASE} --slurm --time ten --out @OUT_DIR@)
ttdyn_cli_test(sweep_submit_writes_the_scripts EXIT 0
               MATCH "array=..sbatch --parsable [^\n]*/quarter-car-sweep/slurm/array.sbatch. &&\n  sbatch --dependency=afterok:[^\n]*/quarter-car-sweep/slurm/merge.sbatch"
               OUT_DIR sweep-submit
               FILE_MATCH quarter-car-sweep/slurm/array.sbatch "#SBATCH --array=0-3\nexec '/[^']*' sweep point '/"
                          quarter-car-sweep/slurm/merge.sbatch "#SBATCH --kill-on-invalid-dep=yes\nexec '/[^']*' sweep run '/"
               COMMAND sweep submit ${SWEEP_CASE} --slurm --partition test --out @OUT_DIR@)
