# `sweep point` (issue 14; label unit): one point runs into the folder `sweep run` gives it; an
# index out of range is bad input. Included by suites/cli/CMakeLists.txt.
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
