# A body that straddles the edge of the given simulation domain (missing validation: the
# particles beyond the edge are dropped at the first migration, the run goes on silently).
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [-0.1, -0.1], max: [0.3, 0.4]}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: block, center: [0.3, 0.09], size: [0.04, 0.02], density: 500}
