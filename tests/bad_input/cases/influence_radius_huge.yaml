# mps.influence_radius above 4 is not supported.
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {influence_radius: 5}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
