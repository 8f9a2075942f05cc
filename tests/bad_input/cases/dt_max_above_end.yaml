# time.dt_max larger than time.end.
dimension: 2
spacing: 0.01
time: {end: 0.003, dt_max: 0.01}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
