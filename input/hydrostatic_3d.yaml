# Hydrostatic tank, 3D: water at rest 0.2 m deep in a 0.2 m x 0.1 m tank.
# Shows: pressures match rho g depth after the start-up transient; particles stay at rest.
title: hydrostatic tank 3D
dimension: 3
spacing: 0.01
time: {end: 1.0, dt_max: 1.0e-3, output_interval: 0.1}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, 0, -9.81]
geometry:
  - {type: tank,  min: [0, 0, 0], max: [0.2, 0.1, 0.3]}
  - {type: fluid, min: [0, 0, 0], max: [0.2, 0.1, 0.2]}
probes:
  - {name: p_bottom, type: pressure, position: [0.1, 0.05, 0.05], window: 0.1}
  - {name: p_mid,    type: pressure, position: [0.1, 0.05, 0.1], window: 0.1}
  - {name: level,    type: wave_gauge, x: 0.1, y: 0.05}
output: {directory: out/hydrostatic_3d}
