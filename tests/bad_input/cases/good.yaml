# A valid tiny 2D scene (x-z): the base of the bad-input corpus (tests/bad_input/cases.txt).
# About 300 particles; three steps of 1 ms.
title: bad-input corpus base scene
dimension: 2
spacing: 0.01            # l0 [m]
time:
  end: 0.003             # s: three steps
  dt_max: 1.0e-3         # s
  output_interval: 0.001 # s
fluid:
  density: 1000          # kg/m^3
  viscosity: 1.0e-6      # m^2/s
gravity: [0, -9.81]      # [x, z]
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: block, shape: box, center: [0.06, 0.09], size: [0.02, 0.02], density: 500}
probes:
  - {name: p_bottom, type: pressure, position: [0.06, 0.015]}
  - {name: level, type: wave_gauge, x: 0.06}
output:
  directory: out/bad_input_good
