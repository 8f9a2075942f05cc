# Wrong type: a 2D point has two coordinates [x, z] (or three); here one.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0], max: [0.1, 0.05]}
