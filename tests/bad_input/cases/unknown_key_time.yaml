# Unknown key with a typo: did you mean 'dt_max'?
dimension: 2
spacing: 0.01
time: {end: 0.003, dt_mx: 0.001}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
