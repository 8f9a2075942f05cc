# A non-finite number.
dimension: 2
spacing: .inf
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
