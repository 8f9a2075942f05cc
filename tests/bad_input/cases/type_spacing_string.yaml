# Wrong type: spacing is not a number.
dimension: 2
spacing: ten millimetres
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
