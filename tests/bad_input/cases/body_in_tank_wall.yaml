# A body that cuts into the tank wall (missing validation: the wall silently takes the
# overlapping lattice points, so the body loses part of its mass).
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: block, center: [0.005, 0.09], size: [0.04, 0.02], density: 500}
