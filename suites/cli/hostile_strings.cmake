# Hostile strings (issue 18): identifiers from case files name folders and files and reach gnuplot
# scripts and HTML pages, so a case file from a pull request could otherwise run commands
# (backquotes, $(…)) or write outside golden/ and reports/out/ (../). Each case below must be
# refused with exit 2 and a message that names the file, the key and the rule — and, run from a
# fresh folder, leave nothing behind (run_hostile.cmake). Included by suites/cli/CMakeLists.txt.
set(HOSTILE ${CLI_DIR}/hostile-cases)
set(ID_RULE "case id '.*' is not allowed: use letters, digits and _ \\. \\+ -")

# ttdyn_hostile_test(<name> EXIT <code> MATCH <regex> COMMAND <args...>): @WORK@ in the args is the
# fresh working folder.
function(ttdyn_hostile_test name)
  cmake_parse_arguments(T "" "EXIT;MATCH" "COMMAND" ${ARGN})
  add_test(NAME cli.hostile.${name}
           COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE} "-DARGS=${T_COMMAND}"
                   -DEXPECT_EXIT=${T_EXIT} "-DMATCH=${T_MATCH}"
                   "-DHOME_DIR=${CMAKE_CURRENT_BINARY_DIR}/hostile/${name}"
                   "-DSOURCE_DIR=${TTDYN_SOURCE_ROOT}"
                   -P "${CLI_DIR}/run_hostile.cmake")
  set_tests_properties(cli.hostile.${name} PROPERTIES LABELS unit)
endfunction()

foreach(kind backquote dollar escaping slash dotdot newline nul quote long empty)
  ttdyn_hostile_test(validate_${kind}_id EXIT 2
                     MATCH "${kind}-id.toml:[0-9]+: case.id: ${ID_RULE}"
                     COMMAND validate ${HOSTILE}/${kind}-id.toml)
endforeach()
# The two attacks as a user would try them: `check` with a 5 % change (overlay figures are drawn
# for failing channels) and `golden update` (writes golden/<id>/).
ttdyn_hostile_test(check_backquote_id EXIT 2 MATCH "case.id: ${ID_RULE}"
                   COMMAND check ${HOSTILE}/backquote-id.toml --scale quarter_car.contact_stiffness=1.05
                           --out @WORK@/reports --golden @WORK@/golden)
ttdyn_hostile_test(check_dollar_id EXIT 2 MATCH "case.id: ${ID_RULE}"
                   COMMAND check ${HOSTILE}/dollar-id.toml --out @WORK@/reports --golden @WORK@/golden)
ttdyn_hostile_test(golden_update_escaping_id EXIT 2 MATCH "case.id: ${ID_RULE}"
                   COMMAND golden update ${HOSTILE}/escaping-id.toml --golden @WORK@/golden)
ttdyn_hostile_test(run_newline_id EXIT 2 MATCH "case.id: ${ID_RULE}"
                   COMMAND run ${HOSTILE}/newline-id.toml --out @WORK@/run)
ttdyn_hostile_test(validate_variant_name EXIT 2
                   MATCH "hostile-variant.toml:[0-9]+: variants\\..*: variant name '\\$\\(touch pwned\\)/x' is not allowed"
                   COMMAND validate ${HOSTILE}/hostile-variant.toml)
ttdyn_hostile_test(golden_update_variant_name EXIT 2 MATCH "variant name '.*' is not allowed"
                   COMMAND golden update ${HOSTILE}/hostile-variant.toml --golden @WORK@/golden)
