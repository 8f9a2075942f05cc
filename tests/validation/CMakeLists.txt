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
