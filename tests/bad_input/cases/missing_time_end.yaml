# Missing required key: time.end.
dimension: 2
spacing: 0.01
time: {dt_max: 0.001}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
