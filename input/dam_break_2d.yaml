# Dam break, 2D (Koshizuka & Oka 1996 set-up): a water column 0.146 m wide and 0.292 m high
# collapses in a 0.584 m tank. Shows: the surge front Z = x/a against T = t sqrt(2 g / a)
# follows Martin & Moyce (1952), n^2 = 2. Validation: tests/validation (dam break).
title: dam break 2D (Martin & Moyce)
dimension: 2
spacing: 0.0073          # l0 = a / 20 [m]
time:
  end: 0.35              # s  (T = 4.1)
  dt_max: 5.0e-4         # s
  output_interval: 0.01  # s
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.584, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.146, 0.292]}
output:
  directory: out/dam_break_2d
