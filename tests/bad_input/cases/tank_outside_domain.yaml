# A tank that extends beyond the given simulation domain (missing validation: the walls and
# fluid beyond the edge are dropped at the first migration).
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [-0.1, -0.1], max: [0.08, 0.4]}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
