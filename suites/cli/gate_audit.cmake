# The gate audit (`ttdyn audit gate`, issue 18) on a cheap subset, so the audit cannot regress: the
# quarter-car case H0 (0.01 s a run) must catch three real parameters at +1 % and −1 %, must report
# the deliberately inert one (zero in H0: ×1.01 leaves it 0) as ESCAPED — hence exit 1 — and must
# repeat bit for bit. Included from suites/cli/CMakeLists.txt (label unit: it runs in about a second).
set(GATE_SUBSET suites/cli/gate-audit-subset.toml)
ttdyn_cli_test(audit_gate_subset EXIT 1 MATCH "Kill rate: 6 of 8 perturbations caught"
               OUT_DIR audit-gate
               FILE_MATCH audit/gate-audit.md "`quarter_car.sprung_mass` \\| \\+1 % \\| H0-quarter-car \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.sprung_mass` \\| -1 % \\| H0-quarter-car \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.suspension_stiffness` \\| \\+1 % \\| H0-quarter-car \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.suspension_stiffness` \\| -1 % \\| H0-quarter-car \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.unsprung_mass` \\| \\+1 % \\| H0-quarter-car \\|"
               FILE_MATCH audit/gate-audit.md "`quarter_car.unsprung_mass` \\| -1 % \\| H0-quarter-car \\|"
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
# A vehicle case: its car loop also runs with run.threads=2, which must not change a bit; car-body
# mass ±1 % must be caught. Five runs of VTM-rigid-tangent-quick (≈ 10 s each): label quick.
ttdyn_cli_test(audit_gate_vehicle EXIT 0 MATCH "run.threads=2: identical"
               OUT_DIR audit-gate-vehicle
               FILE_MATCH audit/gate-audit.md "`vehicle.carbody.mass` \\| \\+1 % \\| VTM-rigid-tangent-quick \\|"
               FILE_MATCH audit/gate-audit.md "`vehicle.carbody.mass` \\| -1 % \\| VTM-rigid-tangent-quick \\|"
               FILE_MATCH audit/gate-audit.md "VTM-rigid-tangent-quick second run: identical"
               COMMAND audit gate --case VTM-rigid-tangent-quick
                       --params suites/cli/gate-audit-vehicle.toml --out @OUT_DIR@)
set_tests_properties(cli.audit_gate_vehicle PROPERTIES LABELS quick)
