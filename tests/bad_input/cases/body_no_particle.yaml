# A body smaller than the spacing between lattice points holds no particle.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - {name: speck, shape: sphere, center: [0.06, 0.1], radius: 0.002, density: 500}
