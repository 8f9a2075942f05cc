# Two bodies that overlap (missing validation: the first one silently takes the shared points).
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: a, center: [0.05, 0.09], size: [0.04, 0.02], density: 500}
  - {name: b, center: [0.07, 0.09], size: [0.04, 0.02], density: 500}
