# Missing required key: every geometry item has a type.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {min: [0, 0], max: [0.1, 0.05]}
