# The gate audit (`ttdyn audit gate`, issue 18) on a cheap subset, so the audit cannot regress: the
# quarter-car case H0 (0.01 s a run) must catch three real parameters at +1 % and −1 %, must report
# the deliberately inert one (zero in H0: ×1.01 leaves it 0) as ESCAPED — hence exit 1 — and must
# repeat bit for bit. Included from suites/cli/CMakeLists.txt (label unit: it runs in about a second).
set(GATE_SUBSET suites/cli/gate-audit-subset.toml)

# Appends to the list `out` the FILE_MATCH arguments that require the audit's table to show `key`
# caught by `case` at +1 % and at −1 %.
function(gate_caught_both out key case)
  set(args ${${out}})
  foreach(sign "\\+" "-")
    list(APPEND args FILE_MATCH audit/gate-audit.md "`${key}` \\| ${sign}1 % \\| ${case} \\|")
  endforeach()
  set(${out} ${args} PARENT_SCOPE)
endfunction()

set(subset_caught "")
foreach(key sprung_mass suspension_stiffness unsprung_mass)
  gate_caught_both(subset_caught quarter_car.${key} H0-quarter-car)
endforeach()
ttdyn_cli_test(audit_gate_subset EXIT 1 MATCH "Kill rate: 6 of 8 perturbations caught"
               OUT_DIR audit-gate
               ${subset_caught}
               FILE_MATCH audit/gate-audit.md "`quarter_car.contact_damping` \\| \\+1 % \\| \\*\\*ESCAPED\\*\\* \\| 1 \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.contact_damping` \\| -1 % \\| \\*\\*ESCAPED\\*\\* \\| 1 \\|"
               FILE_MATCH audit/gate-audit.md "H0-quarter-car second run: identical"
               FILE_MATCH audit/gate-audit.json "\"caught\": 6, \"perturbation_count\": 8"
               COMMAND audit gate --case H0-quarter-car --params ${GATE_SUBSET} --out @OUT_DIR@)
# Without the inert key every perturbation is caught: exit 0 (the audit's passing verdict).
ttdyn_cli_test(audit_gate_all_caught EXIT 0 MATCH "Kill rate: 2 of 2 perturbations caught \\(100.0 %\\)"
               OUT_DIR audit-gate-one
               COMMAND audit gate --case H0-quarter-car --params suites/cli/gate-audit-one.toml
                       --out @OUT_DIR@)
# A declared key that is not a number is bad input, found before any perturbed run.
ttdyn_cli_test(audit_gate_non_numeric EXIT 2 MATCH "irregularity.kind"
               OUT_DIR audit-gate-bad
               COMMAND audit gate --case H0-quarter-car --params suites/cli/gate-audit-non-numeric.toml
                       --out @OUT_DIR@)
# Without the repeats (--no-determinism, a partial audit: exit 1) a case that holds none of the keys
# is probed for its cost but never run: the audit runs only what a repeat or a perturbation needs
# (the regex has "." for the "; " of the text: a ";" would split the CMake list).
ttdyn_cli_test(audit_gate_lazy EXIT 1 MATCH "SKIPPED \\(--no-determinism\\)"
               OUT_DIR audit-gate-lazy
               FILE_MATCH audit/gate-audit.md "- VTM-rigid-tangent-quick \\(estimated [0-9.]+ s. not run: no repeat or perturbation needed it\\)"
               FILE_MATCH audit/gate-audit.md "`quarter_car.suspension_stiffness` \\| \\+1 % \\| H0-quarter-car \\|"
               COMMAND audit gate --case H0-quarter-car --case VTM-rigid-tangent-quick
                       --params suites/cli/gate-audit-one.toml --no-determinism --out @OUT_DIR@)
# A vehicle case: its repeat is the run with run.threads=2, which must not change a bit; car-body
# mass ±1 % must be caught. Probe, run as written, repeat and two perturbed runs of
# VTM-rigid-tangent-quick (≈ 5 s each): label quick.
set(vehicle_caught "")
gate_caught_both(vehicle_caught vehicle.carbody.mass VTM-rigid-tangent-quick)
ttdyn_cli_test(audit_gate_vehicle EXIT 0 MATCH "run.threads=2: identical"
               OUT_DIR audit-gate-vehicle
               ${vehicle_caught}
               FILE_MATCH audit/gate-audit.md "VTM-rigid-tangent-quick run.threads=2: identical"
               COMMAND audit gate --case VTM-rigid-tangent-quick
                       --params suites/cli/gate-audit-vehicle.toml --out @OUT_DIR@)
set_tests_properties(cli.audit_gate_vehicle PROPERTIES LABELS quick)
# The inter-car parameters of the declared list (damper, diaphragm translational and rotational)
# must each be caught at +1 % and −1 % by the cheap three-car case, and the train (both threaded
# loops) must repeat bit for bit with run.threads=2: the kill rate of the train family cannot
# regress unseen. Nine runs of ≈ 3 s: label quick.
set(intercar_caught "")
foreach(key damper.damping_low diaphragm.translational_stiffness diaphragm.rotational_stiffness)
  gate_caught_both(intercar_caught intercar.${key} TTM-rigid-intercar-quick)
endforeach()
ttdyn_cli_test(audit_gate_intercar EXIT 0 MATCH "Kill rate: 6 of 6 perturbations caught \\(100.0 %\\)"
               OUT_DIR audit-gate-intercar
               ${intercar_caught}
               FILE_MATCH audit/gate-audit.md "TTM-rigid-intercar-quick run.threads=2: identical \\(for [^)]*formation=train"
               COMMAND audit gate --case TTM-rigid-intercar-quick
                       --params suites/cli/gate-audit-intercar.toml --out @OUT_DIR@)
set_tests_properties(cli.audit_gate_intercar PROPERTIES LABELS quick)
