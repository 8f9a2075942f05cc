# Stability: still water (the 2D hydrostatic tank, 0.3 m deep) asked to run with
# time.dt_max = 0.1 s, default courant 0.2. Stresses: the adaptive step when nothing moves:
# the Courant limit then allows sqrt(C l0 / g) = 14 ms, and the pressure that builds up in
# such a step is not part of the limiter. Outcome in our build: it completes, but the second
# step moves particles 2.6 l0 and the total energy jumps to 2.5 times its initial value
# before the collisions damp it (a known defect, docs/stability.md; the test is pending).
# One diagnostics row per step. 2D, l0 = 0.01 m, 0.3 s.
# Check: tests/stability (dt_beyond_limit_still, pending).
title: "stability: dt_max far beyond the Courant limit (still water)"
dimension: 2
spacing: 0.01
time: {end: 0.3, dt_max: 0.1, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.3]}
output: {directory: out/stability/dt_beyond_limit_still, diagnostics_every_step: true}
