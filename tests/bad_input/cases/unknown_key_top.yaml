# Unknown top-level key with a typo: did you mean 'gravity'?
dimension: 2
spacing: 0.01
time: {end: 0.003}
gravty: [0, -9.81]
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
