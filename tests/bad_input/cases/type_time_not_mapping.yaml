# Wrong type: 'time' must be a mapping.
dimension: 2
spacing: 0.01
time: 0.003
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
