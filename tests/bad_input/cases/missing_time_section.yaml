# Missing required section: time.
dimension: 2
spacing: 0.01
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
