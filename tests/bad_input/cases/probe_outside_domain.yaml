# A pressure probe far outside the simulation domain.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
probes:
  - {name: far, type: pressure, position: [5.0, 0.02]}
