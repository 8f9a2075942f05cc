# Particle shifting coefficient far outside the usual 1-3.
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {shifting: 25}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
