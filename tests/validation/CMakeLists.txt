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

# The hydrostatic tanks (2D here, 3D below) at dt_max = 2e-3 s, twice their scenes' step, to halve
# CI time; measured +0.28 / +0.14 % (2D) and +0.19 / +0.18 % (3D) against the checker's 3 %
# (under mps.scheme: paper +1.30 / +1.69 % and -2.08 / -2.24 %).
tsunagi_validation(hydrostatic_2d 2 --scene ${IN}/hydrostatic_2d.yaml --out ${OUT}/hydrostatic_2d
  --set time.dt_max=2e-3 -- ${V}/check_hydrostatic.py {out} --depth 0.3 --probes p_bottom:0.05,p_mid:0.15)
# Still water keeps its volume (issue #31): 10 s in the hydrostatic tank narrowed to 0.2 m (a third
# of the CI time of the 0.4 m tank, 40 s on 2 cores), dt_max = 2e-3 s; the top layer's level over
# the last 2 s and twice the centre of mass's change within 0.1 l0 of the start. Measured +0.055 and
# -0.022 l0 (single outputs up to 0.19 l0: surface noise); the 0.4 m scene at 1e-3 s, 10 s:
# -0.024 and -0.036 l0 over its last second.
tsunagi_validation(still_level_2d 2 --scene ${IN}/hydrostatic_2d.yaml --out ${OUT}/still_level_2d
  --set "geometry.0.max=[0.2, 0.4]" --set "geometry.1.max=[0.2, 0.3]" --set "probes.0.position=[0.1, 0.05]"
  --set "probes.1.position=[0.1, 0.15]" --set probes.2.x=0.1 --set time.dt_max=2e-3 --set time.end=10
  --set time.output_interval=0.2 -- ${V}/check_still_level.py {out} --window 2)
# Still water next to vertical walls (issue #31 item 2): the 0.2 m tank with 0.4 m of water, 2 s,
# outputs every 0.05 s; over 1-2 s the largest speed within 3 l0 of a side wall and the RMS speed
# against 12 % and 2 % of sqrt(g H) (check_still_walls.py says why). The issue's 0.5 % is not
# reached: measured 8.5 % next to the walls and 1.2 % RMS (with periodic sides 3.5 %, 1.9 %).
tsunagi_validation(still_walls_2d 2 --scene ${IN}/hydrostatic_2d.yaml --out ${OUT}/still_walls_2d
  --set "geometry.0.max=[0.2, 0.5]" --set "geometry.1.max=[0.2, 0.4]" --set "probes.0.position=[0.1, 0.05]"
  --set "probes.1.position=[0.1, 0.2]" --set probes.2.x=0.1 --set time.end=2 --set time.output_interval=0.05
  -- ${V}/check_still_walls.py {out} --depth 0.4)
tsunagi_validation(dam_break_2d 2 --scene ${IN}/dam_break_2d.yaml --out ${OUT}/dam_break_2d
  -- ${V}/check_dam_break.py {out})
tsunagi_validation(rigid_translation 1 --scene ${IN}/rigid_translation.yaml --out ${OUT}/rigid_translation
  -- ${V}/check_rigid.py translation {out})
tsunagi_validation(rigid_rotation 2 --scene ${IN}/rigid_rotation.yaml --out ${OUT}/rigid_rotation
  -- ${V}/check_rigid.py rotation {out})
# At dt_max = 2e-3 s, twice the scene's step (the acceleration limit 0.1 sqrt(l0/g) is 3.2 ms
# here), to halve CI time. Height errors measured: +0.34, +0.06, +0.46 % (rho 200, 600, 800;
# eq. 15) and +0.31 % (eq. 14); under mps.scheme: paper +0.12, -0.01, +1.00 and +0.62 % (at the
# scene's 1e-3 s -0.04, -0.14, +0.54 and +0.25 %). Issue #31's criterion in spacings, 0.2 l0 of
# Archimedes: at the scene's 1e-3 s (1 rank) +0.055, +0.068, -0.019, +0.065 l0 at rho 200, 400,
# 600, 800 (+0.45, +0.58, -0.17, +0.60 %).
foreach(rho 200 600 800)
  tsunagi_validation(floating_2d_eq15_rho${rho} 1 --scene ${IN}/floating_body_2d.yaml --out ${OUT}/floating_2d_eq15_${rho}
    --set bodies.0.density=${rho} --set time.dt_max=2e-3 -- ${V}/check_floating.py {out} --offset-l0 0.2)
endforeach()
tsunagi_validation(floating_2d_eq14_rho600 1 --scene ${IN}/floating_body_2d.yaml --out ${OUT}/floating_2d_eq14_600
  --set bodies.0.density=600 --set mps.coupling=velocity --set time.dt_max=2e-3
  -- ${V}/check_floating.py {out} --tolerance 0.03)  # paper: eq. 14 about 3 %

# The analysis's 0.05 s averages are windows of time on the solver's changing step, and a probe
# the solver already averages is not averaged again (analytic records and the archived flume run).
add_test(NAME validation.analysis_averages COMMAND ${PY} ${V}/check_averages.py)
set_tests_properties(validation.analysis_averages PROPERTIES LABELS validation TIMEOUT 120)

# The post-processing scripts: plot_bodies/probes/diagnostics on two tiny runs of 0.05 s (a
# floating body at the scene's l0, whose 0.41 m tank fits only l0 = 0.01 m / n, and a hydrostatic
# tank at l0 = 0.02 m); each PNG must be written and non-empty.
set(S ${PROJECT_SOURCE_DIR}/scripts)
set(PLOTS ${OUT}/plot_scripts)
add_test(NAME validation.plot_scripts COMMAND sh -c "set -e
rm -rf ${PLOTS}
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/floating_body_2d.yaml --out ${PLOTS}/floating --set time.end=0.05
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/hydrostatic_2d.yaml --out ${PLOTS}/hydrostatic --set spacing=0.02 --set time.end=0.05
${PY} ${S}/plot_bodies.py ${PLOTS}/floating ${PLOTS}/hydrostatic -o ${PLOTS}/bodies.png
${PY} ${S}/plot_probes.py ${PLOTS}/hydrostatic ${PLOTS}/floating -o ${PLOTS}/probes.png
${PY} ${S}/plot_diagnostics.py ${PLOTS}/floating ${PLOTS}/hydrostatic -o ${PLOTS}/diagnostics.png
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/flume_2d.yaml --out ${PLOTS}/flume_a --set spacing=0.02 --set time.end=0.02
${PY} ${V}/run_case.py --ranks 1 --scene ${IN}/flume_2d.yaml --out ${PLOTS}/flume_b --set spacing=0.02 --set time.end=0.02 --set wave_makers.0.height=0.048
${PY} ${S}/plot_flume.py ${PLOTS}/flume_a ${PLOTS}/flume_b -o ${PLOTS}/flume.png
test -s ${PLOTS}/bodies.png && echo 'PASS bodies.png written' || { echo 'FAIL bodies.png missing or empty'; exit 1; }
test -s ${PLOTS}/probes.png && echo 'PASS probes.png written' || { echo 'FAIL probes.png missing or empty'; exit 1; }
test -s ${PLOTS}/diagnostics.png && echo 'PASS diagnostics.png written' || { echo 'FAIL diagnostics.png missing or empty'; exit 1; }
test -s ${PLOTS}/flume.png && echo 'PASS flume.png written' || { echo 'FAIL flume.png missing or empty'; exit 1; }")
set_tests_properties(validation.plot_scripts PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# scripts/validate on synthetic numbers (no solver runs): records written to an archive and read
# back, merged on a re-run, the report written from the archive alone (tables, plots, fits,
# markdown, the flume, run-up and stability sections), the prose from scripts/validation_notes.md.
add_test(NAME validation.validate_quick_selftest COMMAND ${PY} ${S}/validate --selftest)
set_tests_properties(validation.validate_quick_selftest PROPERTIES LABELS validation ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                     TIMEOUT 300)

# Checkpoint/restart (bit-identical continuation), SIGTERM on one rank, restart on another
# rank count, refused checkpoints: the script runs tsunagi itself.
add_test(NAME validation.checkpoint_restart COMMAND ${PY} ${V}/check_restart.py ${OUT}/restart)
set_tests_properties(validation.checkpoint_restart PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 900)

# A free box falling through an empty tank's floor (bodies meet walls only through the fluid)
# leaves the domain: one warning, its exit in summary.json, kept across a restart.
add_test(NAME validation.body_leaves_domain COMMAND ${PY} ${V}/check_body_exit.py ${OUT}/body_exit)
set_tests_properties(validation.body_leaves_domain PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# --branch: a checkpoint continued without its bodies agrees with the scene run without them
# from t = 0 (the flume's incident runs branch from the run with the structure).
add_test(NAME validation.branch_without_bodies COMMAND ${PY} ${V}/check_branch.py ${OUT}/branch)
set_tests_properties(validation.branch_without_bodies PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 900)

# Foundation: ParaView's own reader opens a real run's particles.xmf and bodies.xmf (default
# scene, 2 ranks).
tsunagi_validation(paraview_default_scene 2 --scene ${IN}/default.yaml --out ${OUT}/paraview_default
  --set time.end=0.004 --set time.output_interval=0.002 -- ${V}/check_paraview.py {out})

# bodies.xmf as ParaView reads it: every step's outlines at the poses of bodies.csv (a box
# falling on a block, 2D; a cube spun up off its centre, 3D; in air, about a second each),
# and the same file after a restart (the script runs tsunagi itself).
add_test(NAME validation.paraview_body_outlines COMMAND ${PY} ${V}/check_body_outlines.py ${OUT}/body_outlines)
set_tests_properties(validation.paraview_body_outlines PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# A body held still in still water feels its buoyancy (eq. 15 with Cn = 1), at l0 = 0.005 m and
# the scene's dt_max = 1e-3 s, under the default numerics (corrected gradient, shifting,
# extrapolated surface pressure, collisions from 0.9 l0): under mps.scheme: paper the water heats
# up and the force drifts by 10 % in a second, which the steadiness check (0.1 s means within
# 3 %) fails. Mean over 0.3-1.3 s within 1 %: measured -0.28 % on 2 ranks, 0.1 s means within
# 0.8 %. Known weakness (docs/validation_3d.md, "The repaired test, and the still-water force's
# dependence on the time step"): the same body reads +4.6 % at dt 2e-3 s and -2.1 % at 5e-4 s
# (validation.buoyancy_step_convergence below: the option that removes it).
tsunagi_validation(buoyancy_fixed_body_2d 2 --scene ${IN}/buoyancy_2d.yaml --out ${OUT}/buoyancy
  --set spacing=0.005 --set time.end=1.3
  -- ${V}/check_buoyancy.py {out} --still-level 0.15 --steady 0.03)

# The same body's force converges with the time step under mps.body_face_correction (issue #31,
# item 5): three runs of 3.3 s at dt 2e-3 / 1e-3 / 5e-4 s, means within 1 % of the buoyancy of
# each other (measured 0.29 points; 6.9 without the option) and each within 2 % (the face's
# first-order spatial error; measured +0.8 to +1.1 %). About 3 min on one core.
add_test(NAME validation.buoyancy_step_convergence COMMAND ${PY} ${V}/check_buoyancy_steps.py ${OUT}/buoyancy_steps)
set_tests_properties(validation.buoyancy_step_convergence PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 900)

# 3D: hydrostatic tank, dam break in a thin periodic slab, the paper's floating body (coarse).
tsunagi_validation(hydrostatic_3d 2 --scene ${IN}/hydrostatic_3d.yaml --out ${OUT}/hydrostatic_3d
  --set time.end=0.6 --set time.dt_max=2e-3 -- ${V}/check_hydrostatic.py {out} --depth 0.2 --probes p_bottom:0.05,p_mid:0.1)
tsunagi_validation(dam_break_3d_slab 2 --scene ${IN}/dam_break_3d_slab.yaml --out ${OUT}/dam_break_3d_slab
  -- ${V}/check_dam_break.py {out})
# Tolerance 4 % at l0 = 0.02 m (the body is 5 particles high): a first-order error in l0 (under
# mps.scheme: paper the zero-pressure level lies l0/2 below the volume-based still level;
# validation.buoyancy: 3.5 % at 5 particles of draft, 0.13 % at 10); the paper's 2 % claim is
# for l0 = 0.01 m, reported in docs/validation.md. At dt_max = 2e-3 s (the scene's 1e-3 s costs
# twice the CI time; the acceleration limit is 4.5 ms): measured +1.62 % (under mps.scheme:
# paper -1.73 %; at 1e-3 s -2.97 %), +0.105 l0 against issue #31's 0.2 l0.
tsunagi_validation(floating_3d_coarse_eq15_rho600 2 --scene ${IN}/floating_body_3d_coarse.yaml
  --out ${OUT}/floating_3d_coarse --set time.dt_max=2e-3 -- ${V}/check_floating.py {out} --tolerance 0.04 --offset-l0 0.2)

# A full disk during output: clear error, exit 4, earlier outputs intact (mounts a tmpfs).
add_test(NAME validation.write_failure_full_disk COMMAND ${PY} ${V}/check_write_failure.py ${OUT}/write_failure)
set_tests_properties(validation.write_failure_full_disk PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# Water with no free surface, its level fixed by fluid.pressure_reference. The closed box over
# its 5 s (the issue's run): P - P_ref within 1 % of rho g (z_ref - z) at four probes over
# 1-5 s (measured -0.27 / -0.10 / -0.57 / -0.44 %), each 1 s window within 2 % (they wander by up
# to -1.33 %: a probe averages some 13 disordered particles; 0.5-1 s is still settling). The
# pressurised chamber (10 kPa): a held block feels rho g V (measured +0.65 %, tolerance 3 %:
# the moving bodies stir the water), the light box rises to the lid, the dense one sinks; its
# probes within 1 % over 0.3-1.5 s (measured -0.44 / -0.61 %). Under mps.body_pressure_level:
# false (eq. 15 as the paper writes it) the block reads +93 % and both boxes stay where they
# start: this test fails.
tsunagi_validation(closed_box_hydrostatic 2 --scene ${IN}/stability/closed_box.yaml --out ${OUT}/closed_box
  --set output.particles=false -- ${V}/check_closed_water.py {out} --reference 0.25:2000
  --probes p_05:0.05,p_10:0.10,p_15:0.15,p_20:0.20 --windows 1:5,1:2@0.02,2:3@0.02,3:4@0.02,4:5@0.02)
tsunagi_validation(closed_chamber 2 --scene ${IN}/closed_chamber_2d.yaml --out ${OUT}/closed_chamber
  --set output.particles=false -- ${V}/check_closed_water.py {out} --reference 0.27:10000
  --probes p_mid:0.15,p_low:0.05 --windows 0.3:1.5 --held block:0.006 --rises riser:0.25 --sinks sinker:0.05)

# The same scene on 1 and 2 ranks: dam break front and kinetic energy before the wall impact
# within 0.2 % (t = 0.2 s, before the impact at 0.25 s: after it the splash is chaotic and
# round-off grows, 1.1 % apart at 0.27 s, 0.4 % at 0.3 s; measured at 0.2 s: front < 0.00001 %,
# kinetic energy 0.0002 %; the paper's scheme keeps 1 %: 0.078 % and 0.76 %),
# floating-body settled height, hydrostatic probe pressures (the default numerics: the extrapolated
# free-surface pressure's surface rows are numbered across ranks, shifting has its own halo
# exchange), and the dam break and the tank under mps.scheme: paper.
foreach(case dam_break dam_break_paper floating hydrostatic hydrostatic_paper)
  add_test(NAME validation.ranks_1v2_${case} COMMAND ${PY} ${V}/check_ranks_agree.py ${OUT}/ranks ${case})
  set_tests_properties(validation.ranks_1v2_${case} PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                       ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 600)
endforeach()

# The piston wave maker's solitary wave in a short 2D flume at the paper's depth (h = 0.45 m,
# H = 0.048 m, l0 = h/30), under the default numerics (corrected gradient, particle shifting,
# extrapolated surface pressure, collisions from 0.9 l0): the issue's three criteria (crest
# within 5 % of H at 2.0 m, celerity within 3 %, trailing elevation below 10 % of H). At
# dt_max = 2e-3 s (the scene's 1e-3 s costs twice the CI time), measured on 2 ranks: crest
# -0.9 %, celerity +1.0 % (-2.1 % with a new AMG hierarchy every solve: the celerity moves by
# +-1.5 % with round-off), trailing 7.5 % of H; the crest at 4.0 m (not checked) is -6.3 %. With
# P = 0 on the surface particles (the scene's own mps line before the defaults changed): +0.2 %,
# +2.2 %, 6.6 %, at 4.0 m +0.8 %; at 1e-3 s -1.0 %, -2.8 %, 5.0 %
# (docs/validation.md, "Solitary wave"); at 3.9e-3 s (the acceleration limit) the wave decays,
# crest -3.3 % at 2 m and -11 % at 4 m, celerity -3.6 %: FAIL. The gauges' noise, not the
# tolerance, is what a regression would show first.
tsunagi_validation(solitary_wave_2d 2 --scene ${IN}/solitary_wave_2d.yaml --out ${OUT}/solitary_wave_2d
  --set time.dt_max=2e-3 -- ${V}/check_solitary.py {out} --height 0.048 --depth 0.45
  --gauges gauge_2m:2.0,gauge_4m:4.0)

# Run-up of the breaking solitary wave H/d = 0.3 on the 1:19.85 beach (terrain from a bed
# profile, the run-up probe), coarse: l0 = d/10 = 0.02 m, dt_max = 2e-3 s, to t = 7.0 s. A
# regression guard, not the validation: this resolution gives R/d = 0.240 (at 6.16 s; at the
# scene's 1e-3 s 0.248 at 6.85 s) against the laboratory's 0.543 (-54 %; d/15 and d/20 give
# 0.252 and 0.274, docs/validation.md, "Run-up of a solitary wave on a plane beach"); the band
# 0.05 covers the step (0.240 against 0.248) and a changed wall collision distance (0.235).
# 4257 particles, 3500 steps: 62 s on 2 ranks while the machine's load average was 3 (112 s at
# dt_max = 1e-3 s to 7.2 s).
tsunagi_validation(runup_2d_coarse 2 --scene ${IN}/runup_2d.yaml --out ${OUT}/runup_2d_coarse
  --set spacing=0.02 --set time.dt_max=2e-3 --set time.end=7.0 -- ${V}/check_runup.py {out}
  --height 0.06 --depth 0.2 --still-until 2.5 --regression 0.240:0.05)

# The benchmark script works (a tiny run; speed is measured by scripts/bench, never by tests).
add_test(NAME bench.quick COMMAND ${PROJECT_SOURCE_DIR}/scripts/bench --quick --exe $<TARGET_FILE:tsunagi>
         --out ${CMAKE_CURRENT_BINARY_DIR}/bench_quick/performance.md --workdir ${CMAKE_CURRENT_BINARY_DIR}/bench_quick)
set_tests_properties(bench.quick PROPERTIES LABELS bench PROCESSORS 2 ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# Error against run time: scripts/validate --quick runs the validation cases (the primary
# variant, 1 rank, the solitary wave left to validation.solitary_wave_2d) over two resolutions,
# writes the report and its plots, and fails if a checked error exceeds its tolerance.
add_test(NAME validation.validate_quick COMMAND ${PROJECT_SOURCE_DIR}/scripts/validate --quick
         --exe $<TARGET_FILE:tsunagi> --work ${CMAKE_CURRENT_BINARY_DIR}/validate_quick)
set_tests_properties(validation.validate_quick PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 1200)

# Debris contact in air (issue #30; check_contact.py states each tolerance and why). Each fails
# without contact (--set contact.enabled=false): the bodies fall through the floor or each other.
tsunagi_validation(contact_bounce 2 --scene ${IN}/contact/bounce_2d.yaml --out ${OUT}/contact_bounce
  -- ${V}/check_contact.py bounce {out} --rest 0.03 --restitution 0.7 --bounces 5)
tsunagi_validation(contact_collision 1 --scene ${IN}/contact/collision_2d.yaml --out ${OUT}/contact_collision
  -- ${V}/check_contact.py collision {out} --restitution 0.6)
tsunagi_validation(contact_box_on_block 2 --scene ${IN}/contact/box_on_block_2d.yaml --out ${OUT}/contact_box_on_block
  -- ${V}/check_contact.py rest {out} --body box --rest 0.13 --after 1.0)
# The offset stack rests 10 s: jitter and drift below the issue's 0.01 l0 from 1 s on. One rank:
# its 10 000 steps take ~2 s there, 6 s on 2 idle ranks and 90 s on 2 ranks of a loaded machine
# (a rank descheduled at each step's collectives); contact_restart runs the stack on 2 ranks.
tsunagi_validation(contact_stack 1 --scene ${IN}/contact/stack_2d.yaml --out ${OUT}/contact_stack
  -- ${V}/check_contact.py stack {out} --jitter 0.01)
# A box on a 30-degree incline (tilted gravity, tan 30 = 0.577): slides as 1/2 g (sin - mu cos) t^2
# at mu = 0.3 and, close to the limit, at mu = 0.5; sticks at mu = 0.8 and, close to the limit,
# at mu = 0.6 (its landing slips 0.009 l0 before the normal load has built up: --slip 0.015).
tsunagi_validation(contact_incline_slide 1 --scene ${IN}/contact/incline_2d.yaml --out ${OUT}/contact_incline_slide
  --set contact.friction=0.3 -- ${V}/check_contact.py incline {out} --angle 30 --friction 0.3)
tsunagi_validation(contact_incline_slide_limit 1 --scene ${IN}/contact/incline_2d.yaml --out ${OUT}/contact_incline_slide_limit
  --set contact.friction=0.5 -- ${V}/check_contact.py incline {out} --angle 30 --friction 0.5)
tsunagi_validation(contact_incline_stick 2 --scene ${IN}/contact/incline_2d.yaml --out ${OUT}/contact_incline_stick
  --set contact.friction=0.8 -- ${V}/check_contact.py incline {out} --angle 30 --friction 0.8)
tsunagi_validation(contact_incline_stick_limit 2 --scene ${IN}/contact/incline_2d.yaml --out ${OUT}/contact_incline_stick_limit
  --set contact.friction=0.6 -- ${V}/check_contact.py incline {out} --angle 30 --friction 0.6 --slip 0.015)
# Two floating boxes pushed together in still water (force schedules): they meet and stay
# apart, no particle of one inside the other (check_floating_contact.py states why 0.25 l0).
tsunagi_validation(contact_floating_pair 2 --scene ${IN}/contact/floating_pair_2d.yaml --out ${OUT}/contact_floating_pair
  -- ${V}/check_floating_contact.py {out})
# A sphere bouncing on a floor slab in 3D (the issue's sphere; the box's checker and tolerances):
# bounce ratios measured -0.13 to +0.35 % from the law's own, -0.6 to -1.6 % from e^2.
tsunagi_validation(contact_bounce_sphere 1 --scene ${IN}/contact/bounce_sphere_3d.yaml --out ${OUT}/contact_bounce_sphere
  -- ${V}/check_contact.py bounce {out} --rest 0.03 --restitution 0.7 --bounces 5)
# A paddle pushes a box along the floor and lets go (check_paddle_contact.py states each tolerance).
tsunagi_validation(contact_paddle 2 --scene ${IN}/contact/paddle_push_2d.yaml --out ${OUT}/contact_paddle
  -- ${V}/check_paddle_contact.py {out})
# A tilted box's corner on a free box's flat face: the same run whichever body is listed first,
# the normal the flat face's (check_contact.py swap runs the swapped scene itself).
tsunagi_validation(contact_corner_on_face 1 --scene ${IN}/contact/corner_on_face_2d.yaml --out ${OUT}/contact_corner_on_face
  -- ${V}/check_contact.py swap {out} --other ${IN}/contact/corner_on_face_swapped_2d.yaml)
# A contact scene's restart (mid-run checkpoint, and a finished run extended) continues the
# straight run byte-identically: the stack's closed contacts carry their springs across.
add_test(NAME validation.contact_restart COMMAND ${PY} ${V}/check_contact_restart.py ${OUT}/contact_restart)
set_tests_properties(validation.contact_restart PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# A dam-break bore on a building with openings from a mesh (a fixed body): quiet before the
# front, the load's arrival, its mean within a factor 2 of Ritter's momentum flux, the room
# flooded through the door (check_building_bore.py states each bound). At l0 = 0.02 m (the
# scene's 0.01 m has 59k particles) to 0.8 s: about 40 s on 2 cores.
tsunagi_validation(building_bore 2 --scene ${IN}/building_bore_3d.yaml --out ${OUT}/building_bore
  --set spacing=0.02 --set time.dt_max=2e-3 --set time.end=0.8 -- ${V}/check_building_bore.py {out})

# A sphere from a mesh (r = 5.1 l0, 500 kg/m^3) settles half immersed: its centre at the water
# level (with the level's rise) within 0.2 l0 and 2 % (check_floating.py --shape sphere; mean over
# 0.7-1.5 s: the body still rocks on the tank's sloshing by about 0.1 l0).
tsunagi_validation(floating_sphere_3d 2 --scene ${IN}/floating_sphere_3d.yaml --out ${OUT}/floating_sphere_3d
  --set time.end=1.5 -- ${V}/check_floating.py {out} --shape sphere
  --settle-from 0.7 --offset-l0 0.2)

# A body from a mesh: --check prints the mesh's volume against its particles' and warns past 2 %.
add_test(NAME validation.mesh_body_check COMMAND $<TARGET_FILE:tsunagi> ${V}/mesh_body_check.yaml --check)
set_tests_properties(validation.mesh_body_check PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "volume 1.728e-06 m\\^3 \\(particles 1e-06 m\\^3, -42.1296 %\\).*warning: body 'cube': its particles' volume differs from its mesh's by -42.1296 %")

# The same in 2D, on the mesh's cut (tests/validation/mesh_cut_check.yaml): --check prints a
# mesh body's cut area against its particles' and warns past 2 %; a solid mesh whose cut holds no
# lattice point is a warning with the file, its smallest extent and the spacing.
add_test(NAME validation.mesh_cut_check COMMAND $<TARGET_FILE:tsunagi> ${V}/mesh_cut_check.yaml --check)
set_tests_properties(validation.mesh_cut_check PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "warning: [^\n]*mesh_cut_check.yaml:12:5: geometry.2: the solid mesh '[^']*mesh_box_mm.stl' cut at y = 0.003 m holds no lattice point: its smallest extent is 0.006 m \\(along x\\), the spacing l0 = 0.01 m; no wall is generated from it.*mesh [^\n]*mesh_box_mm.stl cut at y = 0.006 m: 8 segments, area 0.000144 m\\^2 \\(particles 0.0001 m\\^2, -30.5556 %\\), centroid \\(0.046, 0.066\\) m\nwarning: body 'cube': its particles' area differs from its mesh cut's by -30.5556 %")

# A solid mesh thinner than the spacing in 3D (tests/validation/mesh_thin_check.yaml): a 6 mm
# cube between the lattice points of l0 = 10 mm holds none, and the run and --check say so.
add_test(NAME validation.mesh_thin_check COMMAND $<TARGET_FILE:tsunagi> ${V}/mesh_thin_check.yaml --check)
set_tests_properties(validation.mesh_thin_check PROPERTIES LABELS validation PROCESSORS 1
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "warning: [^\n]*mesh_thin_check.yaml:10:5: geometry.2: the solid mesh '[^']*mesh_box_mm.stl' holds no lattice point: its smallest extent is 0.006 m \\(along x\\), the spacing l0 = 0.01 m; no wall is generated from it \\(refine 'spacing' below its thickness, or check its scale\\).*geometry.2: the solid mesh '[^']*mesh_box_mm.stl': 12 triangles, volume 2.16e-07 m\\^3 \\(lattice points 0 m\\^3, -100 %\\)")

# The paper's flume from meshes (input/flume_2d_mesh.yaml: the seawall and apron and the
# structure as meshes cut at y = 0) is the box flume, particle for particle, so its loads are the
# box flume's exactly (issue #28 item 4): the particles at t = 0, every field equal, at l0 =
# 0.005, 0.01 and 0.02 m on 1 and 2 ranks, and bodies.csv and probes.csv byte-identical after
# 0.1 s at l0 = 0.01 m with the structure under water (its force up to 11 N/m). Tolerance: none.
# It fails with the mesh structure half a spacing upstream (check_flume_mesh.py WORK --mesh-set
# "bodies.0.translate=[14.495, 0.46]": the particles at 0.01 and 0.005 m, the byte comparisons)
# and with the structure's mesh at its full 0.035 m, not 1 um short (the box body is half-open:
# 20 particles against 15 at l0 = 0.01 m, the wet run's largest |fz| 16.1 N/m against 11.0).
# Twelve short runs, 20-22 s on 2 cores busy with other runs.
add_test(NAME validation.flume_mesh_is_the_box_flume COMMAND ${PY} ${V}/check_flume_mesh.py ${OUT}/flume_mesh)
set_tests_properties(validation.flume_mesh_is_the_box_flume PROPERTIES LABELS "validation;mpi" PROCESSORS 2
                     ENVIRONMENT "${TSUNAGI_TEST_ENV}" TIMEOUT 300)

# A dam break hitting one cube (Canelas et al. 2016, issue #30 item 6): the archived run of
# input/contact/canelas_cube_3d.yaml (docs/data/canelas_cube, a 3D run of tens of minutes, not
# repeated here) against the digitised experiment; check_canelas.py states each tolerance and why.
# It fails with the archived run: the cube starts moving 0.19 s later than in the experiment
# (limit 0.10 s; docs/validation_3d.md says what is known of why). Not a tolerance to widen.
add_test(NAME validation.canelas_cube_archive
         COMMAND ${PY} ${V}/check_canelas.py ${PROJECT_SOURCE_DIR}/docs/data/canelas_cube)
set_tests_properties(validation.canelas_cube_archive PROPERTIES LABELS validation TIMEOUT 120)

# Debris on the paper's quay: three containers carried into the structure by the 4.8 cm wave
# (input/flume_2d_containers.yaml; docs/data/flume_containers, a run of half an hour, not
# repeated here): the containers float, strike the structure and do not pass through it, and its
# load splits into the fluid's and the impacts' parts (check_flume_containers.py).
add_test(NAME validation.flume_containers_archive
         COMMAND ${PY} ${V}/check_flume_containers.py ${PROJECT_SOURCE_DIR}/docs/data/flume_containers)
set_tests_properties(validation.flume_containers_archive PROPERTIES LABELS validation TIMEOUT 120)

# The steps before time.end carry no load spike (check_last_step.py says why): the held block of
# buoyancy_2d run to 0.10002 s, 20 us past a whole number of 1 ms steps; its last bodies.csv row
# within 2 % of the steps before it (measured +0.18 %; a last step cut to the 20 us read 22,647 N
# for 100 N, one halved 202 N). About 3 s.
tsunagi_validation(last_step_load 1 --scene ${IN}/buoyancy_2d.yaml --out ${OUT}/last_step_load
  --set time.end=0.10002 --set time.bodies_interval=1e-3 --set output.particles=false
  -- ${V}/check_last_step.py {out})
