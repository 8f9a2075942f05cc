# checkpoint.keep must be at least 1.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
checkpoint: {every_steps: 1, keep: 0}
