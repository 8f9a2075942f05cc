# Stability: a box (600 kg/m^3) thrown into still water at 5 m/s (initial body velocity).
# Stresses: a water-entry impact: the adaptive dt must follow 5 m/s from the first step,
# the eq. 15 force must brake the body without launching it or letting it pass through the
# water and the floor. 2D, l0 = 0.01 m, 0.4 s.
# Check: tests/stability (box_drop); results in docs/stability.md.
title: "stability: box dropped into water at 5 m/s"
dimension: 2
spacing: 0.01
time: {end: 0.4, dt_max: 1.0e-3, output_interval: 0.02}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.5, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.5, 0.2]}
bodies:
  - {name: box, shape: box, center: [0.25, 0.25], size: [0.08, 0.06], density: 600, motion: free, velocity: [0, -5]}
output: {directory: out/stability/box_drop}
