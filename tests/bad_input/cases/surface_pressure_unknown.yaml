# The free-surface condition names a choice that does not exist.
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {surface_pressure: hydrostatic}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
