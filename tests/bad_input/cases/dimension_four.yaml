# dimension must be 2 or 3.
dimension: 4
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
