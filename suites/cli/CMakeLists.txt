# Command-line tests: the built `ttdyn` program on good and bad input, its exit codes and the
# messages that name the file, line and key (issue 2 §The ttdyn command). Label `unit`.
set(TTDYN_EXE $<TARGET_FILE:ttdyn>)
set(CLI_DIR "${TTDYN_SOURCE_ROOT}/suites/cli")

# ttdyn_cli_test(<name> EXIT <code> [MATCH <regex>] [OUT_DIR <dir> [FILE_MATCH <file> <regex>]...
#                [MIN_ROWS <file> <n>]] COMMAND <args...>)
# OUT_DIR (relative to the build tree's cli-out/) is emptied before the run; FILE_MATCH checks a
# file in it against a regex, MIN_ROWS that a CSV file there has at least n data rows.
function(ttdyn_cli_test name)
  cmake_parse_arguments(T "" "EXIT;MATCH;OUT_DIR" "COMMAND;FILE_MATCH;MIN_ROWS" ${ARGN})
  set(out_dir "")
  if(T_OUT_DIR)
    set(out_dir "${CMAKE_BINARY_DIR}/cli-out/${T_OUT_DIR}")
    list(TRANSFORM T_COMMAND REPLACE "@OUT_DIR@" "${out_dir}")
  endif()
  add_test(NAME cli.${name}
           COMMAND "${CMAKE_COMMAND}" -DEXE=${TTDYN_EXE} "-DARGS=${T_COMMAND}"
                   -DEXPECT_EXIT=${T_EXIT} "-DMATCH=${T_MATCH}" "-DOUT_DIR=${out_dir}"
                   "-DFILE_MATCH=${T_FILE_MATCH}" "-DMIN_ROWS=${T_MIN_ROWS}"
                   -P "${CLI_DIR}/run_cli.cmake"
           WORKING_DIRECTORY "${TTDYN_SOURCE_ROOT}")
  set_tests_properties(cli.${name} PROPERTIES LABELS unit)
endfunction()

set(H0 suites/cases/H0-quarter-car.toml)
set(BAD suites/cli/bad-cases)

ttdyn_cli_test(help EXIT 0 MATCH "validate" COMMAND --help)
ttdyn_cli_test(unknown_subcommand EXIT 2 COMMAND no-such-command)
ttdyn_cli_test(validate_good EXIT 0 MATCH "H0-quarter-car.toml: ok" COMMAND validate ${H0})
ttdyn_cli_test(validate_unknown_key EXIT 2 MATCH "unknown-key.toml:[0-9]+: output.rate_hzz: unknown key"
               COMMAND validate ${BAD}/unknown-key.toml)
ttdyn_cli_test(validate_wrong_type EXIT 2 MATCH "wrong-type.toml:[0-9]+: run.duration: expected a number"
               COMMAND validate ${BAD}/wrong-type.toml)
ttdyn_cli_test(validate_out_of_range EXIT 2 MATCH "out-of-range.toml:[0-9]+: run.dt: value -0.0001 out of range"
               COMMAND validate ${BAD}/out-of-range.toml)
ttdyn_cli_test(validate_duplicate_key EXIT 2 MATCH "duplicate-key.toml.*duration"
               COMMAND validate ${BAD}/duplicate-key.toml)
ttdyn_cli_test(validate_unstable_dt EXIT 2 MATCH "run.dt: .*stability limit.*use dt <="
               COMMAND validate ${BAD}/unstable-dt.toml)
# The modal-exact scheme's time-step guard (docs/model.md §8): the Δt of its accuracy gate is
# accepted; a larger one is refused naming what bounds it (the wheels' loads on the highest lateral
# shear branch); an unknown scheme is refused naming the key.
set(MODAL_EXACT suites/cli/modal-exact/V1v-modal-exact.toml)
ttdyn_cli_test(modal_exact_accepts_its_dt EXIT 0 MATCH "V1v-modal-exact.toml: ok"
               COMMAND validate ${MODAL_EXACT})
ttdyn_cli_test(modal_exact_refuses_a_larger_dt EXIT 2
               MATCH "run.dt: dt = 5e-05 s is beyond the stability limit of the modal-exact scheme.*rail lateral shear branch, k = 250.*use dt <= 3.411e-05 s"
               COMMAND run ${MODAL_EXACT} --set run.dt=5e-5 --out /dev/null/never-written)
ttdyn_cli_test(modal_exact_unknown_scheme EXIT 2 MATCH "run.scheme: 'rk4' is not one of: zhai \\| modal-exact"
               COMMAND run ${MODAL_EXACT} --set run.scheme=rk4 --out /dev/null/never-written)
# The same guard on the accuracy gate's random-track and low-speed curve cases
# (suites/integration/modal_exact/cases/, stepped by the modal-exact scheme at their chosen Δt): on
# the random track at 350 km/h the highest lateral shear branch bounds Δt as on V1; at 120 km/h in the
# curve the lateral creep damping of a wheel on the rail head (the contact on the rail) does.
set(GATE_CASES suites/integration/modal_exact/cases)
ttdyn_cli_test(modal_exact_gate_random_accepts_its_dt EXIT 0 MATCH "gate-random-vtm.toml: ok"
               COMMAND validate ${GATE_CASES}/gate-random-vtm.toml)
ttdyn_cli_test(modal_exact_gate_random_refuses_a_larger_dt EXIT 2
               MATCH "run.dt: dt = 3.6e-05 s is beyond the stability limit of the modal-exact scheme.*rail lateral shear branch, k = 250.*use dt <= 3.411e-05 s"
               COMMAND run ${GATE_CASES}/gate-random-vtm.toml --set run.dt=3.6e-5 --out /dev/null/never-written)
ttdyn_cli_test(modal_exact_gate_curve_accepts_its_dt EXIT 0 MATCH "gate-curve-vtm.toml: ok"
               COMMAND validate ${GATE_CASES}/gate-curve-vtm.toml)
ttdyn_cli_test(modal_exact_gate_curve_refuses_a_larger_dt EXIT 2
               MATCH "run.dt: dt = 3.2e-05 s is beyond the stability limit of the modal-exact scheme.*contact on the rail: car1 ws[1-4] [LR]: lateral creep damping.*use dt <= 2.998e-05 s"
               COMMAND run ${GATE_CASES}/gate-curve-vtm.toml --set run.dt=3.2e-5 --out /dev/null/never-written)
ttdyn_cli_test(validate_missing_set EXIT 2 MATCH "parameter_sets.quarter_car.*no-such-set.*not found"
               COMMAND validate ${BAD}/missing-parameter-set.toml)
ttdyn_cli_test(validate_bad_variant EXIT 2 MATCH "bad-variant.toml:[0-9]+: variants.typo.set: variant 'typo': --set run.speed_kmhh: unknown key"
               COMMAND validate ${BAD}/bad-variant.toml)
ttdyn_cli_test(validate_unknown_variant EXIT 2 MATCH "V1v-quick.toml: no variant 'nope' \\(declared: equivalent, versine, versine-equivalent\\)"
               COMMAND validate suites/cases/V1v-quick.toml@nope)
ttdyn_cli_test(params_variant EXIT 0 MATCH "track.model = \"equivalent\" +# suites/cases/V1v-quick.toml:[0-9]+"
               COMMAND params suites/cases/V1v-quick.toml@equivalent)
ttdyn_cli_test(validate_missing_file EXIT 2 MATCH "no-such-case.toml: no such case file"
               COMMAND validate suites/cases/no-such-case.toml)
ttdyn_cli_test(params_json EXIT 0
               MATCH "\"key\": \"quarter_car.sprung_mass\", \"value\": 5105, \"file\": \"[^\"]*reference/data/params/quarter-car-h0.toml\""
               COMMAND params ${H0} --json)
# A key of a declared set (model/vehicle/vehicle_parameter_fields.hpp) with its unit, description and
# range, in the text and in the JSON.
ttdyn_cli_test(params_unit EXIT 0
               MATCH "vehicle.carbody.mass = 40840 \\[kg\\] +# car body mass \\(> 0\\). [^\n]*data/params/crh380a.toml:[0-9]+"
               COMMAND params suites/cases/V1v-quick.toml)
ttdyn_cli_test(params_json_unit EXIT 0
               MATCH "\"key\": \"vehicle.carbody.mass\", [^\n]*\"unit\": \"kg\", \"description\": \"car body mass\", \"range\": \"> 0\""
               COMMAND params suites/cases/V1v-quick.toml --json)
ttdyn_cli_test(run_unknown_set_key EXIT 2 MATCH "--set run.nope: unknown key"
               COMMAND run ${H0} --out reports/out/cli-test --set run.nope=1)
ttdyn_cli_test(hertz_json EXIT 0 MATCH "\"a_m\": 0.00667644"
               COMMAND hertz --load 80000 --wheel-rolling-radius 0.46 --wheel-transverse-radius inf
                       --rail-transverse-radius 0.3 --E 2.1e11 --nu 0.28 --json)
# docs/model.md §7.1 sanity anchor of the benchmark set-up: centred contact near ±753 mm, 0.024 rad, 459.9 mm.
ttdyn_cli_test(contact_anchor EXIT 0 MATCH "\n0,0,0,[0-9.]+,-753\\.2[0-9]*,0\\.024[0-9]*,459\\.9[0-9]*,753\\.2"
               COMMAND contact --wheel reference/data/profiles/MBench_S1002_v3.prw
                       --rail reference/data/profiles/MBench_UIC60_v3.prr --y -1:1:1 --csv)
# Run-away (issue 15 item 7): a time step beyond the stability limit with the guard set to warn
# grows from round-off until the run-away guard stops it: exit 3, the message names the time, car,
# wheelset or body and degree of freedom; the folder keeps the rows recorded up to then, and
# run.toml says complete = false with the reason.
ttdyn_cli_test(run_runaway EXIT 3
               MATCH "run-away: .*dt-beyond-limit.toml: run-away at t = [0-9.e-]+ s: car1 (body|bogie[12]|ws[1-4]) (x|y|z|roll|pitch|spin|yaw): "
               OUT_DIR runaway
               FILE_MATCH run.toml "complete = false\nstopped = \"run-away at t = [0-9.e-]+ s: car1 "
               MIN_ROWS series.csv 5
               COMMAND run suites/cli/runaway/dt-beyond-limit.toml --out @OUT_DIR@)
# The time-step guard with the contact on the rail (issue 15 item 4, docs/model.md §8): at 40 km/h
# the lateral creep damping f22/v on the rail head's few-kg point bounds Δt below the track's own
# shear-branch limit (2.33e-5 s); 1.3e-5 s is just above the guard (1.254e-5 s) and is refused,
# naming the wheel and the term. With the Hertz normal model, with which the limit was measured by
# bisection (V1l-quick itself uses Kik–Piotrowski, whose larger static patch gives a 6 % larger f22 and
# a guard of 1.185e-5 s).
ttdyn_cli_test(run_dt_beyond_contact_guard EXIT 2
               MATCH "run.dt: dt = 1.3e-05 s is beyond the stability limit of the explicit Zhai method \\(contact on the rail: car1 ws[1-4] [LR]: lateral creep damping [0-9.e+]+ N.+ at the rail head .*use dt <= 1.25[0-9]*e-05 s"
               OUT_DIR contact-guard
               COMMAND run suites/cases/V1l-quick.toml --set run.speed_kmh=40 run.dt=1.3e-5
                           contact.material.normal_model=hertz --out @OUT_DIR@)
# A bounded range says what it rests on (issue 18: every numeric key has a range with a why).
ttdyn_cli_test(range_gives_its_reason EXIT 2
               MATCH "contact.material.friction: value 3 out of range: expected <= 2 \\(measured wheel–rail adhesion 0.05–0.6"
               OUT_DIR range-reason
               COMMAND run suites/cases/VTM-rigid-tangent-quick.toml --set contact.material.friction=3
                       --out @OUT_DIR@)
# Ride quantities of a recorded series (issue 16): V2-quick's golden holds cars 1, 4 and 8.
ttdyn_cli_test(ride_of_a_series EXIT 0
               MATCH "car +P_lat.*\n +1 +[0-9.e+-]+ +[0-9.e+-]+ +[0-9.]+ +[0-9.]+\n +4 .*\n +8 "
               COMMAND ride --in golden/V2-quick/series.csv --from 1.0 --segment 1 --sperling-window 1)
ttdyn_cli_test(ride_without_floor_channels EXIT 2
               MATCH "H0-quarter-car/series.csv: ride quantities: the series holds no car<N>.body.floor"
               COMMAND ride --in golden/H0-quarter-car/series.csv)
ttdyn_cli_test(ride_record_too_short EXIT 2
               MATCH "V2-quick/series.csv: ride quantities: car1.body.floor1.ay: [0-9]+ samples after 1.5 s"
               COMMAND ride --in golden/V2-quick/series.csv)
# The inter-car sensitivity study (issue 16): a ×1 run must equal the baseline bit for bit (ratio
# 1.0000 for every car), also when the two run at once (--jobs 2); the ×2 run is written beside it,
# and the report's table reads the CSV.
ttdyn_cli_test(sensitivity_three_cars EXIT 0
               MATCH "sensitivity: 3 runs of three-cars-lateral"
               OUT_DIR sensitivity
               FILE_MATCH ride_sensitivity.csv "\"intercar.diaphragm.translational_stiffness ×1\",intercar.diaphragm.translational_stiffness,1,1,[^,]+,[^,]+,[^,]+,[^,]+,1.0000,1.0000,\n[^\n]+×1[^\n]+,2,[^,]+,[^,]+,[^,]+,[^,]+,1.0000,1.0000,\n[^\n]+×1[^\n]+,3,[^,]+,[^,]+,[^,]+,[^,]+,1.0000,1.0000,\n"
                          ride_sensitivity.md "\\| car 3 P_lat"
               COMMAND sensitivity suites/cli/sensitivity/three-cars-lateral.toml
                       --params suites/cli/sensitivity/one-parameter.toml --factors 1,2 --from 0.2
                       --segment 1 --sperling-window 1 --jobs 2 --out @OUT_DIR@)
ttdyn_cli_test(sensitivity_unknown_key EXIT 2
               MATCH "intercar\\.diaphragm\\.no_such_key"
               OUT_DIR sensitivity-unknown-key
               COMMAND sensitivity suites/cli/sensitivity/three-cars-lateral.toml
                       --params suites/cli/sensitivity/unknown-key.toml --out @OUT_DIR@)
# The train's modes (issue 16): the lone car's bounce is listed with its frequency and damping.
ttdyn_cli_test(modes_vehicle EXIT 0
               MATCH "car1 body z +1\\.00 +1\\.000"
               COMMAND modes suites/cases/VTM-rigid-tangent-quick.toml --vehicle --max-hz 3)
ttdyn_cli_test(modes_vehicle_without_case EXIT 2 MATCH "modes --vehicle: give the case file"
               COMMAND modes --vehicle)
ttdyn_cli_test(run_complete_marks_complete EXIT 0 OUT_DIR quarter-car
               FILE_MATCH run.toml "complete = true\n"
               COMMAND run ${H0} --out @OUT_DIR@)
include(${CLI_DIR}/hostile_strings.cmake)
include(${CLI_DIR}/bad_input_matrix.cmake)
include(${CLI_DIR}/faults.cmake)
include(${CLI_DIR}/gate_audit.cmake)
include(${CLI_DIR}/check_junit.cmake)
include(${CLI_DIR}/sweep_commands.cmake)
include(${CLI_DIR}/golden_from_runs.cmake)
include(${CLI_DIR}/cluster.cmake)
include(${CLI_DIR}/report_page.cmake)
