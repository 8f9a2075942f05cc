# Stability: a floating body (600 kg/m^3) released touching the tank's left wall (its face on
# the wall's inner face, x = 0) and a little above its floating height. Stresses: body
# particles at one spacing from wall particles: eq. 15 between body and wall, and the fluid
# squeezed out of the gap. It must float and not pass into the wall.
# 2D, l0 = 0.01 m, 0.6 s. Check: tests/stability (body_at_wall).
title: "stability: floating body touching a wall"
dimension: 2
spacing: 0.01
time: {end: 0.6, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.3]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.15]}
bodies:
  - {name: box, shape: box, center: [0.05, 0.15], size: [0.1, 0.06], density: 600, motion: free}
output: {directory: out/stability/body_at_wall}
