# The same key twice in one mapping.
dimension: 2
spacing: 0.01
time: {end: 0.003}
spacing: 0.02
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
