# mps.surface_threshold lies in (0, 1).
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {surface_threshold: 1.5}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
