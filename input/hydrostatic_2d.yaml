# Hydrostatic tank, 2D (x-z): water at rest 0.3 m deep in a 0.4 m wide tank.
# Shows: after the start-up transient the pressure at depth d is rho g d and the
# particles stay at rest. Validation: tests/validation (hydrostatic).
title: hydrostatic tank 2D
dimension: 2
spacing: 0.01            # l0 [m]
time:
  end: 1.0               # s
  dt_max: 1.0e-3         # s
  output_interval: 0.1   # s
fluid:
  density: 1000          # kg/m^3
  viscosity: 1.0e-6      # m^2/s
gravity: [0, -9.81]      # [x, z] in 2D, m/s^2
geometry:
  - {type: tank,  min: [0, 0], max: [0.4, 0.4]}
  - {type: fluid, min: [0, 0], max: [0.4, 0.3]}
probes:
  - {name: p_bottom, type: pressure, position: [0.2, 0.05], window: 0.1}
  - {name: p_mid,    type: pressure, position: [0.2, 0.15], window: 0.1}
  - {name: level,    type: wave_gauge, x: 0.2}
output:
  directory: out/hydrostatic_2d
