# geometry type is fluid, tank or solid.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: pool, min: [0, 0], max: [0.1, 0.05]}
