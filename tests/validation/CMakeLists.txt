# Validation: whole runs of the executable compared with theory or reference data. Each
# checker states its tolerance and why (see the docstring at the top of each check_*.py).
set(PY /usr/bin/python3)
set(V ${CMAKE_CURRENT_SOURCE_DIR})
set(IN ${PROJECT_SOURCE_DIR}/input)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/runs)

function(tsunagi_validation name ranks)
  add_test(NAME validation.${name} COMMAND ${PY} ${V}/run_case.py --ranks ${ranks} ${ARGN})
  set_tests_properties(validation.${name} PROPERTIES LABELS validation PROCESSORS ${ranks}
                       ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 900)
endfunction()

tsunagi_validation(hydrostatic_2d 2 --scene ${IN}/hydrostatic_2d.yaml --out ${OUT}/hydrostatic_2d
  -- ${V}/check_hydrostatic.py {out} --depth 0.3 --probes p_bottom:0.05,p_mid:0.15)
tsunagi_validation(dam_break_2d 2 --scene ${IN}/dam_break_2d.yaml --out ${OUT}/dam_break_2d
  -- ${V}/check_dam_break.py {out})
tsunagi_validation(rigid_translation 1 --scene ${IN}/rigid_translation.yaml --out ${OUT}/rigid_translation
  -- ${V}/check_rigid.py translation {out})
tsunagi_validation(rigid_rotation 2 --scene ${IN}/rigid_rotation.yaml --out ${OUT}/rigid_rotation
  -- ${V}/check_rigid.py rotation {out})
foreach(rho 200 600 800)
  tsunagi_validation(floating_2d_eq15_rho${rho} 1 --scene ${IN}/floating_body_2d.yaml --out ${OUT}/floating_2d_eq15_${rho}
    --set bodies.0.density=${rho} -- ${V}/check_floating.py {out})
endforeach()
tsunagi_validation(floating_2d_eq14_rho600 1 --scene ${IN}/floating_body_2d.yaml --out ${OUT}/floating_2d_eq14_600
  --set bodies.0.density=600 --set mps.coupling=velocity -- ${V}/check_floating.py {out} --tolerance 0.03)  # paper: eq. 14 about 3 %

# The post-processing scripts: plot_bodies/probes/diagnostics on two tiny runs (a floating body
# and a hydrostatic tank, 0.05 s at l0 = 0.02 m), each PNG must be written and non-empty.
set(S ${PROJECT_SOURCE_DIR}/scripts)
set(PLOTS ${OUT}/plot_scripts)
add_test(NAME validation.plot_scripts COMMAND sh -c "set -e
rm -rf ${PLOTS}
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/floating_body_2d.yaml --out ${PLOTS}/floating --set spacing=0.02 --set time.end=0.05
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/hydrostatic_2d.yaml --out ${PLOTS}/hydrostatic --set spacing=0.02 --set time.end=0.05
${PY} ${S}/plot_bodies.py ${PLOTS}/floating ${PLOTS}/hydrostatic -o ${PLOTS}/bodies.png
${PY} ${S}/plot_probes.py ${PLOTS}/hydrostatic ${PLOTS}/floating -o ${PLOTS}/probes.png
${PY} ${S}/plot_diagnostics.py ${PLOTS}/floating ${PLOTS}/hydrostatic -o ${PLOTS}/diagnostics.png
test -s ${PLOTS}/bodies.png && echo 'PASS bodies.png written' || { echo 'FAIL bodies.png missing or empty'; exit 1; }
test -s ${PLOTS}/probes.png && echo 'PASS probes.png written' || { echo 'FAIL probes.png missing or empty'; exit 1; }
test -s ${PLOTS}/diagnostics.png && echo 'PASS diagnostics.png written' || { echo 'FAIL diagnostics.png missing or empty'; exit 1; }")
set_tests_properties(validation.plot_scripts PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# scripts/validate on synthetic numbers (no solver runs): tables, plots, fits, markdown.
add_test(NAME validation.validate_quick_selftest COMMAND ${PY} ${S}/validate --selftest)
set_tests_properties(validation.validate_quick_selftest PROPERTIES LABELS validation ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                     TIMEOUT 120)

# Checkpoint/restart (bit-identical continuation), SIGTERM on one rank, restart on another
# rank count, refused checkpoints: the script runs tsunagi itself.
add_test(NAME validation.checkpoint_restart COMMAND ${PY} ${V}/check_restart.py ${OUT}/restart)
set_tests_properties(validation.checkpoint_restart PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 900)
