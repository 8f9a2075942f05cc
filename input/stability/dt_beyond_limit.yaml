# Stability: a dam break asked to run with a time step far beyond the Courant limit,
# time.dt_max = 0.1 s (about 100 times the usual 1e-3 s), courant 0.2 (the numbers below are at it).
# Stresses: the adaptive step: dt must be cut to the Courant limit (u + g dt) dt <= C l0,
# never taken as given (sqrt(C l0 / g) = 14 ms at rest, then about 2.5 ms while the column
# falls). One diagnostics row per step so that the check sees every dt.
# 2D, l0 = 0.01 m, 0.5 s. Check: tests/stability (dt_beyond_limit).
title: "stability: dt_max far beyond the Courant limit (dam break)"
dimension: 2
spacing: 0.01
time: {end: 0.5, dt_max: 0.1, courant: 0.2, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.3]}
  - {type: fluid, min: [0, 0], max: [0.1, 0.2]}
output: {directory: out/stability/dt_beyond_limit, diagnostics_every_step: true}
