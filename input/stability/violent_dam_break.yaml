# Stability: a violent dam break: a tall water column (0.1 m x 0.4 m) in a short tank
# (0.3 m) collapses and slams the far wall at about sqrt(2 g h) = 2.8 m/s, runs up it and
# falls back. Stresses: impact pressures, splashes, particles pressed into a wall corner.
# 2D, l0 = 0.01 m, 0.6 s. Check: tests/stability (violent_dam_break).
title: "stability: violent dam break against a near wall"
dimension: 2
spacing: 0.01
time: {end: 0.6, dt_max: 1.0e-3, output_interval: 0.05}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.3, 0.5]}
  - {type: fluid, min: [0, 0], max: [0.1, 0.4]}
output: {directory: out/stability/violent_dam_break}
