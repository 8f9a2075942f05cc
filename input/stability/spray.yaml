# Stability: isolated spray: five one-particle fluid boxes in the air fall onto still water.
# Stresses: particles with no neighbour (N_i = 0: free surface, P = 0, no PPE row) while
# they fly, then a single particle hitting the surface. 2D, l0 = 0.01 m, 0.4 s.
# Check: tests/stability (spray).
title: "stability: isolated spray particles falling onto water"
dimension: 2
spacing: 0.01
time: {end: 0.4, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.3, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.3, 0.1]}
  - {type: fluid, min: [0.05, 0.30], max: [0.06, 0.31]}   # one particle each
  - {type: fluid, min: [0.10, 0.25], max: [0.11, 0.26]}
  - {type: fluid, min: [0.15, 0.35], max: [0.16, 0.36]}
  - {type: fluid, min: [0.20, 0.20], max: [0.21, 0.21]}
  - {type: fluid, min: [0.25, 0.15], max: [0.26, 0.16]}
output: {directory: out/stability/spray}
