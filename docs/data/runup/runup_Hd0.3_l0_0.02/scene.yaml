# Run-up of a solitary wave on a 1:19.85 plane beach, 2D: Synolakis (1987), J. Fluid Mech. 185,
# 523-545, the NTHMP benchmark "single wave on a simple beach" (laboratory data:
# tests/validation/synolakis1987_runup.csv). The breaking case H/d = 0.3 on d = 0.2 m.
# The beach is a terrain (shape: terrain) from the bed profile beside this file: flat from
# behind the paddle to the toe at x = 3.0 m, 2.4 wave half-lengths (L/2 = arccosh(sqrt 20) /
# sqrt(3 H / 4 d^3) = 1.26 m) before it, then 1:19.85 up to z = 0.38 m. The still shoreline
# is at x = 6.97 m. The wave comes from Goring's piston law (stroke sqrt(16 H d / 3) = 0.25 m).
# The run-up probe reports the highest fluid particle touching the beach above still water
# (docs/scene.md, probes); tests/validation/check_runup.py takes its maximum over the run. The
# crest passes the gauge at x = 1.74 m (the benchmark's X1, L/2 before the toe) at t = 2.13 s;
# in the laboratory's time t* = (t - 2.13 s) sqrt(g/d) the tongue is still climbing at t* = 30
# (t = 6.4 s, z = 0.31 d): the run ends at t = 10 s, t* = 55.
# l0 = d/20 here; the ladder and the results: docs/validation.md, "Run-up on a plane beach".
title: solitary wave run-up on a 1:19.85 beach (d = 0.2 m, H/d = 0.3)
dimension: 2
spacing: 0.01
time: {end: 10.0, dt_max: 1.0e-3, output_interval: 0.5, probe_interval: 0.01}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: solid, shape: terrain, file: runup_beach_1_19.85.csv}
  - {type: fluid, min: [0, 0], max: [7.0, 0.2]}     # the terrain cuts the beach out of it
wave_makers:
  - name: piston
    law: solitary
    height: 0.06           # H, m
    depth: 0.2             # d, m
    paddle: {min: [-0.09, 0], max: [0, 0.4]}
probes:
  - {name: runup, type: runup, still_level: 0.2, from: 3.0}
  - {name: gauge_toe, type: wave_gauge, x: 1.74, still_level: 0.2, width: 0.05}   # L/2 before the toe
output: {directory: out/runup_2d, particles: false}
