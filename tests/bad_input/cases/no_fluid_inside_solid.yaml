# The only fluid box lies entirely inside a solid box: no fluid particle is generated.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: solid, min: [0, 0], max: [0.2, 0.2]}
  - {type: fluid, min: [0.05, 0.05], max: [0.15, 0.15]}
