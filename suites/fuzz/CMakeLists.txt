# Fuzz targets, one per reader of files that may arrive in a pull request (issue 18): a case file
# with its parameter resolution, a profile, a measured irregularity CSV, a golden folder.
#  * Every preset builds fuzz_replay_<target> (the target with replay_main.cpp instead of libFuzzer)
#    and runs it over the target's corpus as the test fuzz.replay.<target> (label unit): seconds in
#    CI, sanitizer-checked in the asan preset.
#  * The fuzz preset (clang, libFuzzer, ASan + UBSan) also builds fuzz_<target>, the libFuzzer
#    program; tools/fuzz-campaign.sh runs a campaign. An input that crashed goes into
#    corpus/<target>/ so its replay guards the fix.
option(TTDYN_BUILD_FUZZERS "build the libFuzzer programs (needs clang; see the fuzz preset)" OFF)

set(FUZZ_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(ROOT "${TTDYN_SOURCE_ROOT}")
# The seed corpus of each target: its own folder (seeds and regression inputs) and the
# repository's files of that kind (cheap cases only: a flexible-track validation takes seconds).
set(CORPUS_case_file "${FUZZ_DIR}/corpus/case_file" "${ROOT}/suites/cases/H0-quarter-car.toml"
    "${ROOT}/suites/cases/VTM-rigid-tangent-quick.toml" "${ROOT}/suites/cases/VTM-rigid-curve-quick.toml"
    "${ROOT}/suites/cli/bad-cases" "${ROOT}/suites/cli/hostile-cases")
set(CORPUS_profile "${FUZZ_DIR}/corpus/profile" "${ROOT}/reference/data/profiles/MBench_S1002_v3.prw"
    "${ROOT}/reference/data/profiles/MBench_UIC60_v3.prr")
set(CORPUS_irregularity_csv "${FUZZ_DIR}/corpus/irregularity_csv")
set(CORPUS_golden_folder "${FUZZ_DIR}/corpus/golden_folder")

# The replay main() is the same for every target: compiled once.
add_library(fuzz_replay_main OBJECT replay_main.cpp)
target_link_libraries(fuzz_replay_main PRIVATE ttdyn::warnings)
foreach(t case_file profile irregularity_csv golden_folder)
  add_executable(fuzz_replay_${t} fuzz_${t}.cpp $<TARGET_OBJECTS:fuzz_replay_main>)
  target_link_libraries(fuzz_replay_${t} PRIVATE ttdyn::harness ttdyn::model ttdyn::warnings)
  add_test(NAME fuzz.replay.${t} COMMAND fuzz_replay_${t} ${CORPUS_${t}} WORKING_DIRECTORY "${ROOT}")
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS unit)
  if(TTDYN_BUILD_FUZZERS)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE ttdyn::harness ttdyn::model ttdyn::warnings)
  endif()
endforeach()
