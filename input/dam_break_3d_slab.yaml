# Dam break in a thin periodic 3D slab: the 2D set-up of dam_break_2d.yaml (column 0.146 m x
# 0.292 m, tank 0.584 m) computed by the 3D code in a slab five particles thick with periodic
# sides. Shows: the 3D operators and periodic halo give the same surge front as 2D, against
# Martin & Moyce (1952).
title: dam break, periodic 3D slab
dimension: 3
spacing: 0.0073
time: {end: 0.35, dt_max: 5.0e-4, output_interval: 0.01}
gravity: [0, 0, -9.81]
domain: {min: [-0.1, 0, -0.1], max: [0.7, 0.0365, 0.6], periodic: [false, true, false]}
geometry:
  - {type: tank,  min: [0, 0, 0], max: [0.584, 0.0365, 0.4]}
  - {type: fluid, min: [0, 0, 0], max: [0.146, 0.0365, 0.292]}
output: {directory: out/dam_break_3d_slab}
