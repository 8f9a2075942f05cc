# mps.influence_radius is re / l0 and must exceed 1.
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {influence_radius: 1.0}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
