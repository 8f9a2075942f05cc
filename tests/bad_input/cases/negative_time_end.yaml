# Negative end time.
dimension: 2
spacing: 0.01
time: {end: -1}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
