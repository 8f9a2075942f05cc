# Stability suite (label "stability"): stiff and extreme cases, input/stability/*.yaml. Each run
# must either complete with its invariants kept (mass, bounded energy, no NaN, the case's body
# checks) or stop cleanly (exit code 5, a named reason, the last good output kept); every check
# and bound is stated in check_stability.py's docstring. A case that shows a known defect the
# solver does not catch is "pending" (--pending KEYS:NOTE): ctest reports it as skipped while
# the defect is there and fails once it is gone. docs/stability.md is written from these runs
# by report.py (it reads ${OUT}; run `ctest -L stability` first).
# Plus two tests of the run's own error record (check_diagnostics.py).
set(PY /usr/bin/python3)
set(ST ${CMAKE_CURRENT_SOURCE_DIR})
set(V ${PROJECT_SOURCE_DIR}/tests/validation)
set(IN ${PROJECT_SOURCE_DIR}/input)
set(SC ${IN}/stability)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/runs)

# tsunagi_stability_run(NAME RANKS EXIT_CODE SCENE "SETS" CHECKER ARGS...): runs SCENE with
# run_case.py (which requires the exit code), keeps its stdout+stderr in ${OUT}/NAME.log (the
# checker reads the breakdown message there), then the checker, whose report goes to
# ${OUT}/NAME.check too: report.py reads both.
function(tsunagi_stability_run name ranks code scene sets checker)
  string(REPLACE ";" " " args "${ARGN}")
  add_test(NAME stability.${name} COMMAND sh -c "mkdir -p ${OUT} && rm -f ${OUT}/${name}.check
${PY} ${V}/run_case.py --ranks ${ranks} --scene ${scene} --out ${OUT}/${name} --expect-exit ${code} ${sets} >${OUT}/${name}.log 2>&1
rc=$?
cat ${OUT}/${name}.log
[ $rc -eq 0 ] || exit 1
${PY} ${ST}/${checker} ${args} >${OUT}/${name}.check 2>&1
rc=$?
cat ${OUT}/${name}.check
exit $rc")
  set_tests_properties(stability.${name} PROPERTIES LABELS stability PROCESSORS ${ranks}
                       ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()

# tsunagi_stability(NAME RANKS EXIT_CODE CHECKER_ARGS...): input/stability/NAME.yaml, checked by
# check_stability.py.
function(tsunagi_stability name ranks code)
  tsunagi_stability_run(${name} ${ranks} ${code} ${SC}/${name}.yaml "" check_stability.py
                        ${OUT}/${name} --log ${OUT}/${name}.log ${ARGN})
endfunction()

tsunagi_stability(light_body 1 0 --expect completed --body-checks light:floats light:inside=0,0.4,0)
tsunagi_stability(heavy_body 2 0 --expect completed --body-checks steel:floor_rest=0 steel:inside=0,0.4,0)
tsunagi_stability(submerged_bodies 1 0 --expect completed --body-checks riser:rises sinker:sinks sinker:floor_rest=0)
# The closed box and the Courant-1 dam break complete under the default numerics; the paper's
# plain MPS breaks down in both (docs/stability.md, defects 1 and 2), which keeps the clean
# breakdown (exit 5, message, last good output) under test.
# The closed box runs its first second here (its 5 s, on 2 ranks, are
# validation.closed_box_hydrostatic).
tsunagi_stability_run(closed_box 1 0 ${SC}/closed_box.yaml "--set time.end=1" check_stability.py
                      ${OUT}/closed_box --log ${OUT}/closed_box.log --expect completed)
tsunagi_stability_run(closed_box_paper 1 5 ${SC}/closed_box.yaml "--set mps.scheme=paper --set time.end=2" check_stability.py
                      ${OUT}/closed_box_paper --log ${OUT}/closed_box_paper.log --expect breakdown --reason velocity_blowup)
# The run-up throws a few splash particles over the far wall; they leave the domain and are
# counted (legitimately), at most 5 of 4000.
tsunagi_stability(violent_dam_break 2 0 --expect completed --allow-removed 5)
# Splash particles are thrown over the side walls and leave the domain (legitimately); spray
# no longer passes between wall particles (fluid-wall collision distance 0.75 l0).
tsunagi_stability(box_drop 1 0 --expect completed --allow-removed 10 --body-checks box:above=0 box:resurfaces)
tsunagi_stability(courant_limit 1 0 --expect completed)
tsunagi_stability_run(courant_limit_paper 1 5 ${SC}/courant_limit.yaml "--set mps.scheme=paper" check_stability.py
                      ${OUT}/courant_limit_paper --log ${OUT}/courant_limit_paper.log --expect breakdown --reason velocity_blowup)
# At l0 = 0.01 m the acceleration limit, not C = 1, sets courant_limit's steps; at 4 mm the Courant
# limit does, and 0.4 is the largest C the default numerics complete at every spacing measured
# (at 0.5 this run completes or breaks down with the solver's rounding: docs/stability.md,
# "Large Courant numbers"). The run-up throws some 20 of 1,250 particles over the far wall, as
# at 0.2 and 0.3: splash, legitimately removed.
tsunagi_stability_run(courant_limit_fine 1 0 ${SC}/courant_limit.yaml "--set spacing=0.004 --set time.courant=0.4 --set output.diagnostics_every_step=true"
                      check_stability.py ${OUT}/courant_limit_fine --log ${OUT}/courant_limit_fine.log --expect completed
                      --courant 0.4 --allow-removed 25)
tsunagi_stability(dt_beyond_limit 1 0 --expect completed --courant 0.2)
# Fixed by the acceleration limit dt <= 0.1 sqrt(l0 / g) (docs/numerics.md, time step).
tsunagi_stability(dt_beyond_limit_still 1 0 --expect completed --courant 0.2)
tsunagi_stability(spray 1 0 --expect completed)
tsunagi_stability(body_at_wall 1 0 --expect completed --body-checks box:floats box:inside=0,0.4,0)

# The run's own error record: diagnostics.csv columns and values, summary.json's block.
tsunagi_stability_run(diagnostics_hydrostatic_2d 2 0 ${IN}/hydrostatic_2d.yaml "--set time.end=0.5"
  check_diagnostics.py hydrostatic ${OUT}/diagnostics_hydrostatic_2d --depth 0.3 --dt-max 1e-3)
tsunagi_stability_run(diagnostics_dam_break_2d 2 0 ${IN}/dam_break_2d.yaml "--set time.end=0.2"
  check_diagnostics.py dam_break ${OUT}/diagnostics_dam_break_2d --until 0.2 --dt-max 5e-4)
