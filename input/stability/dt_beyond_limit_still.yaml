# Stability: still water (the 2D hydrostatic tank, 0.3 m deep) asked to run with
# time.dt_max = 0.1 s, courant 0.2 (the numbers below are at it). Stresses: the adaptive step
# when nothing moves: the Courant limit then allows sqrt(C l0 / g) = 14 ms, in which the second
# step moved particles 2.6 l0 and the total energy jumped to 2.5 times its initial value; the
# acceleration limit dt <= 0.1 sqrt(l0 / g) = 3.2 ms caps it (docs/stability.md).
# One diagnostics row per step. 2D, l0 = 0.01 m, 0.3 s.
# Check: tests/stability (dt_beyond_limit_still).
title: "stability: dt_max far beyond the Courant limit (still water)"
dimension: 2
spacing: 0.01
time: {end: 0.3, dt_max: 0.1, courant: 0.2, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.3]}
output: {directory: out/stability/dt_beyond_limit_still, diagnostics_every_step: true}
