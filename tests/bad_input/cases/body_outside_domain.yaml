# A body outside the given simulation domain (missing validation: its particles are
# generated and then lost at the first migration).
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [-0.1, -0.1], max: [0.3, 0.4]}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: block, center: [0.6, 0.09], size: [0.02, 0.02], density: 500}
