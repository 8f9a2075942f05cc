# Stability: a very light body (50 kg/m^3, a twentieth of water) released half-submerged.
# Stresses: the eq. 15 pressure force on a body of tiny mass (force/mass 20 times that on
# water): the body is shot up, must fall back and float with a draft of 0.05 H_b (3 mm,
# under l0) instead of oscillating ever wider or flying off. 2D, l0 = 0.01 m, 0.8 s.
# Check: tests/stability (light_body); results in docs/stability.md.
title: "stability: very light body (50 kg/m^3)"
dimension: 2
spacing: 0.01
time: {end: 0.8, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.3]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.15]}
bodies:
  - {name: light, shape: box, center: [0.2, 0.15], size: [0.12, 0.06], density: 50, motion: free}
output: {directory: out/stability/light_body}
