# time.courant must not exceed 1.
dimension: 2
spacing: 0.01
time: {end: 0.003, courant: 1.5}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
