# The only fluid box lies entirely inside the left wall of the tank (3 layers at l0 = 0.01).
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [-0.03, 0], max: [0, 0.06]}
