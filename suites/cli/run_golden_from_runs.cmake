# The steps of cli.golden_from_runs (golden_from_runs.cmake), in OUT_DIR:
#  1. a case that keeps its series: its golden folder from a run folder holds series.csv, passes;
#  2. the metrics-only sweep (suites/cli/golden-from-runs/): its points run into runs/<point id>/,
#     series.csv of one made unreadable as a table — accepted, only the metrics are taken; the
#     golden folders hold manifest.toml (series = false) and metrics.csv only, and `check` passes;
#  3. one run folder's Sperling index raised by 1 %: the golden folder made from it holds the raised
#     value (taken from the folder, nothing run) and `check` fails that metric alone;
#  4. the case file edited: every folder is stale, exit 2 naming them, no golden folder rewritten;
#  5. run.toml of one point complete = false, then its folder removed: exit 2 naming it.
set(case_src suites/cli/golden-from-runs/quarter-car-metrics-only.toml)
set(id quarter-car-metrics-only)
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
set(case "${OUT_DIR}/case.toml")
configure_file("${case_src}" "${case}" COPYONLY)
set(runs "${OUT_DIR}/runs")
set(golden "${OUT_DIR}/golden")

# ttdyn(<expected exit> <output regex> <args…>): runs it, fails unless the exit code and output match.
function(ttdyn expect match)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expect}")
    message(FATAL_ERROR "ttdyn ${ARGN}: exit ${rc}, expected ${expect}\n${out}${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${match}")
    message(FATAL_ERROR "ttdyn ${ARGN}: output does not match /${match}/\n${out}${err}")
  endif()
  message(STATUS "ttdyn ${ARGN}: exit ${rc} as expected")
endfunction()

function(expect_file path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "${path} was not written")
  endif()
endfunction()
function(expect_no_file path)
  if(EXISTS "${path}")
    message(FATAL_ERROR "${path} exists, expected none")
  endif()
endfunction()

# 1. A case that keeps its series: the golden folder from its run folder has series.csv and passes.
set(with_series suites/cli/sweep/quarter-car-sweep.toml)
ttdyn(0 "wrote" run ${with_series}@v300 --out "${OUT_DIR}/series-runs/quarter-car-sweep@v300")
ttdyn(0 "quarter-car-sweep@v300: wrote [^\n]* \\([0-9]+ rows x [0-9]+ channels, [0-9]+ metrics\\) from the run folder"
      golden update ${with_series}@v300 --from-runs "${OUT_DIR}/series-runs" --golden "${golden}")
expect_file("${golden}/quarter-car-sweep@v300/series.csv")
ttdyn(0 "quarter-car-sweep@v300: PASS" check ${with_series}@v300 --golden "${golden}"
      --out "${OUT_DIR}/check")

# 2. The metrics-only sweep from its run folders, one with a series.csv that is no table.
foreach(point v200 v250)
  ttdyn(0 "wrote" run "${case}@${point}" --out "${runs}/${id}@${point}")
endforeach()
file(WRITE "${runs}/${id}@v200/series.csv" "not a channel table\n")
file(SHA256 "${runs}/${id}@v200/run.toml" run_toml_before)
ttdyn(0 "${id}@v200: wrote [^\n]*\\(metrics only: [0-9]+ metrics\\) from the run folder [^\n]*${id}@v200/"
      golden update "${case}" --from-runs "${runs}" --golden "${golden}")
file(SHA256 "${runs}/${id}@v200/run.toml" run_toml_after)
if(NOT run_toml_before STREQUAL run_toml_after)
  message(FATAL_ERROR "golden update --from-runs changed the run folder's run.toml")
endif()
foreach(point v200 v250)
  expect_file("${golden}/${id}@${point}/metrics.csv")
  expect_no_file("${golden}/${id}@${point}/series.csv")
  file(READ "${golden}/${id}@${point}/manifest.toml" manifest)
  if(NOT manifest MATCHES "\nseries = false" OR NOT manifest MATCHES "\nseries_rows = 0\n")
    message(FATAL_ERROR "${id}@${point}/manifest.toml does not say series = false, 0 rows:\n${manifest}")
  endif()
endforeach()
ttdyn(0 "note: ${id}@v200: a metrics-only golden folder \\(series = false\\)[^\n]*\n${id}@v200: PASS.*check: 2 of 2 cases passed"
      check "${case}" --golden "${golden}" --out "${OUT_DIR}/check" -v)

# 3. The Sperling index of v200's run folder raised by 1 % (mantissa × 101 / 100, integer digits).
set(metrics "${runs}/${id}@v200/metrics.csv")
file(STRINGS "${metrics}" lines)
list(GET lines 0 header)
list(GET lines 1 row)
string(REPLACE "," ";" names "${header}")
string(REPLACE "," ";" values "${row}")
list(FIND names "body.az.sperling_vertical[-]" k)
if(k LESS 0)
  message(FATAL_ERROR "${metrics}: no body.az.sperling_vertical[-] in: ${header}")
endif()
list(GET values ${k} w)
if(NOT w MATCHES "^([1-8])\\.([0-9]+)e([-+][0-9]+)$")
  message(FATAL_ERROR "${metrics}: Sperling index ${w} is not of the form d.ddde±xx with d in 1–8")
endif()
set(exponent "${CMAKE_MATCH_3}")
string(LENGTH "${CMAKE_MATCH_2}" decimals)
math(EXPR raised "${CMAKE_MATCH_1}${CMAKE_MATCH_2} * 101 / 100")
string(SUBSTRING "${raised}" 0 1 lead)
string(SUBSTRING "${raised}" 1 ${decimals} rest)
set(w_raised "${lead}.${rest}e${exponent}")
list(REMOVE_AT values ${k})
list(INSERT values ${k} "${w_raised}")
string(REPLACE ";" "," row "${values}")
file(WRITE "${metrics}" "${header}\n${row}\n")
ttdyn(0 "${id}@v200: wrote" golden update "${case}@v200" --from-runs "${runs}" --golden "${golden}")
file(READ "${golden}/${id}@v200/metrics.csv" golden_metrics)
string(FIND "${golden_metrics}" "${w_raised}" at)
if(at LESS 0)
  message(FATAL_ERROR "the golden metrics.csv does not hold the run folder's raised value ${w_raised} "
                      "(was the case run instead?):\n${golden_metrics}")
endif()
ttdyn(1 "FAIL ${id}@v200: metric body.az.sperling_vertical\\[-\\]: [^\n]*golden = .*\n${id}@v200: FAIL — [0-9]+ checks, 1 failed.*${id}@v250: PASS.*check: 1 of 2 cases passed"
      check "${case}" --golden "${golden}" --out "${OUT_DIR}/check")

# 4. The case file edited (a comment): its hash differs, every run folder is stale.
file(SHA256 "${golden}/${id}@v250/manifest.toml" manifest_before)
file(APPEND "${case}" "# edited after the runs\n")
ttdyn(2 "not every case has a current run folder[^\n]*no golden folder written:\n  [^\n]*/runs/${id}@v200/: stale: made from another version of the case file \\(case hash [0-9a-f]+, now [0-9a-f]+\\)\n  [^\n]*/runs/${id}@v250/: stale"
      golden update "${case}" --from-runs "${runs}" --golden "${golden}")
file(SHA256 "${golden}/${id}@v250/manifest.toml" manifest_after)
if(NOT manifest_before STREQUAL manifest_after)
  message(FATAL_ERROR "a refused golden update --from-runs rewrote ${golden}/${id}@v250/")
endif()

# 5. Incomplete, then missing (the case as it was, so only v250 is refused).
configure_file("${case_src}" "${case}" COPYONLY)
file(READ "${runs}/${id}@v250/run.toml" run_toml)
string(REPLACE "complete = true" "complete = false\nstopped = \"SIGINT at t = 1.0 s\"" run_toml "${run_toml}")
file(WRITE "${runs}/${id}@v250/run.toml" "${run_toml}")
ttdyn(2 "no golden folder written:\n  [^\n]*/runs/${id}@v250/: incomplete: run.toml says complete = false \\(stopped = \"SIGINT at t = 1.0 s\"\\)"
      golden update "${case}" --from-runs "${runs}" --golden "${golden}")
file(REMOVE_RECURSE "${runs}/${id}@v250")
ttdyn(2 "no golden folder written:\n  [^\n]*/runs/${id}@v250/: missing: no such folder"
      golden update "${case}" --from-runs "${runs}" --golden "${golden}")
