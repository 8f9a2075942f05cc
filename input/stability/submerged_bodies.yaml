# Stability: two bodies that start fully submerged at mid-depth, one lighter than water
# (500 kg/m^3) and one denser (2000 kg/m^3). Stresses: a body with fluid on every side
# (no free surface near it) in the eq. 15 coupling; the net force is buoyancy minus weight,
# so the light one must rise and the dense one sink. 2D, l0 = 0.01 m, 0.5 s.
# Check: tests/stability (submerged_bodies); results in docs/stability.md.
title: "stability: fully submerged light and dense bodies"
dimension: 2
spacing: 0.01
time: {end: 0.5, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.5, 0.35]}
  - {type: fluid, min: [0, 0], max: [0.5, 0.25]}
bodies:
  - {name: riser,  shape: box, center: [0.15, 0.12], size: [0.06, 0.06], density: 500,  motion: free}
  - {name: sinker, shape: box, center: [0.35, 0.12], size: [0.06, 0.06], density: 2000, motion: free}
output: {directory: out/stability/submerged_bodies}
