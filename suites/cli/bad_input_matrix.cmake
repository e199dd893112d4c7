# The bad-input matrix (issue 18, "Inputs that cannot crash it"): every kind of bad file or value a
# user can hand to ttdyn, each refused with exit code 2 and a message that names the file, the line
# and the key (field/line for CSV and profile files), leaving nothing half-written
# (run_bad_input.cmake checks that no file appeared or changed). Kinds already covered in
# suites/cli/CMakeLists.txt (unknown key, wrong type, negative dt, duplicate key, unstable dt,
# missing parameter set, bad variant setting, unknown variant, missing case file, unknown --set
# key, unknown subcommand) are not repeated here. Included by suites/cli/CMakeLists.txt.
set(BI suites/cli/bad-input)
set(TAN suites/cases/VTM-rigid-tangent-quick.toml)
set(GOOD_RAIL reference/data/profiles/MBench_UIC60_v3.prr)
set(GOOD_WHEEL reference/data/profiles/MBench_S1002_v3.prw)

# ttdyn_bad_input_test(<name> MATCH <regex> COMMAND <args...> [DATA] [OVERLAY <dest|src>...]
#                      [GOLDEN <folder>] [PATCH <file|from|to>...] [REMOVE <file>...]
#                      [TRUNCATE <file|N[|partial]>]): expects exit 2; @WORK@ = the test's folder.
function(ttdyn_bad_input_test name)
  cmake_parse_arguments(T "DATA" "MATCH;GOLDEN;TRUNCATE" "COMMAND;OVERLAY;PATCH;REMOVE" ${ARGN})
  add_test(NAME cli.bad.${name}
           COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE} "-DARGS=${T_COMMAND}" -DEXPECT_EXIT=2
                   "-DMATCH=${T_MATCH}" "-DHOME_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad-input/${name}"
                   "-DSOURCE_DIR=${TTDYN_SOURCE_ROOT}" -DDATA=${T_DATA} "-DOVERLAY=${T_OVERLAY}"
                   "-DGOLDEN=${T_GOLDEN}" "-DPATCH=${T_PATCH}" "-DREMOVE=${T_REMOVE}"
                   "-DTRUNCATE=${T_TRUNCATE}" -P "${CLI_DIR}/run_bad_input.cmake")
  set_tests_properties(cli.bad.${name} PROPERTIES LABELS unit)
endfunction()

# --- case files ---------------------------------------------------------------------------------
ttdyn_bad_input_test(case_toml_syntax
  MATCH "toml-syntax.toml:[0-9]+: TOML syntax error"
  COMMAND validate ${BI}/case/toml-syntax.toml)
ttdyn_bad_input_test(case_not_utf8
  MATCH "latin1.toml:[0-9]+: not UTF-8 \\(byte 0xE9 at column [0-9]+\\): TOML files must be UTF-8"
  COMMAND validate ${BI}/case/latin1.toml)
ttdyn_bad_input_test(case_missing_key
  MATCH "missing-key.toml: run.speed_kmh: missing key \\(required; the \\[run\\] table from line [0-9]+"
  COMMAND run ${BI}/case/missing-key.toml --out @WORK@/out)
ttdyn_bad_input_test(case_missing_section
  MATCH "missing-section.toml: run.speed_kmh: missing key \\(required; add a \\[run\\] table"
  COMMAND validate ${BI}/case/missing-section.toml)
ttdyn_bad_input_test(case_nan
  MATCH "nan.toml:[0-9]+: irregularity.amplitude: value must be finite"
  COMMAND validate ${BI}/case/nan.toml)
ttdyn_bad_input_test(case_inf
  MATCH "inf.toml:[0-9]+: run.speed_kmh: value must be finite"
  COMMAND run ${BI}/case/inf.toml --out @WORK@/out)
ttdyn_bad_input_test(case_sweep_without_points
  MATCH "sweep-empty.toml:[0-9]+: sweep.speeds_kmh: a sweep with no points"
  COMMAND validate ${BI}/case/sweep-empty.toml)
ttdyn_bad_input_test(case_sweep_repeated_speed
  MATCH "sweep-repeated-speed.toml:[0-9]+: sweep.speeds_kmh: entry 3 repeats entry 1 \\(200\\)"
  COMMAND sweep run ${BI}/case/sweep-repeated-speed.toml --out @WORK@/sweeps)
ttdyn_bad_input_test(case_unknown_kind
  MATCH "unknown-kind.toml:[0-9]+: case.kind: unknown case kind 'quarter-carr'"
  COMMAND validate ${BI}/case/unknown-kind.toml)
ttdyn_bad_input_test(case_unknown_choice
  MATCH "unknown-choice.toml:[0-9]+: irregularity.kind: 'sinus' is not one of"
  COMMAND validate ${BI}/case/unknown-choice.toml)
ttdyn_bad_input_test(case_zero_radius
  MATCH "zero-radius.toml:[0-9]+: line.segment.2.radius: value 0 out of range: expected > 0"
  COMMAND validate ${BI}/case/zero-radius.toml)
ttdyn_bad_input_test(case_zero_length_curve
  MATCH "zero-length-curve.toml:[0-9]+: line.segment.2.length: value 0 out of range: expected > 0"
  COMMAND validate ${BI}/case/zero-length-curve.toml)
ttdyn_bad_input_test(case_transition_to_transition
  MATCH "transition-to-transition.toml:[0-9]+: line.segment.3.kind: a transition needs a tangent or a circle on both sides"
  COMMAND validate ${BI}/case/transition-to-transition.toml)
ttdyn_bad_input_test(case_segments_unsorted
  MATCH "segments-unsorted.toml:[0-9]+: line.segment.2.start: segment 2 starts at 30 m, before segment 1 \\(at 130 m\\)"
  COMMAND validate ${BI}/case/segments-unsorted.toml)
ttdyn_bad_input_test(case_segments_overlap
  MATCH "segments-overlap.toml:[0-9]+: line.segment.2.start: segment 2 starts at 120 m and overlaps the previous one, which ends at 130 m"
  COMMAND validate ${BI}/case/segments-overlap.toml)
ttdyn_bad_input_test(case_segments_gap
  MATCH "segments-gap.toml:[0-9]+: line.segment.3.start: segment 3 starts at 415 m, leaving a gap after 410 m"
  COMMAND validate ${BI}/case/segments-gap.toml)
ttdyn_bad_input_test(case_unstable_dt_vehicle
  MATCH "unstable-dt-vehicle.toml:[0-9]+: run.dt: dt = 0.001 s is beyond the stability limit.*use dt <="
  COMMAND run ${BI}/case/unstable-dt-vehicle.toml --out @WORK@/out)
ttdyn_bad_input_test(case_variant_unknown_field
  MATCH "variant-unknown-field.toml:[0-9]+: variants.slow.speed: unknown key of a variant"
  COMMAND validate ${BI}/case/variant-unknown-field.toml@slow)
ttdyn_bad_input_test(case_golden_unknown_key
  MATCH "golden-unknown-key.toml:[0-9]+: golden.serie: unknown key of \\[golden\\] \\(expected series\\)"
  COMMAND validate ${BI}/case/golden-unknown-key.toml)
# The speed a new user tries first (issue 18): far beyond the track's critical speed.
ttdyn_bad_input_test(case_speed_beyond_critical
  MATCH "--set: run.speed_kmh: 5000 km/h is at or beyond the track's critical speed [0-9]+ km/h \\((vertical|lateral) bending waves.*use run.speed_kmh < [0-9]+"
  COMMAND run suites/cases/V1v-quick.toml --set run.speed_kmh=5000 --out @WORK@/out)

# --- parameter files (a copy of reference/data with one set replaced or edited) ----------------
ttdyn_bad_input_test(params_missing_key DATA
  OVERLAY "data/params/quarter-car-h0.toml|${BI}/params/missing-key/quarter-car-h0.toml"
  MATCH "data/params/quarter-car-h0.toml: quarter_car.gravity: missing key \\(required; the \\[quarter_car\\] table from line [0-9]+"
  COMMAND validate suites/cases/H0-quarter-car.toml)
ttdyn_bad_input_test(params_negative_mass DATA
  OVERLAY "data/params/quarter-car-h0.toml|${BI}/params/negative-mass/quarter-car-h0.toml"
  MATCH "data/params/quarter-car-h0.toml:[0-9]+: quarter_car.sprung_mass: value -5105 out of range: expected > 0"
  COMMAND run suites/cases/H0-quarter-car.toml --out @WORK@/out)
ttdyn_bad_input_test(params_negative_stiffness DATA
  OVERLAY "data/params/quarter-car-h0.toml|${BI}/params/negative-stiffness/quarter-car-h0.toml"
  MATCH "data/params/quarter-car-h0.toml:[0-9]+: quarter_car.suspension_stiffness: value -117060 out of range: expected > 0"
  COMMAND validate suites/cases/H0-quarter-car.toml)
ttdyn_bad_input_test(params_wrong_type DATA
  OVERLAY "data/params/quarter-car-h0.toml|${BI}/params/wrong-type/quarter-car-h0.toml"
  MATCH "data/params/quarter-car-h0.toml:[0-9]+: quarter_car.unsprung_mass: expected a number, got a string"
  COMMAND validate suites/cases/H0-quarter-car.toml)
ttdyn_bad_input_test(params_negative_track_stiffness DATA
  PATCH "data/params/ballast-track-chn60.toml|K_subgrade = 65e6|K_subgrade = -65e6"
  MATCH "data/params/ballast-track-chn60.toml:[0-9]+: track_structure.ballast.K_subgrade: value -65000000 out of range: expected > 0"
  COMMAND validate suites/cases/V1v-quick.toml)
ttdyn_bad_input_test(params_bump_stop_not_increasing DATA
  PATCH "data/params/crh380a.toml|force = [2.0e3, 5.0e3, 11.0e3|force = [2.0e3, 11.0e3, 5.0e3"
  MATCH "data/params/crh380a.toml:[0-9]+: vehicle.secondary.bump_stop.force: .*increas"
  COMMAND validate ${TAN})
ttdyn_bad_input_test(params_bump_stop_deflection_not_increasing DATA
  PATCH "data/params/crh380a.toml|total_deflection = [0.026, 0.032|total_deflection = [0.032, 0.026"
  MATCH "data/params/crh380a.toml:[0-9]+: vehicle.secondary.bump_stop.total_deflection: .*increas"
  COMMAND validate ${TAN})

# --- profiles (read by `ttdyn contact` and by every vehicle case) ------------------------------
foreach(kind too-few-points non-monotonic nan wrong-units self-intersecting)
  set(msg_too-few-points "9 profile points, at least 10 are needed")
  set(msg_non-monotonic "profile is not monotonic along its arc")
  set(msg_nan "(coordinate is not a finite number|not a number)")
  set(msg_wrong-units "header column 'y_out\\[in\\]': unknown unit 'in'")
  set(msg_self-intersecting "profile intersects itself: the segment ending here meets the segment from line [0-9]+")
  ttdyn_bad_input_test(profile_csv_${kind}
    MATCH "${kind}.csv:[0-9]+: ${msg_${kind}}"
    COMMAND contact --wheel ${BI}/profiles/${kind}.csv --rail ${GOOD_RAIL} --y -1:1:1 --csv)
endforeach()
ttdyn_bad_input_test(profile_prr_too_few_points MATCH "too-few-points.prr:[0-9]+: 9 profile points"
  COMMAND contact --wheel ${GOOD_WHEEL} --rail ${BI}/profiles/too-few-points.prr --y -1:1:1)
ttdyn_bad_input_test(profile_prr_non_monotonic MATCH "non-monotonic.prr:[0-9]+: profile is not monotonic"
  COMMAND contact --wheel ${GOOD_WHEEL} --rail ${BI}/profiles/non-monotonic.prr --y -1:1:1)
ttdyn_bad_input_test(profile_prw_nan MATCH "nan.prw:[0-9]+: (coordinate is not a finite number|expected 'y z)"
  COMMAND contact --wheel ${BI}/profiles/nan.prw --rail ${GOOD_RAIL} --y -1:1:1)
ttdyn_bad_input_test(profile_prw_wrong_units MATCH "wrong-units.prw:[0-9]+: units.len: unknown unit 'inch'"
  COMMAND contact --wheel ${BI}/profiles/wrong-units.prw --rail ${GOOD_RAIL} --y -1:1:1)
ttdyn_bad_input_test(profile_prr_self_intersecting MATCH "self-intersecting.prr:[0-9]+: profile intersects itself"
  COMMAND contact --wheel ${GOOD_WHEEL} --rail ${BI}/profiles/self-intersecting.prr --y -1:1:1)
# The same reader through a case: the contact set's rail profile replaced by a bad one.
ttdyn_bad_input_test(profile_in_case DATA
  OVERLAY "data/profiles/MBench_UIC60_v3.prr|${BI}/profiles/self-intersecting.prr"
  MATCH "data/profiles/MBench_UIC60_v3.prr:[0-9]+: profile intersects itself"
  COMMAND run ${TAN} --out @WORK@/out)

# --- measured irregularity CSV ------------------------------------------------------------------
ttdyn_bad_input_test(irregularity_missing_column
  MATCH "missing-column.csv:[0-9]+: right_lateral: missing column"
  COMMAND irregularity --from ${BI}/irregularity/missing-column.csv)
ttdyn_bad_input_test(irregularity_non_monotonic
  MATCH "non-monotonic.csv:[0-9]+: s\\[m\\]: distance 5.00 does not increase"
  COMMAND irregularity --from ${BI}/irregularity/non-monotonic.csv)
ttdyn_bad_input_test(irregularity_gap
  MATCH "gap.csv:[0-9]+: s\\[m\\]: gap of 5.25 m after s = 3.5 m"
  COMMAND irregularity --from ${BI}/irregularity/gap.csv)
ttdyn_bad_input_test(irregularity_empty_field
  MATCH "empty-field.csv:[0-9]+: right_vertical\\[mm\\]: '' is not a number"
  COMMAND irregularity --from ${BI}/irregularity/empty-field.csv)
ttdyn_bad_input_test(irregularity_nan
  MATCH "nan.csv:[0-9]+: left_vertical\\[mm\\]: value is not finite"
  COMMAND irregularity --from ${BI}/irregularity/nan.csv)
ttdyn_bad_input_test(irregularity_wrong_units
  MATCH "wrong-units.csv:[0-9]+: left_lateral\\[in\\]: unit 'in' not accepted"
  COMMAND irregularity --from ${BI}/irregularity/wrong-units.csv)
ttdyn_bad_input_test(irregularity_in_case
  MATCH "gap.csv:[0-9]+: s\\[m\\]: gap of"
  COMMAND run ${BI}/case/measured-gap.toml --out @WORK@/out)
ttdyn_bad_input_test(irregularity_missing_file
  MATCH "no-such-file.csv"
  COMMAND validate ${BI}/case/measured-missing-file.toml)

# --- golden folders (a broken copy of golden/H0-quarter-car) ------------------------------------
set(H0 suites/cases/H0-quarter-car.toml)
set(H0G golden/H0-quarter-car)
set(CHECK check ${H0} --golden @WORK@/golden --out @WORK@/reports)
ttdyn_bad_input_test(golden_missing_series GOLDEN H0-quarter-car REMOVE ${H0G}/series.csv
  MATCH "H0-quarter-car/series.csv: .*(open|exist)" COMMAND ${CHECK})
ttdyn_bad_input_test(golden_truncated_row GOLDEN H0-quarter-car TRUNCATE "${H0G}/series.csv|2000|partial"
  MATCH "H0-quarter-car/series.csv:2001: (expected 7 fields|column)" COMMAND ${CHECK})
ttdyn_bad_input_test(golden_truncated_rows GOLDEN H0-quarter-car TRUNCATE "${H0G}/series.csv|2000"
  MATCH "manifest.toml:[0-9]+: golden.series_rows: 3988 rows, but .*series.csv has 1999"
  COMMAND ${CHECK})
# The H0 manifest lists no override (every channel at its default): each test writes one as an inline
# array of tables in place of the first comment line, whose rest stays a comment.
set(H0M "${H0G}/manifest.toml|# Golden outputs of one verification case")
set(WZ "name = \"wheel.az\"")
# golden_override_test(<name> <override> <message>): `ttdyn check` on the H0 manifest with
# <override> as its first line refuses it with "manifest.toml:1: <message>".
function(golden_override_test name override message)
  ttdyn_bad_input_test(${name} GOLDEN H0-quarter-car PATCH "${H0M}|${override} #"
    MATCH "manifest.toml:1: ${message}" COMMAND ${CHECK})
endfunction()
golden_override_test(golden_manifest_missing_channel
  "channel = [{name = \"wheel.ax\", norm = \"rms-rel\", tolerance = 1e-5, reason = \"r\"}]"
  "channel\\[0\\].name: channel 'wheel.ax' is in the manifest but not in")
golden_override_test(golden_manifest_missing_metric
  "metric = [{name = \"body.z.peak\", rel = 1e-5, reason = \"r\"}]"
  "metric\\[0\\].name: metric 'body.z.peak' is in the manifest but not in")
golden_override_test(golden_tolerance_wrong_type
  "channel = [{${WZ}, norm = \"rms-rel\", tolerance = \"1e-06\", reason = \"r\"}]"
  "channel\\[0\\].tolerance: expected a number")
golden_override_test(golden_tolerance_not_positive
  "channel = [{${WZ}, norm = \"rms-rel\", tolerance = 0, reason = \"r\"}]"
  "channel\\[0\\].tolerance: must be > 0")
golden_override_test(golden_unknown_norm
  "channel = [{${WZ}, norm = \"rms-relative\", tolerance = 1e-5, reason = \"r\"}]"
  "channel\\[0\\].norm: unknown norm 'rms-relative'")
golden_override_test(golden_override_without_reason
  "channel = [{${WZ}, norm = \"rms-rel\", tolerance = 1e-5}]"
  "channel\\[0\\].reason: missing: a listed tolerance overrides the default")
ttdyn_bad_input_test(golden_update_refuses_override_without_reason GOLDEN H0-quarter-car
  PATCH "${H0M}|metric = [{name = \"body.z.amplitude\", rel = 1e-5}] #"
  MATCH "manifest.toml:1: metric\\[0\\].reason: missing"
  COMMAND golden update ${H0} --golden @WORK@/golden)
ttdyn_bad_input_test(golden_manifest_syntax GOLDEN H0-quarter-car
  PATCH "${H0G}/manifest.toml|series_rows = 3988|series_rows = 3988 3988"
  MATCH "manifest.toml:[0-9]+: TOML syntax error" COMMAND ${CHECK})

# --- command-line values ------------------------------------------------------------------------
ttdyn_bad_input_test(cli_negative_distance MATCH "--distance: must be a finite number > 0, got '-100'"
  COMMAND bench ${TAN} --distance -100)
# The contact command's mounting options are in mm, the mounting's ranges in m: the option is named.
ttdyn_bad_input_test(cli_contact_nominal_radius_out_of_range
  MATCH "--nominal-radius: value 0.1 out of range: expected >= 0.2 .*the option is in mm"
  COMMAND contact --wheel ${GOOD_WHEEL} --rail ${GOOD_RAIL} --y -1:1:1 --nominal-radius 100)
ttdyn_bad_input_test(cli_zero_time_step MATCH "--dt: must be a finite number > 0, got '0'"
  COMMAND receptance --dt 0)
ttdyn_bad_input_test(cli_cars_zero MATCH "--cars.*0"
  COMMAND bench ${TAN} --cars 0)
ttdyn_bad_input_test(cli_unknown_tier MATCH "--tier.*nightly"
  COMMAND check --tier nightly --golden @WORK@/golden --out @WORK@/reports)
ttdyn_bad_input_test(cli_unknown_method MATCH "--method.*wavelet"
  COMMAND sperling --in ${H0G}/series.csv --column body.az --direction vertical --method wavelet)
ttdyn_bad_input_test(cli_set_wrong_type MATCH "--set run.speed_kmh=fast: expected a number, got a string"
  COMMAND run ${H0} --set run.speed_kmh=fast --out @WORK@/out)
ttdyn_bad_input_test(cli_scale_not_a_number MATCH "--scale quarter_car.sprung_mass=x2: the factor is not a number"
  COMMAND run ${H0} --scale quarter_car.sprung_mass=x2 --out @WORK@/out)
ttdyn_bad_input_test(cli_set_no_value MATCH "'run.speed_kmh': expected key=value"
  COMMAND run ${H0} --set run.speed_kmh --out @WORK@/out)
