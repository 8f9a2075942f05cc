# The only fluid box lies outside the given simulation domain. The run stops with "hold no
# particle", but the hint (inside walls or bodies?) is wrong: say that it is outside the domain.
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [-0.1, -0.1], max: [0.3, 0.4]}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0.5, 0], max: [0.6, 0.06]}
