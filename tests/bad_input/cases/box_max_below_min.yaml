# A box whose max does not exceed its min.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0.1, 0], max: [0, 0.05]}
