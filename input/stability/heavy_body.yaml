# Stability: a very heavy body (7800 kg/m^3, steel) released in mid-water sinks to the floor.
# Stresses: eq. 15 counts wall particles as the other phase, so only the floor's pressure
# holds the body up: it must come to rest on the floor (centre H_b/2 above it, within a few
# l0) and never pass through it. 2D, l0 = 0.01 m, 0.6 s.
# Check: tests/stability (heavy_body); results in docs/stability.md.
title: "stability: very heavy body (7800 kg/m^3) sinking onto the floor"
dimension: 2
spacing: 0.01
time: {end: 0.6, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.3]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.2]}
bodies:
  - {name: steel, shape: box, center: [0.2, 0.12], size: [0.1, 0.04], density: 7800, motion: free}
output: {directory: out/stability/heavy_body}
